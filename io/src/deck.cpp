#include "demfem/io/deck.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "bond_keywords.hpp"
#include "coupling_keywords.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "fem_keywords.hpp"
#include "source_keywords.hpp"

namespace demfem::io {
namespace {

using Layout = std::vector<Field>;

const Layout kNode = {{"NID", 8}, {"X", 16}, {"Y", 16}, {"Z", 16}, {"TC", 8}, {"RC", 8}};
const Layout kPart = {{"PID", 10},  {"SECID", 10}, {"MID", 10},    {"EOSID", 10},
                      {"HGID", 10}, {"GRAV", 10},  {"ADPOPT", 10}, {"TMID", 10}};
const Layout kTitle = {{"TITLE", 80}};
const Layout kPartInertia3 = {{"XC", 10}, {"YC", 10}, {"ZC", 10}, {"TM", 10}, {"IRCS", 10}, {"NODEID", 10}};
const Layout kPartInertia4 = {{"IXX", 10}, {"IXY", 10}, {"IXZ", 10}, {"IYY", 10}, {"IYZ", 10}, {"IZZ", 10}};
const Layout kPartInertia5 = {{"VTX", 10}, {"VTY", 10}, {"VTZ", 10}, {"VRX", 10}, {"VRY", 10}, {"VRZ", 10}};
const Layout kSection = {{"SECID", 10}, {"ELFORM", 10}, {"AET", 10}};
const Layout kMatElastic = {{"MID", 10}, {"RO", 10}, {"E", 10}, {"PR", 10},
                            {"DA", 10},  {"DB", 10}, {"K", 10}};
const Layout kSphere = {{"NID", 8}, {"PID", 8}, {"MASS", 16}, {"INERTIA", 16}, {"RADIUS", 16}};
const Layout kDe1 = {{"NDAMP", 10}, {"TDAMP", 10},  {"FRIC", 10}, {"FRICR", 10},
                     {"NORMK", 10}, {"SHEARK", 10}, {"CAP", 10},  {"MXNSC", 10}};
const Layout kDe2 = {{"GAMMA", 10}, {"VOL", 10}, {"ANG", 10}};
const Layout kTermination = {{"ENDTIM", 10}, {"ENDCYC", 10}, {"DTMIN", 10}, {"ENDENG", 10}, {"ENDMAS", 10}};
const Layout kTimestep = {{"DTINIT", 10}, {"TSSFAC", 10}, {"ISDO", 10},  {"TSLIMT", 10},
                          {"DT2MS", 10},  {"LCTM", 10},   {"ERODE", 10}, {"MS1ST", 10}};
const Layout kBodyLoad = {{"LCID", 10}, {"SF", 10}, {"LCIDDR", 10}, {"XC", 10},
                          {"YC", 10},   {"ZC", 10}, {"CID", 10}};
const Layout kCurve = {{"LCID", 10}, {"SIDR", 10}, {"SFA", 10},   {"SFO", 10},
                       {"OFFA", 10}, {"OFFO", 10}, {"DATTYP", 10}};
const Layout kCurvePoint = {{"A", 20}, {"O", 20}};
const Layout kInitialVelocity = {{"NID", 10}, {"VX", 10},  {"VY", 10}, {"VZ", 10},
                                 {"VXR", 10}, {"VYR", 10}, {"VZR", 10}};
const Layout kWall1 = {{"NSID", 10},  {"NSIDEX", 10}, {"BOXID", 10}, {"OFFSET", 10},
                       {"BIRTH", 10}, {"DEATH", 10},  {"RWKSF", 10}};
const Layout kWall2 = {{"XT", 10}, {"YT", 10}, {"ZT", 10},   {"XH", 10},
                       {"YH", 10}, {"ZH", 10}, {"FRIC", 10}, {"WVEL", 10}};
const Layout kWallId = {{"RWID", 10}, {"HEADING", 70}};
const Layout kDatabase = {{"DT", 10}, {"BINARY", 10}, {"LCUR", 10}, {"IOOPT", 10}};
const Layout kSetHeader = {{"SID", 10}, {"DA1", 10}, {"DA2", 10}, {"DA3", 10}, {"DA4", 10}, {"SOLVER", 10}};
const Layout kSetList = {{"NID1", 10}, {"NID2", 10}, {"NID3", 10}, {"NID4", 10},
                         {"NID5", 10}, {"NID6", 10}, {"NID7", 10}, {"NID8", 10}};
const Layout kDomain = {{"XMIN", 10}, {"XMAX", 10}, {"YMIN", 10}, {"YMAX", 10}, {"ZMIN", 10},
                        {"ZMAX", 10}, {"PX", 10},   {"PY", 10},   {"PZ", 10}};
const Layout kDeModel = {{"MODEL", 10}, {"COR", 10}, {"FRICT", 10}, {"SKIN", 10}};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Compact records of the cards that come by the million (no strings);
// NodeCard and VelocityCard are in fem_keywords.hpp, shared with the FE side.
struct SphereCard {
  int64_t nid, pid;
  double mass, inertia, radius;
  int line;
  bool volume;
};

struct WallCard {
  PlanarWall wall;
  int64_t nsid;
  Where where;
};

struct BodyLoadCard {
  int axis;
  int64_t lcid;
  double sf;
  Where where;
};

class DeckBuilder : public KeywordSink {
 public:
  explicit DeckBuilder(std::string file)
      : file_(file), fem_(file), couplings_(file), sources_(file), bonds_(std::move(file)) {}

