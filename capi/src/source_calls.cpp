// Sources, sinks and bonds by calls: injections, the active region, bonds.
#include "building.hpp"

namespace demfem::capi {
namespace {

demfem_injection_def injection_default() {
  const Injection in;
  demfem_injection_def d{};
  d.size = sizeof(demfem_injection_def);
  d.t_begin = in.t_begin;
  d.t_end = in.t_end;
  d.radii = DEMFEM_RADII_UNIFORM;
  d.seed = static_cast<int64_t>(in.seed);
  return d;
}

const demfem_active_region_def kRegionDefault{sizeof(demfem_active_region_def), {0, 0, 0}, {0, 0, 0}};

demfem_bond_def bond_default() {
  const BondDefinition b;
  return {sizeof(demfem_bond_def), 0, b.pbn, b.pbs, b.pbn_s, b.pbs_s, b.sfa, b.alpha, b.bendsf, b.maxgap};
}

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_injection_def_init(demfem_injection_def* def, int64_t size) {
  return init_def(def, size, injection_default(), "demfem_injection_def_init");
}

demfem_status demfem_injection_add(demfem_world* c_world, const demfem_injection_def* def,
                                   demfem_id* injection) {
  auto* world = handle(c_world);
  return guard(world, "demfem_injection_add", [&] {
    need_building(world);
    need(injection, "injection");
    const demfem_injection_def d = read_def(def, injection_default(), "def");
    Injection in;
    in.part =
        static_cast<int32_t>(index_of(world, d.part, Kind::Part, world->model.dem.parts.size(), "def->part"));
    if (d.radii != DEMFEM_RADII_UNIFORM && d.radii != DEMFEM_RADII_GAUSSIAN)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->radii must be a DEMFEM_RADII_*");
    if (d.seed < 0) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->seed must not be negative");
    in.centre = vec(d.centre, 0);
    in.length_x = d.length_x;
    in.length_y = d.length_y;
    in.mass_rate = d.mass_rate;
    in.r_min = d.r_min;
    in.r_max = d.r_max;
    in.velocity = vec(d.velocity, 0);
    in.t_begin = d.t_begin;
    in.t_end = d.t_end;
    in.radii = d.radii == DEMFEM_RADII_GAUSSIAN ? Injection::Radii::Gaussian : Injection::Radii::Uniform;
    in.seed = static_cast<uint64_t>(d.seed);
    fail_field(in.check());
    world->model.dem.injections.push_back(in);
    *injection = make_id(world, Kind::Injection, world->model.dem.injections.size() - 1);
  });
}

demfem_status demfem_active_region_def_init(demfem_active_region_def* def, int64_t size) {
  return init_def(def, size, kRegionDefault, "demfem_active_region_def_init");
}

demfem_status demfem_active_region_set(demfem_world* c_world, const demfem_active_region_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_active_region_set", [&] {
    need_building(world);
    const demfem_active_region_def d = read_def(def, kRegionDefault, "def");
    need_finite_vec(d.lo, 1, "def->lo");
    need_finite_vec(d.hi, 1, "def->hi");
    for (int k = 0; k < 3; ++k)
      if (!(d.hi[k] > d.lo[k]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "def->hi[" + std::to_string(k) + "] must lie above def->lo[" + std::to_string(k) + "]");
    world->model.dem.active_region = {true, vec(d.lo, 0), vec(d.hi, 0)};
  });
}

demfem_status demfem_bond_def_init(demfem_bond_def* def, int64_t size) {
  return init_def(def, size, bond_default(), "demfem_bond_def_init");
}

demfem_status demfem_bond_add(demfem_world* c_world, const demfem_bond_def* def, demfem_id* bond) {
  auto* world = handle(c_world);
  return guard(world, "demfem_bond_add", [&] {
    need_building(world);
    need(bond, "bond");
    const demfem_bond_def d = read_def(def, bond_default(), "def");
    BondDefinition b;
    b.parts = world::sphere_parts(world->model.dem.parts.size(), sphere_part_index(world, d.spheres));
    need_positive(d.pbn, "def->pbn");
    need_positive(d.pbs, "def->pbs");
    need_nonnegative(d.pbn_s, "def->pbn_s");
    need_nonnegative(d.pbs_s, "def->pbs_s");
    need_positive(d.sfa, "def->sfa");
    need_fraction(d.alpha, "def->alpha");
    need_nonnegative(d.bendsf, "def->bendsf");
    need_finite(d.maxgap, "def->maxgap");
    b.pbn = d.pbn;
    b.pbs = d.pbs;
    b.pbn_s = d.pbn_s;
    b.pbs_s = d.pbs_s;
    b.sfa = d.sfa;
    b.alpha = d.alpha;
    b.bendsf = d.bendsf;
    b.maxgap = d.maxgap;
    world->model.dem.bonds.push_back(b);
    *bond = make_id(world, Kind::Bond, world->model.dem.bonds.size() - 1);
  });
}

}  // extern "C"
