// A deck into a WorldModel: the dispatcher over the keyword families (run,
// DEM, FE, couplings, sources, bonds), the keywords they share (*NODE,
// *PART, *SECTION_SOLID, *SET_NODE_LIST, *INITIAL_VELOCITY_NODE), and the
// order in which the families resolve what they read.
#include "demfem/io/deck.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bond_keywords.hpp"
#include "coupling_keywords.hpp"
#include "de_keywords.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "fem_keywords.hpp"
#include "keyword_family.hpp"
#include "lab_keywords.hpp"
#include "run_keywords.hpp"
#include "source_keywords.hpp"

namespace demfem::io {
namespace {

const Layout kNode = {{"NID", 8}, {"X", 16}, {"Y", 16}, {"Z", 16}, {"TC", 8}, {"RC", 8}};
const Layout kPart = {{"PID", 10},  {"SECID", 10}, {"MID", 10},    {"EOSID", 10},
                      {"HGID", 10}, {"GRAV", 10},  {"ADPOPT", 10}, {"TMID", 10}};
const Layout kPartInertia3 = {{"XC", 10}, {"YC", 10}, {"ZC", 10}, {"TM", 10}, {"IRCS", 10}, {"NODEID", 10}};
const Layout kPartInertia4 = {{"IXX", 10}, {"IXY", 10}, {"IXZ", 10}, {"IYY", 10}, {"IYZ", 10}, {"IZZ", 10}};
const Layout kPartInertia5 = {{"VTX", 10}, {"VTY", 10}, {"VTZ", 10}, {"VRX", 10}, {"VRY", 10}, {"VRZ", 10}};
const Layout kSection = {{"SECID", 10}, {"ELFORM", 10}, {"AET", 10}};
const Layout kInitialVelocity = {{"NID", 10}, {"VX", 10},  {"VY", 10}, {"VZ", 10},
                                 {"VXR", 10}, {"VYR", 10}, {"VZR", 10}};
const Layout kSetHeader = {{"SID", 10}, {"DA1", 10}, {"DA2", 10}, {"DA3", 10}, {"DA4", 10}, {"SOLVER", 10}};
const Layout kSetList = {{"NID1", 10}, {"NID2", 10}, {"NID3", 10}, {"NID4", 10},
                         {"NID5", 10}, {"NID6", 10}, {"NID7", 10}, {"NID8", 10}};

// The keywords the DEM and the FE side share: nodes, parts and their
// sections, node sets, initial nodal velocities.
class SharedKeywords : public KeywordFamily {
 public:
  explicit SharedKeywords(std::string file) : KeywordFamily(std::move(file)) {}
  bool read(const KeywordBlock& b) override {
    using S = SharedKeywords;
    static const std::vector<KeywordEntry<S>> table = {
        {"KEYWORD", [](S&, const KeywordBlock&) {}},
        {"COMMENT", [](S&, const KeywordBlock&) {}},
        {"PART", [](S& k, const KeywordBlock& kb) { k.parts(kb, false); }},
        {"PART_INERTIA", [](S& k, const KeywordBlock& kb) { k.parts(kb, true); }},
        {"SECTION_SOLID", [](S& k, const KeywordBlock& kb) { k.sections(kb, false); }},
        {"SECTION_SOLID_TITLE", [](S& k, const KeywordBlock& kb) { k.sections(kb, true); }},
        {"SET_NODE_LIST", [](S& k, const KeywordBlock& kb) { k.node_set(kb, false); }},
        {"SET_NODE_LIST_TITLE", [](S& k, const KeywordBlock& kb) { k.node_set(kb, true); }},
    };
    return dispatch(*this, table, b);
  }
  static bool streams(const std::string& k) { return k == "NODE" || k == "INITIAL_VELOCITY_NODE"; }
  void card(const KeywordBlock& b, const Card& c) {
    if (b.name == "NODE") return node(b, c);
    const CardFields f(c, kInitialVelocity, at(b, c.line));
    velocity_cards_.push_back({f.integer(0, 0), Vec3{f.real(1), f.real(2), f.real(3)},
                               Vec3{f.real(4), f.real(5), f.real(6)}, c.line, file_ptr(b)});
  }

  std::vector<NodeCard> nodes_;
  std::set<int64_t> sections_;
  std::map<int64_t, std::vector<int64_t>> node_sets_;
  std::vector<PartCard> part_cards_;
  std::vector<VelocityCard> velocity_cards_;