  world::WorldModel build(std::istream& in) {
    read_keywords(in, *this);
    return finish();
  }

  bool streams(const std::string& k) const override {
    return k == "NODE" || k == "ELEMENT_DISCRETE_SPHERE" || k == "ELEMENT_DISCRETE_SPHERE_VOLUME" ||
           k == "INITIAL_VELOCITY_NODE" || FemKeywords::streams(k);
  }

  void card(const KeywordBlock& b, const Card& c) override {
    if (FemKeywords::streams(b.name)) return fem_.card(b, c);
    if (c.text.empty()) return;  // a blank card adds no node or sphere
    if (b.name == "NODE") return node(b, c);
    if (b.name == "INITIAL_VELOCITY_NODE") return initial_velocity(b, c);
    return sphere(b, c, b.name == "ELEMENT_DISCRETE_SPHERE_VOLUME");
  }

  void block(const KeywordBlock& b) override {
    if (FemKeywords::streams(b.name)) return fem_.block(b);  // the end of the streamed cards
    if (!streams(b.name)) keyword(b);
  }

 private:
  Where at(const KeywordBlock& b, int line) const { return {file_, b.name, line}; }
  [[noreturn]] void fail(const Where& w, const std::string& msg) const {
    throw Error(Status::InvalidInput, w.prefix() + msg);
  }
  void need_cards(const KeywordBlock& b, size_t n) const {
    if (b.cards.size() < n)
      fail(at(b, b.line),
           "expects " + std::to_string(n) + " card(s), found " + std::to_string(b.cards.size()));
  }
  void at_most_cards(const KeywordBlock& b, size_t n) const {
    if (b.cards.size() > n) fail(at(b, b.cards[n].line), "unexpected extra card");
  }
  CardFields fields(const KeywordBlock& b, size_t k, const Layout& layout) const {
    return CardFields(b.cards[k], layout, at(b, b.cards[k].line));
  }

