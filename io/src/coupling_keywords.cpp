// *DEFINE_DE_TO_SURFACE_COUPLING: reading the cards (the checks a card alone
// allows, with its line) and resolving the sets, parts and curves they name.
#include "coupling_keywords.hpp"

#include <algorithm>

#include "demfem/base/status.hpp"

namespace demfem::io {
namespace {

// The older names of card 1 (SLAVE, MASTER, STYPE, MTYPE) are the same fields.
const Layout kCard1 = {{"DESID", 10}, {"SURFID", 10}, {"DESTYP", 10}, {"SURFTYP", 10}};
const Layout kCard2 = {{"FRICS", 10}, {"FRICD", 10}, {"DAMP", 10}, {"BSORT", 10},
                       {"LCVX", 10},  {"LCVY", 10},  {"LCVZ", 10}, {"WEARC", 10}};
const Layout kCard4 = {{"SFP", 10}, {"SFT", 10}, {"CID_RCF", 10}, {"BT", 10}, {"DT", 10}};
const Layout kServo = {{"PID", 10}, {"DOF", 10}, {"LCID", 10}, {"SF", 10}, {"GAIN", 10}, {"VMAX", 10}};

}  // namespace

bool CouplingKeywords::read(const KeywordBlock& b) {
  using C = CouplingKeywords;
  static const std::vector<KeywordEntry<C>> table = {
      {"DEFINE_DE_TO_SURFACE_COUPLING", [](C& k, const KeywordBlock& kb) { k.coupling(kb, 0); }},
      {"DEFINE_DE_TO_SURFACE_COUPLING_TITLE", [](C& k, const KeywordBlock& kb) { k.coupling(kb, 1); }},
      {"DEMFEM_SERVO", [](C& k, const KeywordBlock& kb) { k.servo(kb); }},
  };
  return dispatch(*this, table, b);
}

void CouplingKeywords::coupling(const KeywordBlock& b, size_t first) {
  auto at = [&](size_t c) { return Where{file_of(b), b.name, b.cards[c].line}; };
  // Card 2 may be left out (all its defaults): a blank card 2 that ends the
  // keyword is spacing to the reader.
  if (b.cards.size() < first + 1)
    fail(Where{file_of(b), b.name, b.line}, std::string("expects ") + (first ? "a title card and " : "") +
                                                "card 1 (DESID, SURFID, DESTYP, SURFTYP)");
  if (b.cards.size() > first + 3) fail(at(first + 3), "unexpected extra card (one coupling per keyword)");
  Entry e{};
  e.card1 = at(first);
  e.card2 = b.cards.size() > first + 1 ? at(first + 1) : e.card1;
  coupling::CouplingDefinition& d = e.def;

  const CardFields f1(b.cards[first], kCard1, e.card1);
  d.desid = f1.integer(0, 0);
  d.surfid = f1.integer(1, 0);
  const int64_t destyp = f1.integer(2, 0), surftyp = f1.integer(3, 0);
  if (d.desid <= 0) fail(e.card1, "field DESID must be a positive id (the spheres)");
  if (d.surfid <= 0) fail(e.card1, "field SURFID must be a positive id (the surface)");
  if (destyp < 0 || destyp > 3)
    fail(e.card1,
         "field DESTYP = " + str(destyp) + " is not supported (0: node set, 1: node, 2: part set, 3: part)");
  if (surftyp < 0 || surftyp > 1)
    fail(e.card1, "field SURFTYP = " + str(surftyp) + " is not supported (0: part set, 1: part)");
  d.destyp = static_cast<int>(destyp);
  d.surftyp = static_cast<int>(surftyp);

  const Card blank{e.card2.line, {}};
  const CardFields f2(b.cards.size() > first + 1 ? b.cards[first + 1] : blank, kCard2, e.card2);
  d.frics = f2.real(0, 0.0);
  d.fricd = f2.real(1, 0.0);
  d.damp = f2.real(2, 0.0);
  const int64_t bsort = f2.integer(3, 0);
  for (size_t k = 0; k < 3; ++k) e.lcv[k] = f2.integer(4 + k, 0);
  if (bsort < 0) fail(e.card2, "field BSORT must not be negative (0 or blank means 100)");
  d.bsort = bsort == 0 ? 100 : static_cast<int>(std::min<int64_t>(bsort, 1 << 30));
  check(e.card2, d.check());
  for (size_t k = 0; k < 3; ++k)
    if (e.lcv[k] < 0)
      fail(e.card2, std::string("field ") + kCard2[4 + k].name + " must be a curve id (0 or blank: none)");
  if (f2.real(7, 0.0) != 0.0) fail(e.card2, "field WEARC (wear) is not supported; leave it 0");

  if (b.cards.size() > first + 2) {
    const Where w = at(first + 2);
    const CardFields f4(b.cards[first + 2], kCard4, w);
    const double sfp = f4.real(0, 0.0);
    d.sfp = sfp == 0.0 ? 1.0 : sfp;  // 0 or blank: 1
    d.sft = f4.real(1, 1.0);
    if (f4.integer(2, 0) != 0)
      fail(w, "field CID_RCF (local axes of the force output) is not supported; leave it 0");
    d.birth = f4.real(3, 0.0);
    const double death = f4.real(4, 0.0);
    d.death = death == 0.0 ? 1e20 : death;
    check(w, d.check());
  }
  entries_.push_back(std::move(e));
}

// *DEMFEM_SERVO (demfem extension): one card per servo, PID, DOF, LCID, SF,
// GAIN, VMAX. The rules are ServoDefinition::check's.
void CouplingKeywords::servo(const KeywordBlock& b) {
  if (b.cards.empty()) need_cards(b, 1);
  for (const Card& card : b.cards) {
    const Where w{file_of(b), b.name, card.line};
    const CardFields f(card, kServo, w);
    ServoEntry e{{}, f.integer(2, 0), w};
    world::ServoDefinition& s = e.def;
    s.part_id = f.integer(0, 0);
    if (s.part_id <= 0) fail(w, "field PID must be a positive part id (a *MAT_RIGID part)");
    const int64_t dof = f.integer(1, 0);
    s.dof = dof >= 1 && dof <= 3 ? static_cast<int>(dof) : 0;
    s.scale = f.real(3);
    s.gain = f.real(4);
    s.vmax = f.real(5);
    check(w, s.check(), "servo of part " + str(s.part_id) + ": ");
    if (e.lcid < 0) fail(w, "field LCID must be a curve id (0 or blank: constant 1)");
    servos_.push_back(e);
  }
}

std::vector<world::ServoDefinition> CouplingKeywords::build_servos(const CouplingView& in) const {
  std::vector<world::ServoDefinition> out;
  for (const ServoEntry& e : servos_) {
    world::ServoDefinition s = e.def;
    s.part = in.fem.part_index(s.part_id);
    if (s.part < 0)
      fail(e.where, "field PID: part " + str(s.part_id) + " is not an FE part (*PART with a shell section)");
    if (e.lcid != 0) s.curve = curve_index(in.curves, e.lcid, e.where, "field LCID: ");
    out.push_back(s);
  }
  return out;
}

std::vector<coupling::CouplingDefinition> CouplingKeywords::build(const CouplingView& in,
                                                                  std::vector<std::string>& warnings) const {
  auto is_node = [&](int64_t nid) {
    const auto it = std::lower_bound(in.nodes.begin(), in.nodes.end(), nid,
                                     [](const NodeCard& a, int64_t id) { return a.nid < id; });
    return it != in.nodes.end() && it->nid == nid;
  };
  auto is_sphere = [&](int64_t nid) {
    const auto it = std::lower_bound(in.spheres.begin(), in.spheres.end(), std::make_pair(nid, uint32_t{0}));
    return it != in.spheres.end() && it->first == nid;
  };
  auto sphere_part = [&](int64_t pid) {
    for (size_t p = 0; p < in.sphere_parts.size(); ++p)
      if (in.sphere_parts[p].id == pid) return static_cast<int>(p);
    return -1;
  };
  auto fe_part = [&](int64_t pid) {
    for (size_t p = 0; p < in.fem.parts.size(); ++p)
      if (in.fem.parts[p].id == pid) return static_cast<int32_t>(p);
    return int32_t{-1};
  };

  std::vector<coupling::CouplingDefinition> out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_) {
    coupling::CouplingDefinition d = e.def;
    const Where& w = e.card1;
    // DESID: the node ids of the spheres.
    auto sphere_node = [&](int64_t nid, const std::string& context) {
      if (!is_sphere(nid)) {
        if (!is_node(nid)) fail(w, context + "node " + str(nid) + " is not defined (*NODE)");
        fail(w, context + "node " + str(nid) + " is not a discrete sphere (*ELEMENT_DISCRETE_SPHERE)");
      }
      d.spheres.push_back(nid);
    };
    auto spheres_of_part = [&](int64_t pid, const std::string& context) {
      const int p = sphere_part(pid);
      if (p < 0) {
        if (fe_part(pid) >= 0)
          fail(w, context + "part " + str(pid) + " is a shell part, not a part of discrete spheres");
        fail(w, context + "part " + str(pid) + " is not defined (*PART)");
      }
      for (size_t s = 0; s < in.particles.size(); ++s)
        if (in.particles.part[s] == p) d.spheres.push_back(in.particles.id[s]);
      d.sphere_parts.push_back(p);  // and those injected into it later
    };
    auto part_set = [&](int64_t sid, const std::string& field) -> const std::vector<int64_t>& {
      const auto it = in.part_sets.find(sid);
      if (it == in.part_sets.end())
        fail(w, "field " + field + ": part set " + str(sid) + " is not defined (*SET_PART_LIST)");
      return it->second;
    };
    const std::string des = "field DESID: ";
    if (d.destyp == 0) {
      const auto it = in.node_sets.find(d.desid);
      if (it == in.node_sets.end())
        fail(w, des + "node set " + str(d.desid) + " is not defined (*SET_NODE_LIST)");
      for (int64_t nid : it->second) sphere_node(nid, des + "node set " + str(d.desid) + ": ");
    } else if (d.destyp == 1) {
      sphere_node(d.desid, des);
    } else if (d.destyp == 2) {
      for (int64_t pid : part_set(d.desid, "DESID"))
        spheres_of_part(pid, des + "part set " + str(d.desid) + ": ");
    } else {
      spheres_of_part(d.desid, des);
    }
    std::sort(d.spheres.begin(), d.spheres.end());
    d.spheres.erase(std::unique(d.spheres.begin(), d.spheres.end()), d.spheres.end());
    std::sort(d.sphere_parts.begin(), d.sphere_parts.end());
    d.sphere_parts.erase(std::unique(d.sphere_parts.begin(), d.sphere_parts.end()), d.sphere_parts.end());
    if (d.spheres.empty())
      warnings.push_back(w.prefix() + "the coupling has no spheres at the start (DESID " + str(d.desid) +
                         ")" +
                         (d.sphere_parts.empty() ? "" : "; spheres injected into its parts will be coupled"));
    // SURFID: FE shell parts.
    auto surface_part = [&](int64_t pid, const std::string& context) {
      const int32_t p = fe_part(pid);
      if (p < 0) {
        if (sphere_part(pid) >= 0)
          fail(w, context + "part " + str(pid) + " is not a shell part (its SECID is not a *SECTION_SHELL)");
        fail(w, context + "part " + str(pid) + " is not defined (*PART)");
      }
      d.surface_parts.push_back(p);
    };
    const std::string surf = "field SURFID: ";
    if (d.surftyp == 0) {
      const std::vector<int64_t>& parts = part_set(d.surfid, "SURFID");
      if (parts.empty()) fail(w, surf + "part set " + str(d.surfid) + " has no parts");
      for (int64_t pid : parts) surface_part(pid, surf + "part set " + str(d.surfid) + ": ");
    } else {
      surface_part(d.surfid, surf);
    }
    std::sort(d.surface_parts.begin(), d.surface_parts.end());
    d.surface_parts.erase(std::unique(d.surface_parts.begin(), d.surface_parts.end()), d.surface_parts.end());
    // LCVX, LCVY, LCVZ: indices into the run's curves (WorldModel::loading.curves).
    int* lcv[3] = {&d.lcvx, &d.lcvy, &d.lcvz};
    for (size_t k = 0; k < 3; ++k) {
      *lcv[k] = -1;
      if (e.lcv[k] == 0) continue;
      for (size_t c = 0; c < in.curves.size(); ++c)
        if (in.curves[c].id == e.lcv[k]) *lcv[k] = static_cast<int>(c);
      if (*lcv[k] < 0)
        fail(e.card2, std::string("field ") + kCard2[4 + k].name + ": curve " + str(e.lcv[k]) +
                          " is not defined (*DEFINE_CURVE)");
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace demfem::io
