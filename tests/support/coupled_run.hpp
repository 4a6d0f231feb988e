#pragma once
// A coupled run by calls, for the coupling tests: DEM spheres, FE
// structures and one DE-to-surface coupling stepped together with one step,
// in the order run_case uses (DEM step, FE step, coupling forces).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "demfem/core/simulation.hpp"
#include "demfem/coupling/coupling.hpp"
#include "demfem/fem/structure.hpp"
#include "support/builders.hpp"
#include "support/fem_builders.hpp"

namespace demfem::test {

struct CoupledRun {
  std::optional<Simulation> dem;
  std::optional<fem::Structure> fem;
  std::optional<coupling::DeSurfaceCoupling> coupling;

  // `def.spheres` empty: every sphere is coupled; `def.surface_parts` empty:
  // every FE part is the surface. `dt` <= 0: the smallest of the DEM's, the
  // structure's and the coupling's stable steps, as run_case takes it. The
  // DEM and the structure may have loadings of their own here (a World
  // gives both the one of its model).
  CoupledRun(Model dem_model, Particles spheres, fem::Model fem_model, coupling::CouplingDefinition def,
             double dt, coupling::BroadPhaseKind kind = coupling::BroadPhaseKind::FclTree,
             Loading dem_loading = {}, Loading fem_loading = {}, TimeControl time = {}) {
    if (def.spheres.empty()) def.spheres = spheres.id;
    if (def.surface_parts.empty())
      for (size_t k = 0; k < fem_model.parts.size(); ++k)
        def.surface_parts.push_back(static_cast<int32_t>(k));
    dem.emplace(std::move(dem_model), std::move(spheres), std::move(dem_loading), time);
    fem.emplace(std::move(fem_model), std::move(fem_loading), time.tssfac);
    coupling.emplace(std::move(def), *dem, *fem, kind);
    if (!(dt > 0.0)) dt = std::min({dem->dt(), fem->stable_time_step(), coupling->stable_time_step(*dem)});
    dem->set_time_step(dt);
    fem->set_time_step(dt);
    EXPECT_EQ(coupling->add_forces(*dem, *fem), Status::Ok);  // the forces of t = 0
  }

  Status step() {
    Status s = dem->step();
    if (s != Status::Ok) return s;
    s = fem->step();
    if (s != Status::Ok) return s;
    return coupling->add_forces(*dem, *fem);
  }

  Vec3 surface_force() const {
    Vec3 f;
    for (const coupling::SurfaceForce& s : coupling->surface_forces()) f += s.force;
    return f;
  }
};

// Half the thickness of fixed_rigid_plate's shells: the surface a sphere
// touches lies this far from the mid-plane (SFT = 1).
constexpr double kPlateHalfThickness = 0.5e-3;

// A rigid, fixed (CMO = 1, CON1 = CON2 = 7) square plate of nx x nx quads
// (or triangles), side `side`, centred at the origin in the plane z = 0,
// rotated by `tilt` about the y axis; E large (a rigid plane for Hertz).
inline fem::Model fixed_rigid_plate(double side, int nx, double tilt = 0.0, bool triangles = false,
                                    double thickness = 2.0 * kPlateHalfThickness) {
  fem::Model m;
  const int32_t mi = m.add_material(held_rigid(1, 7850.0, 1e15, 0.3));
  const int32_t part = m.add_part(test::part(1, mi, fem::Formulation::BelytschkoTsay));
  const Grid g = add_plate(m, part, side, side, nx, nx, thickness);
  if (triangles) {
    fem::ElementBlock& b = m.blocks[0];
    fem::ElementBlock split;
    split.part = b.part;
    for (size_t k = 0; k < b.size(); ++k) {
      const auto q = b.node[k];
      split.id.push_back(2 * b.id[k] - 1);
      split.node.push_back({q[0], q[1], q[2], q[2]});
      split.thickness.push_back(b.thickness[k]);
      split.id.push_back(2 * b.id[k]);
      split.node.push_back({q[0], q[2], q[3], q[3]});
      split.thickness.push_back(b.thickness[k]);
    }
    b = split;
  }
  (void)g;
  const double c = std::cos(tilt), s = std::sin(tilt);
  for (Vec3& x : m.x0) {
    const Vec3 local{x.x - 0.5 * side, x.y - 0.5 * side, x.z};
    x = {c * local.x + s * local.z, local.y, -s * local.x + c * local.z};
  }
  return m;
}

}  // namespace demfem::test