  void keyword(const KeywordBlock& b) {
    const std::string& k = b.name;
    if (k == "KEYWORD" || k == "COMMENT") return;
    if (k == "TITLE") {
      if (!b.cards.empty()) deck_.title = b.cards[0].text;
      return;
    }
    if (k == "PART" || k == "PART_INERTIA") return parts(b, k == "PART_INERTIA");
    if (k == "SECTION_SOLID" || k == "SECTION_SOLID_TITLE") return sections(b, k != "SECTION_SOLID");
    if (k == "MAT_ELASTIC" || k == "MAT_001" || k == "MAT_ELASTIC_TITLE" || k == "MAT_001_TITLE")
      return materials(b, ends_with(k, "_TITLE"));
    if (k == "CONTROL_DISCRETE_ELEMENT") return de_control(b);
    if (k == "CONTROL_TERMINATION") return termination(b);
    if (k == "CONTROL_TIMESTEP") return timestep(b);
    if (k == "LOAD_BODY_X" || k == "LOAD_BODY_Y" || k == "LOAD_BODY_Z") return body_load(b, k.back() - 'X');
    if (k == "DEFINE_CURVE" || k == "DEFINE_CURVE_TITLE") return curve(b, k == "DEFINE_CURVE_TITLE");
    if (k == "RIGIDWALL_PLANAR" || k == "RIGIDWALL_PLANAR_ID") return wall(b, k == "RIGIDWALL_PLANAR_ID");
    if (k == "DATABASE_GLSTAT") return database(b, deck_.output.glstat_dt);
    if (k == "DATABASE_BINARY_D3PLOT") return database(b, deck_.output.d3plot_dt);
    if (k == "SET_NODE_LIST" || k == "SET_NODE_LIST_TITLE") return node_set(b, k == "SET_NODE_LIST_TITLE");
    if (k == "DEMFEM_DOMAIN") return domain(b);
    if (k == "DEMFEM_DE_MODEL") return de_model(b);
    if (FemKeywords::reads(k)) return fem_.block(b);
    if (CouplingKeywords::reads(k)) return couplings_.block(b);
    if (SourceKeywords::reads(k)) return sources_.block(b);
    if (BondKeywords::reads(k)) return bonds_.block(b);
    unknown_.push_back("*" + k + " (line " + std::to_string(b.line) + ")");
  }

  void node(const KeywordBlock& b, const Card& c) {
    const CardFields f(c, kNode, at(b, c.line));
    const int64_t nid = f.integer(0, -1);
    if (nid <= 0) fail(at(b, c.line), "field NID must be a positive node id");
    nodes_.push_back({nid, Vec3{f.real(1), f.real(2), f.real(3)}, c.line});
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
        if (other.pid == pc.pid) fail(pc.where, "part " + std::to_string(pc.pid) + " is defined twice");
      if (inertia) part_inertia(b, c + 2, pc);
      part_cards_.push_back(pc);
    }
  }

