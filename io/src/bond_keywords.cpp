// *DEFINE_DE_BOND: the checks a card alone allows (with its line), then the
// node set, part set or part it names.
#include "bond_keywords.hpp"

#include <algorithm>

#include "demfem/base/status.hpp"

namespace demfem::io {
namespace {

using Layout = std::vector<Field>;

const Layout kCard1 = {{"SID", 10},   {"STYPE", 10}, {"BDFORM", 10},
                       {"IDIST", 10}, {"MAXCN", 10}, {"BINARY", 10}};
const Layout kCard2 = {{"PBN", 10}, {"PBS", 10},   {"PBN_S", 10},  {"PBS_S", 10},
                       {"SFA", 10}, {"ALPHA", 10}, {"BENDSF", 10}, {"MAXGAP", 10}};
const Layout kCard3 = {{"ARSP", 10}, {"BRSP", 10}};

}  // namespace

bool BondKeywords::reads(const std::string& k) {
  return k == "DEFINE_DE_BOND" || k == "DEFINE_DE_BOND_TITLE";
}

void BondKeywords::fail(const Where& w, const std::string& msg) const {
  throw Error(Status::InvalidInput, w.prefix() + msg);
}

void BondKeywords::block(const KeywordBlock& b) {
  const size_t first = b.name == "DEFINE_DE_BOND_TITLE" ? 1 : 0;
  auto at = [&](size_t c) { return Where{file_, b.name, b.cards[c].line}; };
  if (b.cards.size() < first + 2)
    fail(Where{file_, b.name, b.line},
         "expects card 1 (SID, STYPE, BDFORM, ...) and card 2 (PBN, PBS, PBN_S, "
         "PBS_S, SFA, ALPHA, BENDSF, MAXGAP)");
  if (b.cards.size() > first + 3) fail(at(first + 3), "unexpected extra card");
  Entry e;
  e.where = at(first);
  const CardFields f1(b.cards[first], kCard1, e.where);
  e.sid = f1.integer(0, 0);
  const int64_t stype = f1.integer(1, 0);
  if (e.sid <= 0) fail(e.where, "field SID must be a positive id (the bonded spheres)");
  if (stype != 0 && stype != 2 && stype != 3)
    fail(e.where,
         "field STYPE = " + std::to_string(stype) + " is not supported (0: node set, 2: part set, 3: part)");
  e.stype = static_cast<int>(stype);
  if (f1.integer(2, 1) != 1) fail(e.where, "field BDFORM: only 1 (the linear parallel bond) is supported");
  if (f1.integer(3, 0) != 0) fail(e.where, "field IDIST: only 0 (one set of bond properties) is supported");
  const Where w2 = at(first + 1);
  const CardFields f2(b.cards[first + 1], kCard2, w2);
  BondDefinition& d = e.def;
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

void BondKeywords::build(Model& model, const std::map<int64_t, std::vector<int64_t>>& node_sets,
                         const std::map<int64_t, std::vector<int64_t>>& part_sets) const {
  auto part_index = [&](int64_t pid, const Where& w) {
    for (size_t k = 0; k < model.parts.size(); ++k)
      if (model.parts[k].id == pid) return static_cast<int32_t>(k);
    fail(w, "field SID: part " + std::to_string(pid) + " is not a sphere part (*PART)");
  };
  for (const Entry& e : entries_) {
    BondDefinition d = e.def;
    if (e.stype == 0) {
      const auto it = node_sets.find(e.sid);
      if (it == node_sets.end())
        fail(e.where, "field SID: node set " + std::to_string(e.sid) + " is not defined (*SET_NODE_LIST)");
      d.nodes = it->second;
      std::sort(d.nodes.begin(), d.nodes.end());
    } else if (e.stype == 2) {
      const auto it = part_sets.find(e.sid);
      if (it == part_sets.end())
        fail(e.where, "field SID: part set " + std::to_string(e.sid) + " is not defined (*SET_PART_LIST)");
      for (int64_t pid : it->second) d.parts.push_back(part_index(pid, e.where));
    } else {
      d.parts.push_back(part_index(e.sid, e.where));
    }
    model.bonds.push_back(d);
  }
}

}  // namespace demfem::io
