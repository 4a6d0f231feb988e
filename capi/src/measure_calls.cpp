// Measurement regions by calls: the definition (the rules are
// MeasureRegion::check's, said in the struct's field names) and what a
// region holds now.
#include <cstring>

#include "building.hpp"

namespace demfem::capi {
namespace {

demfem_measure_region_def region_default() {
  demfem_measure_region_def d{};
  d.size = sizeof(demfem_measure_region_def);
  d.type = DEMFEM_REGION_BOX;
  return d;
}

const std::vector<MeasureRegion>& regions_of(const Handle* w) {
  return w->world ? w->world->measure_regions() : w->model.measure_regions;
}

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_measure_region_def_init(demfem_measure_region_def* def, int64_t size) {
  return init_def(def, size, region_default(), "demfem_measure_region_def_init");
}

demfem_status demfem_measure_region_add(demfem_world* c_world, const demfem_measure_region_def* def,
                                        demfem_id* region) {
  auto* world = handle(c_world);
  return guard(world, "demfem_measure_region_add", [&] {
    need_building(world);
    need(region, "region");
    const demfem_measure_region_def d = read_def(def, region_default(), "def");
    MeasureRegion r;
    r.id = d.id;
    r.shape = static_cast<MeasureRegion::Shape>(d.type == 1 || d.type == 2 ? d.type : 0);
    r.dt = d.dt;
    r.a = {d.x1, d.y1, d.z1};
    r.b = {d.x2, d.y2, d.z2};
    r.radius = d.r;
    // Every field's C name is its keyword name in lower case.
    if (const FieldCheck e = r.check())
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->" + c_field_name(e->field) + " " + e->rule);
    std::vector<MeasureRegion>& regions = world->model.measure_regions;
    need_unique_id(regions, r.id, "region");
    regions.push_back(r);
    *region = make_id(world, Kind::MeasureRegion, regions.size() - 1);
  });
}

demfem_status demfem_measure_region_find(const demfem_world* c_world, int64_t region_id, demfem_id* region) {
  auto* world = handle(c_world);
  return guard(world, "demfem_measure_region_find", [&] {
    need_world(world);
    need(region, "region");
    *region = 0;
    const std::vector<MeasureRegion>& regions = regions_of(world);
    for (size_t k = 0; k < regions.size(); ++k)
      if (regions[k].id == region_id) {
        *region = make_id(world, Kind::MeasureRegion, k);
        return;
      }
    fail(DEMFEM_STATUS_INVALID_ARGUMENT,
         "there is no measurement region with id " + std::to_string(region_id));
  });
}

demfem_status demfem_measure(const demfem_world* c_world, demfem_id region, demfem_measurement* out) {
  auto* world = handle(c_world);
  return guard(world, "demfem_measure", [&] {
    const world::World& w = need_running(world);
    need(out, "out");
    if (out->size < static_cast<int64_t>(sizeof(int64_t)) ||
        out->size > static_cast<int64_t>(sizeof(demfem_measurement)))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "out->size must be set to sizeof(demfem_measurement)");
    const size_t k = index_of(world, region, Kind::MeasureRegion, w.measure_regions().size(), "region");
    Measurement m;
    if (w.measure(k, m) != Status::Ok)
      fail(DEMFEM_STATUS_WRONG_PHASE, "the contact forces of this step were not kept");
    demfem_measurement c{};
    c.size = out->size;
    c.time = m.time;
    c.spheres = m.spheres;
    c.solid_fraction = m.solid_fraction;
    c.coordination = m.coordination;
    c.coordination_mech = m.coordination_mech;
    for (int j = 0; j < 6; ++j) c.stress[j] = m.stress[static_cast<size_t>(j)];
    std::memcpy(out, &c, static_cast<size_t>(out->size));
  });
}

}  // extern "C"