  void part_inertia(const KeywordBlock& b, size_t c, PartCard& pc) {
    const CardFields f3 = fields(b, c, kPartInertia3);
    const CardFields f4 = fields(b, c + 1, kPartInertia4);
    const CardFields f5 = fields(b, c + 2, kPartInertia5);
    const Where w = at(b, b.cards[c].line);
    const std::string part = "part " + std::to_string(pc.pid) + ": ";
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

  void materials(const KeywordBlock& b, bool titled) {
    need_cards(b, titled ? 2 : 1);
    const CardFields f = fields(b, titled ? 1 : 0, kMatElastic);
    Material m{f.integer(0, 0), f.real(1), f.real(2), f.real(3)};
    const Where w = at(b, b.cards[titled ? 1 : 0].line);
    if (m.id <= 0) fail(w, "field MID must be a positive material id");
    const std::string mat = "material " + std::to_string(m.id) + ": ";
    if (!(m.density > 0.0)) fail(w, mat + "field RO (density) must be positive");
    if (!(m.youngs > 0.0)) fail(w, mat + "field E (Young's modulus) must be positive");
    if (!(m.poisson > -1.0 && m.poisson < 0.5))
      fail(w, mat + "field PR (Poisson's ratio) must lie in (-1, 0.5)");
    for (const Material& other : deck_.dem.materials)
      if (other.id == m.id) fail(w, "material " + std::to_string(m.id) + " is defined twice");
    deck_.dem.materials.push_back(m);
  }

  void sphere(const KeywordBlock& b, const Card& c, bool volume) {
    const CardFields f(c, kSphere, at(b, c.line));
    const SphereCard sc{f.integer(0, 0), f.integer(1, 0), f.real(2), f.real(3), f.real(4), c.line, volume};
    const std::string node = "node " + std::to_string(sc.nid);
    if (!(sc.radius > 0.0)) fail(at(b, c.line), "field RADIUS of " + node + " must be positive");
    if (sc.mass < 0.0) fail(at(b, c.line), "field MASS of " + node + " must not be negative");
    if (sc.inertia < 0.0) fail(at(b, c.line), "field INERTIA of " + node + " must not be negative");
    sphere_cards_.push_back(sc);
  }

  void de_control(const KeywordBlock& b) {
    need_cards(b, 1);
    at_most_cards(b, 2);
    DeControl& de = deck_.dem.de;
    const CardFields f = fields(b, 0, kDe1);
    de.ndamp = f.real(0, 0.0);
    de.tdamp = f.real(1, 0.0);
    de.fric = f.real(2, 0.0);
    de.fricr = f.real(3, 0.0);
    de.normk = f.real(4, 0.01);
    if (de.normk == 0.0) de.normk = 0.01;
    de.sheark = f.blank(5) || f.real(5) == 0.0 ? 2.0 / 7.0 : f.real(5);
    de.cap = static_cast<int>(f.integer(6, 0));
    de.mxnsc = static_cast<int>(f.integer(7, 0));
    const Where w = at(b, b.cards[0].line);
    if (de.ndamp < 0.0 || de.ndamp > 1.0) fail(w, "field NDAMP must lie in [0, 1]");
    if (de.tdamp < 0.0 || de.tdamp > 1.0) fail(w, "field TDAMP must lie in [0, 1]");
    if (de.fric < 0.0) fail(w, "field FRIC must not be negative");
    if (de.fricr < 0.0) fail(w, "field FRICR must not be negative");
    if (de.sheark < 0.0) fail(w, "field SHEARK must not be negative");
    if (de.cap != 0 && de.cap != 1) fail(w, "field CAP must be 0 or 1");
    if (de.cap == 1) {
      if (b.cards.size() < 2) fail(w, "CAP = 1 needs card 2 (GAMMA, VOL, ANG)");
      const CardFields g = fields(b, 1, kDe2);
      de.gamma = g.real(0);
      de.capvol = g.real(1);
      de.capang = g.real(2);
      const Where w2 = at(b, b.cards[1].line);
      if (!(de.gamma > 0.0)) fail(w2, "field GAMMA must be positive");
      if (!(de.capvol > 0.0)) fail(w2, "field VOL must be positive");
      if (!(de.capang >= 0.0 && de.capang < 90.0)) fail(w2, "field ANG must lie in [0, 90) degrees");
    }
  }

  void termination(const KeywordBlock& b) {
    need_cards(b, 1);
    const CardFields f = fields(b, 0, kTermination);
    deck_.time.end_time = f.real(0);
    if (!(deck_.time.end_time > 0.0)) fail(at(b, b.cards[0].line), "field ENDTIM must be positive");
  }

  void timestep(const KeywordBlock& b) {
    need_cards(b, 1);
    const CardFields f = fields(b, 0, kTimestep);
    deck_.time.dtinit = f.real(0, 0.0);
    const double tssfac = f.real(1, 0.0);
    deck_.time.tssfac = tssfac == 0.0 ? 0.9 : tssfac;
    const Where w = at(b, b.cards[0].line);
    if (deck_.time.dtinit < 0.0) fail(w, "field DTINIT must not be negative");
    if (!(deck_.time.tssfac > 0.0 && deck_.time.tssfac <= 1.0)) fail(w, "field TSSFAC must lie in (0, 1]");
  }

  void body_load(const KeywordBlock& b, int axis) {
    need_cards(b, 1);
    const CardFields f = fields(b, 0, kBodyLoad);
    body_cards_.push_back({axis, f.integer(0, 0), f.real(1, 1.0), at(b, b.cards[0].line)});
  }

  void curve(const KeywordBlock& b, bool titled) {
    const size_t first = titled ? 1 : 0;
    need_cards(b, first + 1);
    const CardFields h = fields(b, first, kCurve);
    const Where w = at(b, b.cards[first].line);
    Curve c;
    c.id = h.integer(0, 0);
    if (c.id <= 0) fail(w, "field LCID must be a positive curve id");
    double sfa = h.real(2, 1.0), sfo = h.real(3, 1.0);
    if (sfa == 0.0) sfa = 1.0;
    if (sfo == 0.0) sfo = 1.0;
    const double offa = h.real(4, 0.0), offo = h.real(5, 0.0);
    for (size_t k = first + 1; k < b.cards.size(); ++k) {
      const CardFields p = fields(b, k, kCurvePoint);
      const double a = sfa * (p.real(0) + offa);
      if (!c.abscissa.empty() && !(a > c.abscissa.back()))
        fail(at(b, b.cards[k].line), "curve " + std::to_string(c.id) + ": abscissae must increase");
      c.abscissa.push_back(a);
      c.ordinate.push_back(sfo * (p.real(1) + offo));
    }
    if (c.abscissa.empty()) fail(w, "curve " + std::to_string(c.id) + " has no points");
    for (const Curve& other : deck_.loading.curves)
      if (other.id == c.id) fail(w, "curve " + std::to_string(c.id) + " is defined twice");
    deck_.loading.curves.push_back(std::move(c));
  }

  void initial_velocity(const KeywordBlock& b, const Card& c) {
    const CardFields f(c, kInitialVelocity, at(b, c.line));
    velocity_cards_.push_back({f.integer(0, 0), Vec3{f.real(1), f.real(2), f.real(3)},
                               Vec3{f.real(4), f.real(5), f.real(6)}, c.line});
  }

  void wall(const KeywordBlock& b, bool with_id) {
    const size_t first = with_id ? 1 : 0;
    need_cards(b, first + 2);
    const CardFields c1 = fields(b, first, kWall1);
    const CardFields c2 = fields(b, first + 1, kWall2);
    const Where w = at(b, b.cards[first + 1].line);
    const Vec3 tail{c2.real(0), c2.real(1), c2.real(2)};
    const Vec3 head{c2.real(3), c2.real(4), c2.real(5)};
    const double len = norm(head - tail);
    if (!(len > 0.0)) fail(w, "the normal from (XT, YT, ZT) to (XH, YH, ZH) has zero length");
    WallCard wc;
    wc.wall.point = tail;
    wc.wall.normal = (1.0 / len) * (head - tail);
    wc.wall.fric = c2.real(6, 0.0);
    if (wc.wall.fric < 0.0) fail(w, "field FRIC must not be negative");
    if (c2.real(7, 0.0) != 0.0) fail(w, "field WVEL (moving wall) is not supported; leave it 0");
    if (c1.integer(1, 0) != 0 || c1.integer(2, 0) != 0)
      fail(at(b, b.cards[first].line), "fields NSIDEX and BOXID are not supported; leave them 0");
    wc.nsid = c1.integer(0, 0);
    wc.where = at(b, b.cards[first].line);
    wall_cards_.push_back(std::move(wc));
  }

  void database(const KeywordBlock& b, double& dt) {
    need_cards(b, 1);
    const CardFields f = fields(b, 0, kDatabase);
    dt = f.real(0, 0.0);
    if (dt < 0.0) fail(at(b, b.cards[0].line), "field DT must not be negative");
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

  void domain(const KeywordBlock& b) {
    need_cards(b, 1);
    const CardFields f = fields(b, 0, kDomain);
    Domain& d = deck_.dem.domain;
    d.bounded = true;
    d.lo = {f.real(0), f.real(2), f.real(4)};
    d.hi = {f.real(1), f.real(3), f.real(5)};
    const Where w = at(b, b.cards[0].line);
    for (int k = 0; k < 3; ++k) {
      if (!(d.hi[k] > d.lo[k]))
        fail(w, std::string("field ") + "XYZ"[k] + "MAX must exceed " + "XYZ"[k] + "MIN");
      const int64_t per = f.integer(static_cast<size_t>(6 + k), 0);
      if (per != 0 && per != 1) fail(w, std::string("field P") + "XYZ"[k] + " must be 0 or 1");
      d.periodic[k] = per == 1;
    }
  }

  void de_model(const KeywordBlock& b) {
    need_cards(b, 1);
    const CardFields f = fields(b, 0, kDeModel);
    const Where w = at(b, b.cards[0].line);
    const int64_t model = f.integer(0, 0);
    if (model != 0 && model != 1) fail(w, "field MODEL must be 0 (LS-DYNA linear) or 1 (Hertz-Mindlin)");
    DeControl& de = deck_.dem.de;
    de.law = model == 1 ? NormalLaw::Hertz : NormalLaw::Linear;
    de.cor = f.real(1, 1.0);
    de.frict = f.real(2, 0.0);
    if (!(de.cor > 0.0 && de.cor <= 1.0)) fail(w, "field COR must lie in (0, 1]");
    if (de.frict < 0.0) fail(w, "field FRICT must not be negative");
    const double skin = f.real(3, 0.0);
    if (skin < 0.0 || !std::isfinite(skin)) fail(w, "field SKIN must not be negative (0 or blank: 0.2)");
    if (skin > 0.0) deck_.dem.skin_fraction = skin;
  }

  int curve_index(int64_t lcid, const Where& w) const {
    for (size_t k = 0; k < deck_.loading.curves.size(); ++k)
      if (deck_.loading.curves[k].id == lcid) return static_cast<int>(k);
    fail(w, "curve " + std::to_string(lcid) + " is not defined (*DEFINE_CURVE)");
  }

  world::WorldModel finish() {
    Model& model = deck_.dem;
    Loading& loading = deck_.loading;
    for (int64_t secid : sections_)
      if (const int line = fem_.shell_section_line(secid))
        fail({file_, "SECTION_SHELL", line},
             "section " + std::to_string(secid) + " is defined twice (also a *SECTION_SOLID)");
    // Parts: a *SECTION_SHELL makes an FE part; the others hold spheres.
    std::vector<PartCard> shell_parts;
    for (const PartCard& pc : part_cards_) {
      if (pc.secid != 0 && fem_.shell_section_line(pc.secid) != 0) {
        shell_parts.push_back(pc);
        continue;
      }
      const std::string of_part = " of part " + std::to_string(pc.pid);
      if (pc.inertia)
        fail(pc.where, "part " + std::to_string(pc.pid) +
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
          fail(pc.where, "material " + std::to_string(pc.mid) + of_part + " is a " + kind +
                             "; a sphere part (SECID 0 or a *SECTION_SOLID) needs a *MAT_ELASTIC");
        fail(pc.where, "material " + std::to_string(pc.mid) + of_part + " is not defined (*MAT_ELASTIC)");
      }
      if (pc.secid != 0 && !sections_.count(pc.secid))
        fail(pc.where, "section " + std::to_string(pc.secid) + of_part +
                           " is not defined (*SECTION_SOLID or *SECTION_SHELL)");
      model.parts.push_back(part);
    }
    // Nodes, sorted by id for lookup.
    std::sort(nodes_.begin(), nodes_.end(), [](const NodeCard& a, const NodeCard& b) {
      return a.nid < b.nid || (a.nid == b.nid && a.line < b.line);
    });
    for (size_t k = 1; k < nodes_.size(); ++k)
      if (nodes_[k].nid == nodes_[k - 1].nid)
        fail({file_, "NODE", nodes_[k].line}, "node " + std::to_string(nodes_[k].nid) + " is defined twice");
    auto find_node = [&](int64_t nid) -> const NodeCard* {
      const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), nid,
                                       [](const NodeCard& a, int64_t id) { return a.nid < id; });
      return it != nodes_.end() && it->nid == nid ? &*it : nullptr;
    };
    // Spheres, in the order of their cards.
    Particles& p = deck_.spheres;
    p.reserve(sphere_cards_.size());
    std::vector<std::pair<int64_t, uint32_t>> index_of;  // (node id, sphere index), sorted by id
    index_of.reserve(sphere_cards_.size());
    for (const SphereCard& s : sphere_cards_) {
      const Where w{file_, s.volume ? "ELEMENT_DISCRETE_SPHERE_VOLUME" : "ELEMENT_DISCRETE_SPHERE", s.line};
      const NodeCard* node = find_node(s.nid);
      if (!node) fail(w, "node " + std::to_string(s.nid) + " is not defined (*NODE)");
      int part = -1;
      for (size_t k = 0; k < model.parts.size(); ++k)
        if (model.parts[k].id == s.pid) part = static_cast<int>(k);
      if (part < 0) {
        const std::string of_node = "part " + std::to_string(s.pid) + " of node " + std::to_string(s.nid);
        for (const PartCard& pc : shell_parts)
          if (pc.pid == s.pid)
            fail(w,
                 of_node + " is a shell part (*SECTION_SHELL); a sphere needs SECID 0 or a *SECTION_SOLID");
        fail(w, of_node + " is not defined (*PART)");
      }
      const double rho = model.materials[model.parts[part].material].density;
      const double r = s.radius;
      double mass = s.volume ? s.mass * rho : s.mass;
      double inertia = s.volume ? s.inertia * rho : s.inertia;
      if (mass == 0.0) mass = 4.0 / 3.0 * std::numbers::pi * r * r * r * rho;
      if (inertia == 0.0) inertia = 0.4 * mass * r * r;
      index_of.emplace_back(s.nid, static_cast<uint32_t>(p.size()));
      p.add(s.nid, part, r, mass, inertia, node->x);
    }
    std::sort(index_of.begin(), index_of.end());
    for (size_t k = 1; k < index_of.size(); ++k)
      if (index_of[k].first == index_of[k - 1].first) {
        const SphereCard& twice = sphere_cards_[index_of[k].second];
        fail({file_, twice.volume ? "ELEMENT_DISCRETE_SPHERE_VOLUME" : "ELEMENT_DISCRETE_SPHERE", twice.line},
             "node " + std::to_string(twice.nid) + " already is a discrete sphere");
      }
    std::vector<SphereCard>().swap(sphere_cards_);
    for (const BodyLoadCard& bc : body_cards_)
      loading.body_loads.push_back({bc.axis, bc.lcid == 0 ? -1 : curve_index(bc.lcid, bc.where), bc.sf});
    // The FE structures, and the initial velocities of spheres and FE nodes.
    const DeckView view{nodes_,         index_of,   model.materials, model.parts,
                        loading.curves, node_sets_, shell_parts,     velocity_cards_};
    fem_.build(view, deck_.fem, p, deck_.warnings);
    // The couplings: their spheres, FE parts and curves (the curves of the FE
    // model, which are the deck's in the same order).
    const CouplingView couplings{nodes_,     index_of,         p,        model.parts, loading.curves,
                                 node_sets_, fem_.part_sets(), deck_.fem};
    deck_.couplings = couplings_.build(couplings, deck_.warnings);
    // Injected spheres are numbered above every *NODE.
    for (const NodeCard& nc : nodes_) model.first_injected_id = std::max(model.first_injected_id, nc.nid + 1);
    sources_.build(model);
    bonds_.build(model, BondSets{node_sets_, fem_.part_sets(), fem_.shell_sets()}, deck_.fem);
    std::vector<NodeCard>().swap(nodes_);
    std::vector<VelocityCard>().swap(velocity_cards_);
    for (WallCard& wc : wall_cards_) {
      if (wc.nsid != 0) {
        const auto set = node_sets_.find(wc.nsid);
        if (set == node_sets_.end())
          fail(wc.where, "node set " + std::to_string(wc.nsid) + " is not defined (*SET_NODE_LIST)");
        wc.wall.nodes = set->second;
      }
      model.walls.push_back(std::move(wc.wall));
    }
    if (!(deck_.time.end_time > 0.0))
      throw Error(Status::InvalidInput, file_ + ": *CONTROL_TERMINATION with a positive ENDTIM is required");
    if (!unknown_.empty()) {
      std::string msg = "ignored " + std::to_string(unknown_.size()) + " unsupported keyword(s):";
      for (const std::string& u : unknown_) msg += " " + u;
      deck_.warnings.push_back(msg);
    }
    return std::move(deck_);
  }