 private:
  void node(const KeywordBlock& b, const Card& c) {
    const CardFields f(c, kNode, at(b, c.line));
    const int64_t nid = f.integer(0, -1);
    if (nid <= 0) fail(at(b, c.line), "field NID must be a positive node id");
    nodes_.push_back({nid, Vec3{f.real(1), f.real(2), f.real(3)}, c.line, file_ptr(b)});
  }

  // *PART: a heading and a data card per part; *PART_INERTIA adds cards 3-5.
  void parts(const KeywordBlock& b, bool inertia) {
    const size_t stride = inertia ? 5 : 2;
    if (b.cards.size() % stride != 0 || (inertia && b.cards.empty()))
      fail(at(b, b.line),
           inertia ? "expects a heading card, a data card and cards 3-5 (XC ..., IXX ..., VTX ...) "
                     "per part"
                   : "expects a heading card and a data card per part");
    for (size_t c = 0; c < b.cards.size(); c += stride) {
      const CardFields f = fields(b, c + 1, kPart);
      PartCard pc;
      pc.pid = f.integer(0, 0);
      pc.secid = f.integer(1, 0);
      pc.mid = f.integer(2, 0);
      pc.hgid = f.integer(4, 0);
      pc.where = at(b, b.cards[c + 1].line);
      pc.title = b.cards[c].text;
      if (pc.pid <= 0) fail(pc.where, "field PID must be a positive part id");
      for (const PartCard& other : part_cards_)
        if (other.pid == pc.pid) fail(pc.where, "part " + str(pc.pid) + " is defined twice");
      if (inertia) part_inertia(b, c + 2, pc);
      part_cards_.push_back(pc);
    }
  }

  void part_inertia(const KeywordBlock& b, size_t c, PartCard& pc) {
    const CardFields f3 = fields(b, c, kPartInertia3);
    const CardFields f4 = fields(b, c + 1, kPartInertia4);
    const CardFields f5 = fields(b, c + 2, kPartInertia5);
    const Where w = at(b, b.cards[c].line);
    const std::string part = "part " + str(pc.pid) + ": ";
    if (f3.integer(4, 0) != 0)
      fail(w, part + "IRCS = 1 (inertia in local axes) is not supported; leave it 0");
    if (f3.integer(5, 0) != 0) fail(w, part + "field NODEID is not supported; give XC, YC, ZC");
    pc.inertia = true;
    pc.centre = {f3.real(0), f3.real(1), f3.real(2)};
    pc.tm = f3.real(3);
    const double ixx = f4.real(0), ixy = f4.real(1), ixz = f4.real(2), iyy = f4.real(3), iyz = f4.real(4),
                 izz = f4.real(5);
    pc.tensor = {Vec3{ixx, ixy, ixz}, Vec3{ixy, iyy, iyz}, Vec3{ixz, iyz, izz}};
    pc.vt = {f5.real(0), f5.real(1), f5.real(2)};
    pc.vr = {f5.real(3), f5.real(4), f5.real(5)};
  }

  void sections(const KeywordBlock& b, bool titled) {
    for (size_t c = titled ? 1 : 0; c < b.cards.size(); c += titled ? 2 : 1) {
      const CardFields f = fields(b, c, kSection);
      sections_.insert(f.integer(0, 0));
    }
  }

  void node_set(const KeywordBlock& b, bool titled) {
    const size_t first = titled ? 1 : 0;
    need_cards(b, first + 1);
    const CardFields h = fields(b, first, kSetHeader);
    const int64_t sid = h.integer(0, 0);
    if (sid <= 0) fail(at(b, b.cards[first].line), "field SID must be a positive set id");
    std::vector<int64_t>& ids = node_sets_[sid];
    for (size_t k = first + 1; k < b.cards.size(); ++k) {
      const CardFields f = fields(b, k, kSetList);
      for (size_t q = 0; q < kSetList.size(); ++q) {
        const int64_t nid = f.integer(q, 0);
        if (nid > 0) ids.push_back(nid);
      }
    }
    std::sort(ids.begin(), ids.end());
  }
};

class DeckBuilder : public KeywordSink {
 public:
  explicit DeckBuilder(const std::string& file)
      : file_(file),
        shared_(file),
        run_(file, deck_),
        de_(file, deck_.dem),
        fem_(file, *this),
        couplings_(file),
        sources_(file),
        bonds_(file),
        lab_(file) {}

  // `capture`: the deck's own lines as read (WorldModel::sources).
  world::WorldModel build(std::istream& in, std::string* capture = nullptr) {
    read_keywords(in, *this, file_, capture);
    return finish();
  }

