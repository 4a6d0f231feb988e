// *DEFINE_DE_INJECTION, *DEFINE_DE_ACTIVE_REGION, *DEFINE_BOX: the checks a
// card alone allows (with its line), then the parts and boxes they name.
#include "source_keywords.hpp"

#include <cmath>

#include "demfem/base/status.hpp"

namespace demfem::io {
namespace {

const Layout kInjection1 = {{"PID", 10}, {"SID", 10}, {"XC", 10}, {"YC", 10},
                            {"ZC", 10},  {"XL", 10},  {"YL", 10}, {"CID", 10}};
const Layout kInjection2 = {{"RMASS", 10}, {"RMIN", 10}, {"RMAX", 10}, {"VX", 10},
                            {"VY", 10},    {"VZ", 10},   {"TBEG", 10}, {"TEND", 10}};
// Card 3: LS-DYNA's IFUNC (the radius distribution), then demfem's SEED.
const Layout kInjection3 = {{"IFUNC", 10}, {"SEED", 10}};
const Layout kRegion = {{"ID", 10}, {"TYPE", 10},   {"XM", 10},     {"YM", 10},
                        {"ZM", 10}, {"TBIRTH", 10}, {"TDEATH", 10}, {"NFREQ", 10}};
const Layout kBox = {{"BOXID", 10}, {"XMN", 10}, {"XMX", 10}, {"YMN", 10},
                     {"YMX", 10},   {"ZMN", 10}, {"ZMX", 10}};

}  // namespace

bool SourceKeywords::read(const KeywordBlock& b) {
  using S = SourceKeywords;
  static const std::vector<KeywordEntry<S>> table = {
      {"DEFINE_DE_INJECTION", [](S& k, const KeywordBlock& kb) { k.injection(kb, 0); }},
      {"DEFINE_DE_INJECTION_TITLE", [](S& k, const KeywordBlock& kb) { k.injection(kb, 1); }},
      {"DEFINE_DE_ACTIVE_REGION", [](S& k, const KeywordBlock& kb) { k.region(kb, 0); }},
      {"DEFINE_DE_ACTIVE_REGION_TITLE", [](S& k, const KeywordBlock& kb) { k.region(kb, 1); }},
      {"DEFINE_BOX", [](S& k, const KeywordBlock& kb) { k.box(kb, 0); }},
      {"DEFINE_BOX_TITLE", [](S& k, const KeywordBlock& kb) { k.box(kb, 1); }},
  };
  return dispatch(*this, table, b);
}

void SourceKeywords::injection(const KeywordBlock& b, size_t first) {
  auto at = [&](size_t c) { return Where{file_of(b), b.name, b.cards[c].line}; };
  if (b.cards.size() < first + 2)
    fail(Where{file_of(b), b.name, b.line},
         "expects card 1 (PID, SID, XC, YC, ZC, XL, YL, CID) and card 2 "
         "(RMASS, RMIN, RMAX, VX, VY, VZ, TBEG, TEND)");
  if (b.cards.size() > first + 3) fail(at(first + 3), "unexpected extra card (one injection per keyword)");
  InjectionCard ic;
  ic.where = at(first);
  Injection& in = ic.injection;
  const CardFields f1(b.cards[first], kInjection1, at(first));
  ic.pid = f1.integer(0, 0);
  in.node_set = f1.integer(1, 0);
  in.centre = {f1.real(2), f1.real(3), f1.real(4)};
  in.length_x = f1.real(5);
  in.length_y = f1.real(6);
  if (ic.pid <= 0) fail(at(first), "field PID must be a positive part id (the new spheres' part)");
  if (f1.integer(7, 0) != 0)
    fail(at(first),
         "field CID (a local coordinate system) is not supported: the rectangle lies in the global "
         "x-y plane; leave CID 0");
  const Where w2 = at(first + 1);
  const CardFields f2(b.cards[first + 1], kInjection2, w2);
  in.mass_rate = f2.real(0);
  in.r_min = f2.real(1);
  in.r_max = f2.real(2);
  in.velocity = {f2.real(3), f2.real(4), f2.real(5)};
  in.t_begin = f2.real(6, 0.0);
  in.t_end = f2.blank(7) ? 1e20 : f2.real(7);
  if (FieldCheck e = in.check()) check(Injection::on_card1(e->field) ? at(first) : w2, e);
  if (b.cards.size() > first + 2) {
    const Where w3 = at(first + 2);
    const CardFields f3(b.cards[first + 2], kInjection3, w3);
    const int64_t ifunc = f3.integer(0, 0);
    if (ifunc != 0 && ifunc != 1)
      fail(w3, "field IFUNC must be 0 (radii uniform in [RMIN, RMAX]) or 1 (Gaussian, truncated)");
    in.radii = ifunc == 1 ? Injection::Radii::Gaussian : Injection::Radii::Uniform;
    const int64_t seed = f3.integer(1, 0);
    if (seed < 0) fail(w3, "field SEED must not be negative (0 or blank: the injection's number)");
    in.seed = static_cast<uint64_t>(seed);
  }
  // Without a seed each injection still draws its own stream.
  if (in.seed == 0) in.seed = injections_.size() + 1;
  injections_.push_back(ic);
}

void SourceKeywords::region(const KeywordBlock& b, size_t first) {
  if (b.cards.size() < first + 1)
    fail(Where{file_of(b), b.name, b.line}, "expects card 1 (ID, TYPE, XM, YM, ZM, TBIRTH, TDEATH, NFREQ)");
  const Where w{file_of(b), b.name, b.cards[first].line};
  if (b.cards.size() > first + 1)
    fail(Where{file_of(b), b.name, b.cards[first + 1].line}, "unexpected extra card");
  const CardFields f(b.cards[first], kRegion, w);
  RegionCard rc;
  rc.where = w;
  rc.box = f.integer(0, 0);
  const int64_t type = f.integer(1, 0);
  if (type != 1)
    fail(w, "field TYPE = " + std::to_string(type) + " is not supported: only 1 (a *DEFINE_BOX) is");
  if (rc.box <= 0) fail(w, "field ID must be a positive *DEFINE_BOX id");
  rc.margin = {f.real(2, 0.0), f.real(3, 0.0), f.real(4, 0.0)};
  for (int k = 0; k < 3; ++k)
    if (!(rc.margin[k] >= 0.0)) fail(w, "fields XM, YM, ZM (margins) must not be negative");
  if (!regions_.empty()) fail(w, "only one *DEFINE_DE_ACTIVE_REGION is supported");
  regions_.push_back(rc);
}

void SourceKeywords::box(const KeywordBlock& b, size_t first) {
  if (b.cards.size() < first + 1)
    fail(Where{file_of(b), b.name, b.line}, "expects card 1 (BOXID, XMN, XMX, YMN, YMX, ZMN, ZMX)");
  const Where w{file_of(b), b.name, b.cards[first].line};
  const CardFields f(b.cards[first], kBox, w);
  const int64_t id = f.integer(0, 0);
  if (id <= 0) fail(w, "field BOXID must be a positive id");
  if (boxes_.count(id)) fail(w, "box " + std::to_string(id) + " is defined twice");
  Box bx{{f.real(1), f.real(3), f.real(5)}, {f.real(2), f.real(4), f.real(6)}};
  for (int k = 0; k < 3; ++k)
    if (!(bx.hi[k] > bx.lo[k]))
      fail(w, std::string("field ") + "XYZ"[k] + "MX must exceed " + "XYZ"[k] + "MN");
  boxes_[id] = bx;
}

void SourceKeywords::build(Model& model) const {
  for (const InjectionCard& ic : injections_) {
    Injection in = ic.injection;
    for (size_t k = 0; k < model.parts.size(); ++k)
      if (model.parts[k].id == ic.pid) in.part = static_cast<int32_t>(k);
    if (in.part < 0) fail(ic.where, "part " + std::to_string(ic.pid) + " is not a sphere part (*PART)");
    model.injections.push_back(in);
  }
  for (const RegionCard& rc : regions_) {
    const auto it = boxes_.find(rc.box);
    if (it == boxes_.end()) fail(rc.where, "box " + std::to_string(rc.box) + " is not defined (*DEFINE_BOX)");
    // LS-DYNA's margins: each side moves out by the factor times the length.
    const Vec3 len = it->second.hi - it->second.lo;
    model.active_region.active = true;
    for (int k = 0; k < 3; ++k) {
      model.active_region.lo[k] = it->second.lo[k] - rc.margin[k] * len[k];
      model.active_region.hi[k] = it->second.hi[k] + rc.margin[k] * len[k];
    }
  }
}

}  // namespace demfem::io
