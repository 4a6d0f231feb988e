// Reading *DEMFEM_GENERATE and *DEMFEM_RADIUS_EXPANSION (lab_keywords.hpp).
#include "lab_keywords.hpp"

namespace demfem::io {
namespace {

const Layout kGenerate = {{"PID", 10}, {"N", 10}, {"RMIN", 10}, {"RMAX", 10}, {"SEED", 10}, {"RID", 10}};
const Layout kExpansion = {{"RID", 10}, {"MODE", 10}, {"TARGET", 10}, {"RATE", 10}};
const Layout kVolume = {{"ID", 10}, {"PSID", 10}, {"DT", 10}};

}  // namespace

bool LabKeywords::read(const KeywordBlock& b) {
  using L = LabKeywords;
  static const std::vector<KeywordEntry<L>> table = {
      {"DEMFEM_GENERATE", [](L& k, const KeywordBlock& kb) { k.generate(kb); }},
      {"DEMFEM_RADIUS_EXPANSION", [](L& k, const KeywordBlock& kb) { k.expansion(kb); }},
      {"DEMFEM_MEASURE_VOLUME", [](L& k, const KeywordBlock& kb) { k.volume(kb); }},
  };
  return dispatch(*this, table, b);
}

// One card per generation: PID, N, RMIN, RMAX, SEED, RID.
void LabKeywords::generate(const KeywordBlock& b) {
  need_cards(b, 1);
  for (const Card& card : b.cards) {
    const Where w = at(b, card.line);
    const CardFields f(card, kGenerate, w);
    GenerateCard gc{{}, f.integer(0, 0), f.integer(5, 0), w};
    gc.g.count = f.integer(1, 0);
    gc.g.r_min = f.real(2);
    gc.g.r_max = f.real(3, gc.g.r_min);
    const int64_t seed = f.integer(4, 1);
    if (gc.pid <= 0) fail(w, "field PID must be a positive part id");
    if (gc.rid <= 0) fail(w, "field RID must be a positive region id (*DEMFEM_MEASURE_REGION)");
    if (seed < 0) fail(w, "field SEED must not be negative");
    gc.g.seed = static_cast<uint64_t>(seed);
    // The rules that need no region (those come at build).
    if (!(gc.g.count > 0 && gc.g.count <= 2147483647)) fail(w, "field N must lie in [1, 2147483647]");
    check(w, rule::positive("RMIN", gc.g.r_min));
    if (!(gc.g.r_max >= gc.g.r_min)) fail(w, "field RMAX must not be below RMIN");
    generations_.push_back(gc);
  }
}

// One card: RID, MODE, TARGET, RATE (the rules: RadiusExpansion::check).
void LabKeywords::expansion(const KeywordBlock& b) {
  need_cards(b, 1);
  at_most_cards(b, 1);
  const Where w = at(b, b.cards[0].line);
  if (expansion_.region_id != 0)
    fail(w, "a deck has one radius expansion (another is on line " + std::to_string(expansion_where_.line) +
                ")");
  const CardFields f(b.cards[0], kExpansion, w);
  world::RadiusExpansion e;
  e.region_id = f.integer(0, 0);
  const int64_t mode = f.integer(1, 1);
  e.mode = static_cast<world::RadiusExpansion::Target>(mode == 1 || mode == 2 ? mode : 0);
  e.target = f.real(2);
  e.rate = f.real(3);
  check(w, e.check());
  expansion_ = e;
  expansion_where_ = w;
}

// One card per volume: ID, PSID (a *SET_PART_LIST of FE parts), DT.
void LabKeywords::volume(const KeywordBlock& b) {
  need_cards(b, 1);
  for (const Card& card : b.cards) {
    const Where w = at(b, card.line);
    const CardFields f(card, kVolume, w);
    VolumeCard vc{{}, f.integer(1, 0), w};
    vc.v.id = f.integer(0, 0);
    vc.v.dt = f.real(2, 0.0);
    vc.v.parts = {0};  // checked with its parts at build
    check(w, vc.v.check());
    if (vc.psid <= 0) fail(w, "field PSID must be a positive part set id (*SET_PART_LIST)");
    volumes_.push_back(vc);
  }
}

void LabKeywords::build_volumes(world::WorldModel& model,
                                const std::map<int64_t, std::vector<int64_t>>& part_sets) const {
  for (const VolumeCard& vc : volumes_) {
    world::VolumeMeasure v = vc.v;
    v.parts.clear();
    const auto it = part_sets.find(vc.psid);
    if (it == part_sets.end())
      fail(vc.where, "field PSID: part set " + str(vc.psid) + " is not defined (*SET_PART_LIST)");
    for (int64_t pid : it->second) {
      const int32_t p = model.fem.part_index(pid);
      if (p < 0) fail(vc.where, "field PSID: part " + str(pid) + " is not an FE part (shells or membranes)");
      v.parts.push_back(p);
    }
    for (const world::VolumeMeasure& q : model.volume_measures)
      if (q.id == v.id) fail(vc.where, "volume " + str(v.id) + " is defined twice");
    model.volume_measures.push_back(v);
  }
}

int64_t LabKeywords::build(world::WorldModel& model, int64_t first_id,
                           std::vector<std::pair<int64_t, uint32_t>>& index_of) const {
  auto region = [&](int64_t rid, const Where& w) -> const MeasureRegion& {
    for (const MeasureRegion& r : model.measure_regions)
      if (r.id == rid) return r;
    fail(w, "field RID: region " + str(rid) + " is not defined (*DEMFEM_MEASURE_REGION)");
  };
  int64_t next = first_id;
  for (const GenerateCard& gc : generations_) {
    SphereGeneration g = gc.g;
    for (size_t k = 0; k < model.dem.parts.size(); ++k)
      if (model.dem.parts[k].id == gc.pid) g.part = static_cast<int32_t>(k);
    if (g.part < 0) fail(gc.where, "field PID: part " + str(gc.pid) + " is not a part of discrete spheres");
    g.region = region(gc.rid, gc.where);
    g.first_id = next;
    const Part& part = model.dem.parts[static_cast<size_t>(g.part)];
    const double density = model.dem.materials[static_cast<size_t>(part.material)].density;
    const size_t before = model.spheres.size();
    try {
      generate_spheres(g, density, model.spheres);
    } catch (const Error& e) {
      fail(gc.where, e.what());
    }
    for (size_t i = before; i < model.spheres.size(); ++i)
      index_of.emplace_back(model.spheres.id[i], static_cast<uint32_t>(i));
    next += g.count;
  }
  if (expansion_.region_id != 0) {
    region(expansion_.region_id, expansion_where_);
    model.expansion = expansion_;
  }
  return next;
}

}  // namespace demfem::io