  bool streams(const std::string& k) const override {
    return SharedKeywords::streams(k) || DeKeywords::streams(k) || FemKeywords::streams(k);
  }

  void card(const KeywordBlock& b, const Card& c) override {
    if (FemKeywords::streams(b.name)) return fem_.card(b, c);
    if (c.text.empty()) return;  // a blank card adds no node or sphere
    if (DeKeywords::streams(b.name)) return de_.sphere_card(b, c);
    shared_.card(b, c);
  }

  void block(const KeywordBlock& b) override {
    if (FemKeywords::streams(b.name)) return fem_.end_streamed(b);  // the end of the streamed cards
    if (streams(b.name)) return;
    for (KeywordFamily* family : std::initializer_list<KeywordFamily*>{
             &shared_, &run_, &de_, &fem_, &couplings_, &sources_, &bonds_, &lab_})
      if (family->read(b)) return;
    unknown_.push_back("*" + b.name + " (line " + std::to_string(b.line) + ")");
  }

 private:
  [[noreturn]] void fail(const Where& w, const std::string& msg) const {
    throw Error(Status::InvalidInput, w.prefix() + msg);
  }

  // Parts: a *SECTION_SHELL makes an FE part, a *SECTION_DISCRETE a part of
  // discrete elements; the others hold spheres.
  std::vector<PartCard> sphere_parts() {
    Model& model = deck_.dem;
    for (int64_t secid : shared_.sections_)
      if (const int line = fem_.shell_section_line(secid))
        fail({fem_.shell_section_file(secid), "SECTION_SHELL", line},
             "section " + str(secid) + " is defined twice (also a *SECTION_SOLID)");
    for (int64_t secid : shared_.sections_)
      if (fem_.discrete_section_line(secid) != 0)
        fail(fem_.discrete_section_where(secid),
             "section " + str(secid) + " is defined twice (also a *SECTION_SOLID)");
    std::vector<PartCard> shell_parts;
    for (const PartCard& pc : shared_.part_cards_) {
      if (pc.secid != 0 && fem_.shell_section_line(pc.secid) != 0) {
        shell_parts.push_back(pc);
        continue;
      }
      if (pc.secid != 0 && fem_.discrete_section_line(pc.secid) != 0) {
        if (pc.inertia)
          fail(pc.where,
               "part " + str(pc.pid) + " is a part of discrete elements: *PART_INERTIA needs a rigid part");
        discrete_parts_.push_back(pc);
        continue;
      }
      const std::string of_part = " of part " + str(pc.pid);
      if (pc.inertia)
        fail(pc.where, "part " + str(pc.pid) +
                           " is not a shell part: *PART_INERTIA needs a rigid part (a *SECTION_SHELL and a "
                           "*MAT_RIGID)");
      Part part;
      part.id = pc.pid;
      part.title = pc.title;
      for (size_t k = 0; k < model.materials.size(); ++k)
        if (model.materials[k].id == pc.mid) part.material = static_cast<int>(k);
      if (part.material < 0) {
        const std::string kind = fem_.material_keyword(pc.mid);
        if (!kind.empty())
          fail(pc.where, "material " + str(pc.mid) + of_part + " is a " + kind +
                             "; a sphere part (SECID 0 or a *SECTION_SOLID) needs a *MAT_ELASTIC");
        fail(pc.where, "material " + str(pc.mid) + of_part + " is not defined (*MAT_ELASTIC)");
      }
      if (pc.secid != 0 && !shared_.sections_.count(pc.secid))
        fail(pc.where, "section " + str(pc.secid) + of_part +
                           " is not defined (*SECTION_SOLID, *SECTION_SHELL or *SECTION_DISCRETE)");
      model.parts.push_back(part);
    }
    return shell_parts;
  }

