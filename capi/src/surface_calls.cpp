// Couplings of spheres with FE surfaces, and the host surfaces (the C
// header's "Host surfaces" section).
#include "building.hpp"

namespace demfem::capi {
namespace {

demfem_coupling_def coupling_default() {
  const coupling::CouplingDefinition c;
  return {sizeof(demfem_coupling_def),
          0,
          0,
          c.frics,
          c.fricd,
          c.damp,
          c.sfp,
          c.sft,
          c.birth,
          c.death,
          {0, 0, 0},
          c.bsort,
          0};
}

demfem_host_surface_def host_default() {
  const world::HostSurfaceSpec h;
  const coupling::CouplingDefinition c;
  demfem_host_surface_def d{};
  d.size = sizeof(demfem_host_surface_def);
  d.nodes_per_element = 4;
  d.bsort = c.bsort;
  d.thickness = h.thickness;
  d.youngs = h.youngs;
  d.poisson = h.poisson;
  d.frics = c.frics;
  d.fricd = c.fricd;
  d.damp = c.damp;
  d.sfp = c.sfp;
  d.sft = c.sft;
  return d;
}

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_coupling_def_init(demfem_coupling_def* def, int64_t size) {
  return init_def(def, size, coupling_default(), "demfem_coupling_def_init");
}

demfem_status demfem_coupling_add(demfem_world* c_world, const demfem_coupling_def* def,
                                  demfem_id* coupling) {
  auto* world = handle(c_world);
  return guard(world, "demfem_coupling_add", [&] {
    need_building(world);
    need(coupling, "coupling");
    const demfem_coupling_def d = read_def(def, coupling_default(), "def");
    CouplingSpec spec;
    spec.sphere_part = sphere_part_index(world, d.spheres);
    spec.coupling.surface_parts = {static_cast<int32_t>(
        index_of(world, d.surface, Kind::FePart, world->model.fem.parts.size(), "def->surface"))};
    fill_coupling(world, spec.coupling, d.frics, d.fricd, d.damp, d.sfp, d.sft, d.bsort, d.belt_velocity);
    need_finite(d.birth, "def->birth");
    spec.coupling.birth = d.birth;
    spec.coupling.death = d.death;
    fail_field(spec.coupling.check());
    world->couplings.push_back(std::move(spec));
    *coupling = make_id(world, Kind::Coupling, world->couplings.size() - 1);
  });
}

demfem_status demfem_host_surface_def_init(demfem_host_surface_def* def, int64_t size) {
  return init_def(def, size, host_default(), "demfem_host_surface_def_init");
}

demfem_status demfem_host_surface_add(demfem_world* c_world, const demfem_host_surface_def* def,
                                      demfem_id* surface) {
  auto* world = handle(c_world);
  return guard(world, "demfem_host_surface_add", [&] {
    need_building(world);
    need(surface, "surface");
    const demfem_host_surface_def d = read_def(def, host_default(), "def");
    if (d.node_count < 3) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->node_count must be at least 3");
    if (d.element_count < 1) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->element_count must be at least 1");
    if (d.nodes_per_element != 3 && d.nodes_per_element != 4)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->nodes_per_element must be 3 or 4");
    need(d.positions, "def->positions");
    need(d.connectivity, "def->connectivity");
    need_finite_vec(d.positions, d.node_count, "def->positions");
    need_nonnegative(d.thickness, "def->thickness");
    fem::Material contact;  // the surface's E and PR, for the contact law only
    contact.kind = fem::MaterialKind::Null;
    contact.youngs = d.youngs;
    contact.poisson = d.poisson;
    fail_field(contact.check());
    world::HostSurfaceSpec h;
    h.sphere_part = sphere_part_index(world, d.spheres);
    for (int64_t k = 0; k < d.node_count; ++k) h.x0.push_back(vec(d.positions, static_cast<size_t>(k)));
    const int npe = d.nodes_per_element;
    for (int64_t e = 0; e < d.element_count; ++e) {
      std::array<int32_t, 4> seg{};
      for (int a = 0; a < npe; ++a) {
        const int64_t n = d.connectivity[npe * e + a];
        if (n < 0 || n >= d.node_count)
          fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->connectivity[" + std::to_string(npe * e + a) + "] = " +
                                                   std::to_string(n) + " lies outside [0, node_count)");
        seg[static_cast<size_t>(a)] = static_cast<int32_t>(n);
      }
      if (npe == 3) seg[3] = seg[2];
      h.segments.push_back(seg);
    }
    h.thickness = d.thickness;
    h.youngs = d.youngs;
    h.poisson = d.poisson;
    fill_coupling(world, h.coupling, d.frics, d.fricd, d.damp, d.sfp, d.sft, d.bsort, d.belt_velocity);
    world->model.hosts.push_back(std::move(h));
    *surface = make_id(world, Kind::HostSurface, world->model.hosts.size() - 1);
  });
}

}  // extern "C"