  std::string file_;
  world::WorldModel deck_;
  std::vector<NodeCard> nodes_;
  std::set<int64_t> sections_;
  std::map<int64_t, std::vector<int64_t>> node_sets_;
  std::vector<PartCard> part_cards_;
  std::vector<SphereCard> sphere_cards_;
  std::vector<VelocityCard> velocity_cards_;
  std::vector<BodyLoadCard> body_cards_;
  std::vector<WallCard> wall_cards_;
  std::vector<std::string> unknown_;
  FemKeywords fem_;             // the FE keywords, resolved into deck_.fem by finish()
  CouplingKeywords couplings_;  // *DEFINE_DE_TO_SURFACE_COUPLING, resolved into deck_.couplings
  SourceKeywords sources_;      // injections and the active region, resolved into deck_.dem
  BondKeywords bonds_;          // *DEFINE_DE_BOND / _HBOND, resolved into deck_.dem.bonds
};

}  // namespace

world::WorldModel parse_deck(std::string_view text, const std::string& file_name) {
  std::istringstream in{std::string(text)};
  return DeckBuilder(file_name).build(in);
}

world::WorldModel read_deck(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Status::IoError, path + ": cannot open the deck");
  world::WorldModel deck = DeckBuilder(path).build(in);
  if (in.bad()) throw Error(Status::IoError, path + ": read error");
  return deck;
}

}  // namespace demfem::io