  world::WorldModel finish() {
    Model& model = deck_.dem;
    const std::vector<PartCard> shell_parts = sphere_parts();
    // Nodes, sorted by id for lookup.
    std::vector<NodeCard>& nodes = shared_.nodes_;
    std::sort(nodes.begin(), nodes.end(), [](const NodeCard& a, const NodeCard& b) {
      return a.nid < b.nid || (a.nid == b.nid && a.line < b.line);
    });
    for (size_t k = 1; k < nodes.size(); ++k)
      if (nodes[k].nid == nodes[k - 1].nid)
        fail({*nodes[k].file, "NODE", nodes[k].line}, "node " + str(nodes[k].nid) + " is defined twice");
    // The spheres, walls and pairs; the run's body loads.
    std::vector<std::pair<int64_t, uint32_t>> index_of;  // (node id, sphere index), sorted by id
    de_.build({nodes, shell_parts, shared_.node_sets_}, deck_.spheres, index_of);
    run_.build();
    // Generated spheres are numbered above every *NODE (sorted: index_of stays sorted).
    const int64_t after_generated = lab_.build(deck_, nodes.empty() ? 1 : nodes.back().nid + 1, index_of);
    // The FE structures, and the initial velocities of spheres and FE nodes.
    const DeckView view{nodes,
                        index_of,
                        model.materials,
                        model.parts,
                        deck_.loading.curves,
                        shared_.node_sets_,
                        shell_parts,
                        shared_.velocity_cards_,
                        discrete_parts_};
    fem_.build(view, deck_.fem, deck_.spheres, deck_.warnings);
    // The couplings: their spheres, FE parts and curves.
    const CouplingView couplings{nodes,
                                 index_of,
                                 deck_.spheres,
                                 model.parts,
                                 deck_.loading.curves,
                                 shared_.node_sets_,
                                 fem_.part_sets(),
                                 deck_.fem};
    deck_.couplings = couplings_.build(couplings, deck_.warnings);
    deck_.servos = couplings_.build_servos(couplings);
    lab_.build_volumes(deck_, fem_.part_sets());
    // Injected spheres are numbered above every *NODE, and above the nodes
    // of *DEMFEM_SURFACE_STL (numbered above the rest by fem_.build).
    for (const NodeCard& nc : nodes) model.first_injected_id = std::max(model.first_injected_id, nc.nid + 1);
    model.first_injected_id = std::max(model.first_injected_id, after_generated);
    for (int64_t nid : deck_.fem.node_id)
      model.first_injected_id = std::max(model.first_injected_id, nid + 1);
    sources_.build(model);
    bonds_.build(model, BondSets{shared_.node_sets_, fem_.part_sets(), fem_.shell_sets()}, deck_.fem);
    run_.require_end_time();
    if (!unknown_.empty()) {
      std::string msg = "ignored " + std::to_string(unknown_.size()) + " unsupported keyword(s):";
      for (const std::string& u : unknown_) msg += " " + u;
      deck_.warnings.push_back(msg);
    }
    return std::move(deck_);
  }

  std::string file_;
  world::WorldModel deck_;
  std::vector<std::string> unknown_;
  std::vector<PartCard> discrete_parts_;  // parts whose SECID is a *SECTION_DISCRETE
  SharedKeywords shared_;                 // nodes, parts, sections, node sets, nodal velocities
  RunKeywords run_;                       // title, controls, output intervals, curves, body loads
  DeKeywords de_;                         // materials, contact laws and pairs, walls, domain, spheres
  FemKeywords fem_;                       // the FE keywords, resolved into deck_.fem by finish()
  CouplingKeywords couplings_;            // *DEFINE_DE_TO_SURFACE_COUPLING, resolved into deck_.couplings
  SourceKeywords sources_;                // injections and the active region, resolved into deck_.dem
  BondKeywords bonds_;                    // *DEFINE_DE_BOND / _HBOND, resolved into deck_.dem.bonds
  LabKeywords lab_;                       // *DEMFEM_GENERATE, *DEMFEM_RADIUS_EXPANSION
};

}  // namespace

world::WorldModel parse_deck(std::string_view text, const std::string& file_name) {
  return parse_deck_sources({{file_name, std::string(text)}}, false);
}

world::WorldModel parse_deck_sources(const std::vector<world::DeckSource>& sources, bool serve_includes) {
  if (sources.empty()) throw Error(Status::InvalidInput, "no deck to read");
  DeckBuilder builder(sources[0].path);
  if (serve_includes) builder.serve = &sources;
  std::istringstream in(sources[0].text);
  world::WorldModel deck = builder.build(in);
  if (serve_includes) {
    deck.sources = sources;
  } else {
    deck.sources = {sources[0]};
    deck.sources.insert(deck.sources.end(), builder.included.begin(), builder.included.end());
  }
  return deck;
}

world::WorldModel read_deck(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Status::IoError, path + ": cannot open the deck");
  DeckBuilder builder(path);
  std::string text;
  world::WorldModel deck = builder.build(in, &text);
  if (in.bad()) throw Error(Status::IoError, path + ": read error");
  deck.sources = {{path, std::move(text)}};
  deck.sources.insert(deck.sources.end(), builder.included.begin(), builder.included.end());
  return deck;
}

}  // namespace demfem::io
