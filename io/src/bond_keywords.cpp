// *DEFINE_DE_BOND and *DEFINE_DE_HBOND: the checks a card alone allows (with
// its line), then the node set, part set or part it names and the shells of
// a pre-crack.
#include "bond_keywords.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "demfem/base/status.hpp"

namespace demfem::io {
namespace {

const Layout kCard1 = {{"SID", 10},   {"STYPE", 10},  {"BDFORM", 10},  {"IDIST", 10},
                       {"MAXCN", 10}, {"BINARY", 10}, {"PARALLEL", 10}};
const Layout kCard2 = {{"PBN", 10}, {"PBS", 10},   {"PBN_S", 10},  {"PBS_S", 10},
                       {"SFA", 10}, {"ALPHA", 10}, {"BENDSF", 10}, {"MAXGAP", 10}};
const Layout kCard3 = {{"ARSP", 10}, {"BRSP", 10}};
const Layout kHCard1 = {{"SID", 10},  {"STYPE", 10}, {"IDIM", 10},    {"PRECRK", 10},
                        {"PACK", 10}, {"THICK", 10}, {"PARALLEL", 10}};
const Layout kHCard2 = {{"PBK_SF", 10}, {"PBS_SF", 10}, {"FRGK", 10},
                        {"FRGS", 10},   {"BONDR", 10},  {"ALPHA", 10}};

}  // namespace

bool BondKeywords::read(const KeywordBlock& b) {
  using B = BondKeywords;
  static const std::vector<KeywordEntry<B>> table = {
      {"DEFINE_DE_BOND", [](B& k, const KeywordBlock& kb) { k.bond(kb, 0); }},
      {"DEFINE_DE_BOND_TITLE", [](B& k, const KeywordBlock& kb) { k.bond(kb, 1); }},
      {"DEFINE_DE_HBOND", [](B& k, const KeywordBlock& kb) { k.hbond(kb, 0); }},
      {"DEFINE_DE_HBOND_TITLE", [](B& k, const KeywordBlock& kb) { k.hbond(kb, 1); }},
  };
  return dispatch(*this, table, b);
}

// SID, STYPE and PARALLEL: fields 1, 2 and 7 of card 1 on both keywords.
void BondKeywords::spheres(const CardFields& f1, Entry& e) const {
  e.sid = f1.integer(0, 0);
  const int64_t stype = f1.integer(1, 0);
  if (e.sid <= 0) fail(e.where, "field SID must be a positive id (the bonded spheres)");
  if (stype != 0 && stype != 2 && stype != 3)
    fail(e.where, "field STYPE = " + str(stype) + " is not supported (0: node set, 2: part set, 3: part)");
  e.stype = static_cast<int>(stype);
  const int64_t parallel = f1.integer(6, 0);
  if (parallel != 0 && parallel != 1)
    fail(e.where, "field PARALLEL = " + str(parallel) +
                      " must be 0 (no contact between bonded spheres) or 1 (the contact acts alongside "
                      "the bond)");
  e.def.parallel = parallel == 1;
}

void BondKeywords::cards(const KeywordBlock& b, size_t first, size_t least, size_t most,
                         const std::string& expects) const {
  if (b.cards.size() < first + least) fail(Where{file_of(b), b.name, b.line}, "expects " + expects);
  if (b.cards.size() > first + most)
    fail(Where{file_of(b), b.name, b.cards[first + most].line}, "unexpected extra card");
}

void BondKeywords::bond(const KeywordBlock& b, size_t first) {
  auto at = [&](size_t c) { return Where{file_of(b), b.name, b.cards[c].line}; };
  cards(b, first, 2, 3,
        "card 1 (SID, STYPE, BDFORM, ...) and card 2 (PBN, PBS, PBN_S, PBS_S, SFA, ALPHA, BENDSF, MAXGAP)");
  Entry e;
  e.where = at(first);
  const CardFields f1(b.cards[first], kCard1, e.where);
  spheres(f1, e);
  if (f1.integer(2, 1) != 1) fail(e.where, "field BDFORM: only 1 (the linear parallel bond) is supported");
  if (f1.integer(3, 0) != 0) fail(e.where, "field IDIST: only 0 (one set of bond properties) is supported");
  const Where w2 = at(first + 1);
  const CardFields f2(b.cards[first + 1], kCard2, w2);
  BondDefinition& d = e.def;
  d.law = BondDefinition::Law::Parallel;
  d.pbn = f2.real(0);
  d.pbs = f2.real(1);
  d.pbn_s = f2.real(2, 0.0);
  d.pbs_s = f2.real(3, 0.0);
  d.sfa = f2.blank(4) ? 1.0 : f2.real(4);
  d.alpha = f2.real(5, 0.0);
  const double bendsf = f2.real(6, 0.0);
  d.maxgap = f2.blank(7) || f2.real(7) == 0.0 ? 1e-4 : f2.real(7);
  if (!(d.pbn > 0.0)) fail(w2, "field PBN (the parallel-bond modulus) must be positive");
  if (!(d.pbs > 0.0)) fail(w2, "field PBS (shear / normal stiffness) must be positive");
  if (d.pbn_s < 0.0 || d.pbs_s < 0.0)
    fail(w2, "fields PBN_S and PBS_S must not be negative (0: unbreakable)");
  if (!(d.sfa > 0.0)) fail(w2, "field SFA (the bond radius factor) must be positive");
  if (!(d.alpha >= 0.0 && d.alpha <= 1.0)) fail(w2, "field ALPHA must lie in [0, 1]");
  // LS-DYNA's BENDSF: -1 leaves bending and twisting out of the stresses, 0 means 1.
  if (bendsf == -1.0)
    d.bendsf = 0.0;
  else if (bendsf == 0.0)
    d.bendsf = 1.0;
  else if (bendsf > 0.0)
    d.bendsf = bendsf;
  else
    fail(w2, "field BENDSF must be -1, 0 or positive");
  if (b.cards.size() > first + 2) {
    const Where w3 = at(first + 2);
    const CardFields f3(b.cards[first + 2], kCard3, w3);
    if (f3.real(0, 0.0) != 0.0 || f3.real(1, 0.0) != 0.0)
      fail(w3, "fields ARSP and BRSP (rate-dependent strength, BDFORM 3) are not supported; leave them 0");
  }
  entries_.push_back(e);
}

void BondKeywords::hbond(const KeywordBlock& b, size_t first) {
  auto at = [&](size_t c) { return Where{file_of(b), b.name, b.cards[c].line}; };
  cards(b, first, 1, 2,
        "card 1 (SID, STYPE, IDIM, PRECRK, PACK, THICK, PARALLEL) and card 2 (PBK_SF, PBS_SF, FRGK, FRGS, "
        "BONDR, ALPHA; optional)");
  Entry e;
  e.where = at(first);
  const Where& w1 = e.where;
  const CardFields f1(b.cards[first], kHCard1, w1);
  spheres(f1, e);
  BondDefinition& d = e.def;
  d.law = BondDefinition::Law::Moduli;
  const int64_t idim = f1.integer(2, 0);
  if (idim != 0 && idim != 2 && idim != 3)
    fail(w1, "field IDIM = " + str(idim) +
                 " is not supported (3: a solid, 2: a plate in a z = const plane; 0 or blank: 3)");
  d.dim = idim == 2 ? 2 : 3;
  e.precrk = f1.integer(3, 0);
  if (e.precrk < 0) fail(w1, "field PRECRK must be a shell set id (*SET_SHELL_LIST), or 0 for none");
  d.pack = f1.real(4, 0.0);
  if (!(d.pack == 0.0 || (d.pack > 0.0 && d.pack < 1.0)))
    fail(w1, "field PACK must lie in (0, 1) (the solid fraction; 0 or blank: measured)");
  d.thick = f1.real(5, 0.0);
  if (d.dim == 2 && !(d.thick > 0.0 && std::isfinite(d.thick)))
    fail(w1, "field THICK (the plate thickness) must be positive with IDIM = 2");
  if (d.dim == 3 && d.thick != 0.0) fail(w1, "field THICK must be blank or 0 with IDIM = 3 (a solid)");
  // Card 2 may be left out (a trailing blank card is spacing): its defaults.
  const Card blank{b.cards[first].line + 1, ""};
  const Card& c2 = b.cards.size() > first + 1 ? b.cards[first + 1] : blank;
  const Where w2{file_of(b), b.name, c2.line};
  const CardFields f2(c2, kHCard2, w2);
  auto one_if_zero = [](double v) { return v == 0.0 ? 1.0 : v; };
  d.pbk_sf = one_if_zero(f2.real(0, 0.0));
  d.pbs_sf = one_if_zero(f2.real(1, 0.0));
  d.frgk = f2.real(2, 0.0);
  d.frgs = f2.real(3, 0.0);
  const double bondr = f2.real(4, 0.0);
  d.bondr = bondr == 0.0 ? 1.05 : bondr;
  d.alpha = f2.real(5, 0.0);
  if (!(d.pbk_sf > 0.0 && std::isfinite(d.pbk_sf)))
    fail(w2, "field PBK_SF (the scale on the bulk modulus) must be positive (0 or blank: 1)");
  if (!(d.pbs_sf > 0.0 && std::isfinite(d.pbs_sf)))
    fail(w2, "field PBS_SF (the scale on the shear modulus) must be positive (0 or blank: 1)");
  if (!(d.frgk >= 0.0 && std::isfinite(d.frgk)))
    fail(w2, "field FRGK (the mode I energy release rate) must not be negative (0: unbreakable)");
  if (!(d.frgs >= 0.0 && std::isfinite(d.frgs)))
    fail(w2, "field FRGS (the mode II energy release rate) must not be negative (0: unbreakable)");
  if (!(d.bondr >= 1.0 && std::isfinite(d.bondr)))
    fail(w2, "field BONDR (the bond reach / (r1 + r2)) must be at least 1 (0 or blank: 1.05)");
  if (!(d.alpha >= 0.0 && d.alpha <= 1.0)) fail(w2, "field ALPHA must lie in [0, 1]");
  entries_.push_back(e);
}

// The triangles of the PRECRK shell set: a triangle shell gives one, a quad
// (n1, n2, n3, n4) two, (n1, n2, n3) and (n1, n3, n4).
void BondKeywords::precrack(const Entry& e, const std::map<int64_t, std::vector<int64_t>>& shell_sets,
                            const fem::Model& fem, BondDefinition& d) const {
  const auto set = shell_sets.find(e.precrk);
  if (set == shell_sets.end())
    fail(e.where, "field PRECRK: shell set " + str(e.precrk) + " is not defined (*SET_SHELL_LIST)");
  const std::vector<int64_t>& ids = set->second;  // sorted, unique
  std::vector<std::array<int32_t, 4>> nodes(ids.size());
  std::vector<bool> found(ids.size(), false);
  for (const fem::ElementBlock& b : fem.blocks)
    for (size_t k = 0; k < b.size(); ++k) {
      const auto it = std::lower_bound(ids.begin(), ids.end(), b.id[k]);
      if (it == ids.end() || *it != b.id[k]) continue;
      const size_t q = static_cast<size_t>(it - ids.begin());
      nodes[q] = b.node[k];
      found[q] = true;
    }
  for (size_t q = 0; q < ids.size(); ++q) {
    if (!found[q])
      fail(e.where, "field PRECRK: shell " + str(ids[q]) + " of shell set " + str(e.precrk) +
                        " is not defined (*ELEMENT_SHELL)");
    const std::array<int32_t, 4>& n = nodes[q];
    auto x = [&](size_t a) { return fem.x0[static_cast<size_t>(n[a])]; };
    d.precrack.push_back({x(0), x(1), x(2)});
    if (n[3] != n[2]) d.precrack.push_back({x(0), x(2), x(3)});
  }
}

void BondKeywords::build(Model& model, const BondSets& sets, const fem::Model& fem) const {
  auto part_index = [&](int64_t pid, const Where& w) {
    for (size_t k = 0; k < model.parts.size(); ++k)
      if (model.parts[k].id == pid) return static_cast<int32_t>(k);
    fail(w, "field SID: part " + str(pid) + " is not a sphere part (*PART)");
  };
  for (const Entry& e : entries_) {
    BondDefinition d = e.def;
    if (e.stype == 0) {
      const auto it = sets.nodes.find(e.sid);
      if (it == sets.nodes.end())
        fail(e.where, "field SID: node set " + str(e.sid) + " is not defined (*SET_NODE_LIST)");
      d.nodes = it->second;
      std::sort(d.nodes.begin(), d.nodes.end());
    } else if (e.stype == 2) {
      const auto it = sets.parts.find(e.sid);
      if (it == sets.parts.end())
        fail(e.where, "field SID: part set " + str(e.sid) + " is not defined (*SET_PART_LIST)");
      for (int64_t pid : it->second) d.parts.push_back(part_index(pid, e.where));
    } else {
      d.parts.push_back(part_index(e.sid, e.where));
    }
    if (e.precrk > 0) precrack(e, sets.shells, fem, d);
    model.bonds.push_back(d);
  }
}

}  // namespace demfem::io
