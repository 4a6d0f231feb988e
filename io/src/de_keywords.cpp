// Reading the DEM's keywords (de_keywords.hpp); the checks that need nothing
// beyond the card are made with its line, the rules from the definitions.
#include "de_keywords.hpp"

#include <algorithm>
#include <cmath>

namespace demfem::io {
namespace {

const Layout kMatElastic = {{"MID", 10}, {"RO", 10}, {"E", 10}, {"PR", 10},
                            {"DA", 10},  {"DB", 10}, {"K", 10}};
const Layout kSphere = {{"NID", 8}, {"PID", 8}, {"MASS", 16}, {"INERTIA", 16}, {"RADIUS", 16}};
const Layout kDe1 = {{"NDAMP", 10}, {"TDAMP", 10},  {"FRIC", 10}, {"FRICR", 10},
                     {"NORMK", 10}, {"SHEARK", 10}, {"CAP", 10},  {"MXNSC", 10}};
const Layout kDe2 = {{"GAMMA", 10}, {"VOL", 10}, {"ANG", 10}};
const Layout kDeModel = {{"MODEL", 10}, {"COR", 10},    {"FRICT", 10},
                         {"SKIN", 10},  {"PENTOL", 10}, {"PENCHK", 10}};
const Layout kDePair = {{"PIDI", 10},  {"PIDJ", 10}, {"FRIC", 10},  {"FRICR", 10},
                        {"FRICT", 10}, {"COR", 10},  {"NDAMP", 10}, {"TDAMP", 10}};
const Layout kWall1 = {{"NSID", 10},  {"NSIDEX", 10}, {"BOXID", 10}, {"OFFSET", 10},
                       {"BIRTH", 10}, {"DEATH", 10},  {"RWKSF", 10}};
const Layout kWall2 = {{"XT", 10}, {"YT", 10}, {"ZT", 10},   {"XH", 10},
                       {"YH", 10}, {"ZH", 10}, {"FRIC", 10}, {"WVEL", 10}};
const Layout kDomain = {{"XMIN", 10}, {"XMAX", 10}, {"YMIN", 10}, {"YMAX", 10}, {"ZMIN", 10},
                        {"ZMAX", 10}, {"PX", 10},   {"PY", 10},   {"PZ", 10}};

}  // namespace

bool DeKeywords::read(const KeywordBlock& b) {
  using D = DeKeywords;
  static const std::vector<KeywordEntry<D>> table = {
      {"MAT_ELASTIC", [](D& k, const KeywordBlock& kb) { k.material(kb, false); }},
      {"MAT_001", [](D& k, const KeywordBlock& kb) { k.material(kb, false); }},
      {"MAT_ELASTIC_TITLE", [](D& k, const KeywordBlock& kb) { k.material(kb, true); }},
      {"MAT_001_TITLE", [](D& k, const KeywordBlock& kb) { k.material(kb, true); }},
      {"CONTROL_DISCRETE_ELEMENT", [](D& k, const KeywordBlock& kb) { k.de_control(kb); }},
      {"DEMFEM_DE_MODEL", [](D& k, const KeywordBlock& kb) { k.de_model(kb); }},
      {"DEMFEM_DE_PAIR", [](D& k, const KeywordBlock& kb) { k.pairs(kb); }},
      {"RIGIDWALL_PLANAR", [](D& k, const KeywordBlock& kb) { k.wall(kb, false); }},
      {"RIGIDWALL_PLANAR_ID", [](D& k, const KeywordBlock& kb) { k.wall(kb, true); }},
      {"DEMFEM_DOMAIN", [](D& k, const KeywordBlock& kb) { k.domain(kb); }},
  };
  return dispatch(*this, table, b);
}

void DeKeywords::material(const KeywordBlock& b, bool titled) {
  need_cards(b, titled ? 2 : 1);
  const CardFields f = fields(b, titled ? 1 : 0, kMatElastic);
  Material m{f.integer(0, 0), f.real(1), f.real(2), f.real(3)};
  const Where w = at(b, b.cards[titled ? 1 : 0].line);
  if (m.id <= 0) fail(w, "field MID must be a positive material id");
  check(w, m.check(), "material " + str(m.id) + ": ");
  for (const Material& other : model_.materials)
    if (other.id == m.id) fail(w, "material " + str(m.id) + " is defined twice");
  model_.materials.push_back(m);
}

void DeKeywords::sphere_card(const KeywordBlock& b, const Card& c) {
  const CardFields f(c, kSphere, at(b, c.line));
  const SphereCard sc{
      f.integer(0, 0), f.integer(1, 0), f.real(2),   f.real(3),
      f.real(4),       c.line,          file_ptr(b), b.name == "ELEMENT_DISCRETE_SPHERE_VOLUME"};
  const std::string node = "node " + str(sc.nid);
  if (!(sc.radius > 0.0)) fail(at(b, c.line), "field RADIUS of " + node + " must be positive");
  if (sc.mass < 0.0) fail(at(b, c.line), "field MASS of " + node + " must not be negative");
  if (sc.inertia < 0.0) fail(at(b, c.line), "field INERTIA of " + node + " must not be negative");
  sphere_cards_.push_back(sc);
}

void DeKeywords::de_control(const KeywordBlock& b) {
  need_cards(b, 1);
  at_most_cards(b, 2);
  DeControl& de = model_.de;
  const CardFields f = fields(b, 0, kDe1);
  de.ndamp = f.real(0, 0.0);
  de.tdamp = f.real(1, 0.0);
  de.fric = f.real(2, 0.0);
  de.fricr = f.real(3, 0.0);
  de.normk = f.real(4, 0.01);
  if (de.normk == 0.0) de.normk = 0.01;
  de.sheark = f.blank(5) || f.real(5) == 0.0 ? 2.0 / 7.0 : f.real(5);
  const int64_t cap = f.integer(6, 0);
  de.mxnsc = static_cast<int>(f.integer(7, 0));
  const Where w = at(b, b.cards[0].line);
  // Card 1's fields first (CAP's card 2 not yet read), then card 2's.
  de.cap = cap == 1 ? 0 : static_cast<int>(cap);
  check(w, de.check());
  if (cap == 1) {
    if (b.cards.size() < 2) fail(w, "CAP = 1 needs card 2 (GAMMA, VOL, ANG)");
    const CardFields g = fields(b, 1, kDe2);
    de.cap = 1;
    de.gamma = g.real(0);
    de.capvol = g.real(1);
    de.capang = g.real(2);
    check(at(b, b.cards[1].line), de.check());
  }
}

void DeKeywords::de_model(const KeywordBlock& b) {
  need_cards(b, 1);
  const CardFields f = fields(b, 0, kDeModel);
  const Where w = at(b, b.cards[0].line);
  const int64_t law = f.integer(0, 0);
  if (law != 0 && law != 1) fail(w, "field MODEL must be 0 (LS-DYNA linear) or 1 (Hertz-Mindlin)");
  DeControl& de = model_.de;
  de.law = law == 1 ? NormalLaw::Hertz : NormalLaw::Linear;
  de.cor = f.real(1, 1.0);
  de.frict = f.real(2, 0.0);
  const double pentol = f.real(4, 0.0);
  de.pentol = pentol == 0.0 ? 0.01 : pentol;  // 0 or blank: the default
  de.penchk = static_cast<int>(std::clamp<int64_t>(f.integer(5, 0), -1, 2));
  check(w, de.check());
  const double skin = f.real(3, 0.0);
  if (skin < 0.0 || !std::isfinite(skin)) fail(w, "field SKIN must not be negative (0 or blank: 0.2)");
  if (skin > 0.0) model_.skin_fraction = skin;
}

// *DEMFEM_DE_PAIR: one card per pair of sphere parts, PIDI, PIDJ, then the
// coefficients where they differ from the global ones (blank: the global).
void DeKeywords::pairs(const KeywordBlock& b) {
  need_cards(b, 1);
  for (const Card& c : b.cards) {
    const Where w = at(b, c.line);
    const CardFields f(c, kDePair, w);
    PairCard pc;
    pc.where = w;
    pc.pid_i = f.integer(0, 0);
    pc.pid_j = f.integer(1, 0);
    if (pc.pid_i <= 0) fail(w, "field PIDI must be a positive part id");
    if (pc.pid_j <= 0) fail(w, "field PIDJ must be a positive part id");
    auto value = [&](size_t k) { return f.blank(k) ? std::nullopt : std::optional<double>(f.real(k)); };
    DePair& p = pc.pair;
    p.fric = value(2);
    p.fricr = value(3);
    p.frict = value(4);
    p.cor = value(5);
    p.ndamp = value(6);
    p.tdamp = value(7);
    check(w, p.check());
    pair_cards_.push_back(pc);
  }
}

void DeKeywords::wall(const KeywordBlock& b, bool with_id) {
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

void DeKeywords::domain(const KeywordBlock& b) {
  need_cards(b, 1);
  const CardFields f = fields(b, 0, kDomain);
  Domain& d = model_.domain;
  d.bounded = true;
  d.lo = {f.real(0), f.real(2), f.real(4)};
  d.hi = {f.real(1), f.real(3), f.real(5)};
  const Where w = at(b, b.cards[0].line);
  for (int k = 0; k < 3; ++k) {
    if (!(d.hi[k] > d.lo[k]))
      fail(w, std::string("field ") + "XYZ"[k] + "MAX must exceed " + "XYZ"[k] + "MIN");
    const int64_t per = f.integer(static_cast<size_t>(6 + k), 0);
    if (per != 0 && per != 1) fail(w, std::string("field P") + "XYZ"[k] + " must be 0 or 1");
    d.periodic[static_cast<size_t>(k)] = per == 1;
  }
}

int32_t DeKeywords::sphere_part(int64_t pid, const DemView& in, const Where& w,
                                const std::string& subject) const {
  for (size_t k = 0; k < model_.parts.size(); ++k)
    if (model_.parts[k].id == pid) return static_cast<int32_t>(k);
  for (const PartCard& pc : in.shell_parts)
    if (pc.pid == pid)
      fail(w, subject + " is a shell part (*SECTION_SHELL); a sphere needs SECID 0 or a *SECTION_SOLID");
  fail(w, subject + " is not defined (*PART)");
}

void DeKeywords::build_spheres(const DemView& in, Particles& p,
                               std::vector<std::pair<int64_t, uint32_t>>& index_of) {
  auto find_node = [&](int64_t nid) -> const NodeCard* {
    const auto it = std::lower_bound(in.nodes.begin(), in.nodes.end(), nid,
                                     [](const NodeCard& a, int64_t id) { return a.nid < id; });
    return it != in.nodes.end() && it->nid == nid ? &*it : nullptr;
  };
  // In the order of their cards.
  p.reserve(sphere_cards_.size());
  index_of.reserve(sphere_cards_.size());
  for (const SphereCard& s : sphere_cards_) {
    const Where w{*s.file, s.volume ? "ELEMENT_DISCRETE_SPHERE_VOLUME" : "ELEMENT_DISCRETE_SPHERE", s.line};
    const NodeCard* node = find_node(s.nid);
    if (!node) fail(w, "node " + str(s.nid) + " is not defined (*NODE)");
    const int32_t part = sphere_part(s.pid, in, w, "part " + str(s.pid) + " of node " + str(s.nid));
    const double rho =
        model_.materials[static_cast<size_t>(model_.parts[static_cast<size_t>(part)].material)].density;
    const double r = s.radius;
    double mass = s.volume ? s.mass * rho : s.mass;
    double inertia = s.volume ? s.inertia * rho : s.inertia;
    if (mass == 0.0) mass = sphere_mass(r, rho);
    if (inertia == 0.0) inertia = sphere_inertia(mass, r);
    index_of.emplace_back(s.nid, static_cast<uint32_t>(p.size()));
    p.add(s.nid, part, r, mass, inertia, node->x);
  }
  std::sort(index_of.begin(), index_of.end());
  for (size_t k = 1; k < index_of.size(); ++k)
    if (index_of[k].first == index_of[k - 1].first) {
      const SphereCard& twice = sphere_cards_[index_of[k].second];
      fail({*twice.file, twice.volume ? "ELEMENT_DISCRETE_SPHERE_VOLUME" : "ELEMENT_DISCRETE_SPHERE",
            twice.line},
           "node " + str(twice.nid) + " already is a discrete sphere");
    }
  std::vector<SphereCard>().swap(sphere_cards_);
}

void DeKeywords::build(const DemView& in, Particles& spheres,
                       std::vector<std::pair<int64_t, uint32_t>>& index_of) {
  build_spheres(in, spheres, index_of);
  for (WallCard& wc : wall_cards_) {
    if (wc.nsid != 0) {
      const auto set = in.node_sets.find(wc.nsid);
      if (set == in.node_sets.end())
        fail(wc.where, "node set " + str(wc.nsid) + " is not defined (*SET_NODE_LIST)");
      wc.wall.nodes = set->second;
    }
    model_.walls.push_back(std::move(wc.wall));
  }
  for (size_t k = 0; k < pair_cards_.size(); ++k) {
    PairCard& pc = pair_cards_[k];
    pc.pair.part_i = sphere_part(pc.pid_i, in, pc.where, "field PIDI: part " + str(pc.pid_i));
    pc.pair.part_j = sphere_part(pc.pid_j, in, pc.where, "field PIDJ: part " + str(pc.pid_j));
    for (size_t q = 0; q < k; ++q)
      if (std::minmax(pair_cards_[q].pair.part_i, pair_cards_[q].pair.part_j) ==
          std::minmax(pc.pair.part_i, pc.pair.part_j))
        fail(pc.where, "the pair of parts " + str(pc.pid_i) + " and " + str(pc.pid_j) +
                           " is named twice (also on line " + std::to_string(pair_cards_[q].where.line) +
                           ")");
    model_.pairs.push_back(pc.pair);
  }
}

}  // namespace demfem::io
