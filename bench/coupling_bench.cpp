// The cost of the DE-to-surface coupling in a step: 10^5 spheres (r = 1 mm,
// two layers at rest) on the floor of a rigid box of ~10^5 triangles, and the
// same on a deforming membrane floor. Prints, per step, the time of the DEM
// step (sphere-sphere), the FE step and the coupling (broad phase included),
// and the time per contact of each contact kind.
//   demfem_coupling_bench [box|membrane] [spheres] [steps] [fcl|grid]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>

#include "demfem/core/simulation.hpp"
#include "demfem/coupling/coupling.hpp"
#include "demfem/fem/structure.hpp"

namespace {

using namespace demfem;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// A floor [0, L]^2 of n x n quads split into triangles, plus (for the box)
// 4 walls of n x h triangles-pairs each; normals point into the box.
void floor_and_walls(fem::Model& m, int32_t part, double L, int n, int wall_rows, double wall_h, double t) {
  auto node = [&](double x, double y, double z) {
    return m.add_node(static_cast<int64_t>(m.nodes()) + 1, {x, y, z});
  };
  int64_t eid = 1;
  auto grid = [&](auto where, int nu, int nv) {
    std::vector<int32_t> idx;
    for (int v = 0; v <= nv; ++v)
      for (int u = 0; u <= nu; ++u) {
        const Vec3 x = where(u, v);
        idx.push_back(node(x.x, x.y, x.z));
      }
    auto at = [&](int u, int v) { return idx[static_cast<size_t>(v * (nu + 1) + u)]; };
    for (int v = 0; v < nv; ++v)
      for (int u = 0; u < nu; ++u) {
        m.add_shell(eid++, part, {at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u + 1, v + 1)}, t);
        m.add_shell(eid++, part, {at(u, v), at(u + 1, v + 1), at(u, v + 1), at(u, v + 1)}, t);
      }
  };
  const double h = L / n;
  grid([&](int u, int v) { return Vec3{u * h, v * h, 0.0}; }, n, n);
  if (wall_rows == 0) return;
  const double hz = wall_h / wall_rows;
  grid([&](int u, int v) { return Vec3{u * h, 0.0, v * hz}; }, n, wall_rows);      // y = 0, normal +y
  grid([&](int u, int v) { return Vec3{L - u * h, L, v * hz}; }, n, wall_rows);    // y = L, normal -y
  grid([&](int u, int v) { return Vec3{0.0, L - u * h, v * hz}; }, n, wall_rows);  // x = 0
  grid([&](int u, int v) { return Vec3{L, u * h, v * hz}; }, n, wall_rows);        // x = L
}

}  // namespace

int main(int argc, char** argv) {
  const bool membrane = argc > 1 && !std::strcmp(argv[1], "membrane");
  const size_t n_spheres = argc > 2 ? static_cast<size_t>(std::atof(argv[2])) : 100000;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 100;
  const bool grid = argc > 4 && !std::strcmp(argv[4], "grid");
  const double r = 1e-3, t = 1e-3;
  // Spheres: square layers of spacing 1.998 r (touching neighbours), the
  // second layer in the hollows of the first.
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n_spheres) / 2.0)));
  const double L = per_row * 1.998 * r + 4.0 * r;
  Model dm;
  dm.materials.push_back({1, 2500.0, 1e7, 0.3});
  Part dp;
  dp.id = 1;
  dp.material = 0;
  dm.parts.push_back(dp);
  dm.de.law = NormalLaw::Hertz;
  dm.de.cor = 0.5;
  dm.de.fric = 0.5;
  Loading loading;
  loading.body_loads.push_back({2, -1, 9.81});
  TimeControl time;
  time.end_time = 1.0;
  time.dtinit = 8e-6;
  Particles p;
  for (size_t k = 0; k < n_spheres; ++k) {
    const size_t layer = k / (static_cast<size_t>(per_row) * per_row);
    const size_t in = k % (static_cast<size_t>(per_row) * per_row);
    const double x =
        2.0 * r + 1.998 * r * (static_cast<double>(in % per_row) + 0.5 * static_cast<double>(layer % 2));
    const double y =
        2.0 * r + 1.998 * r * (static_cast<double>(in / per_row) + 0.5 * static_cast<double>(layer % 2));
    const double z = 0.5 * t + r * 0.999 + static_cast<double>(layer) * 1.41 * r;
    const double mass = 4.0 / 3.0 * std::numbers::pi * r * r * r * 2500.0;
    p.add(static_cast<int64_t>(k + 1), 0, r, mass, 0.4 * mass * r * r, {x, y, z});
  }
  fem::Model fm;
  fem::Material mat;
  mat.id = 2;
  mat.density = membrane ? 1100.0 : 7850.0;
  mat.youngs = membrane ? 2e7 : 2e11;
  mat.poisson = 0.3;
  mat.kind = membrane ? fem::MaterialKind::Elastic : fem::MaterialKind::Rigid;
  mat.cmo = 1;
  mat.con1 = 7;
  mat.con2 = 7;
  fm.add_material(mat);
  fem::Part fp;
  fp.id = 2;
  fp.material = 0;
  fp.formulation = membrane ? fem::Formulation::Membrane : fem::Formulation::BelytschkoTsay;
  fm.add_part(fp);
  // ~1e5 triangles: the box's floor 180^2 x 2 and walls 4 x 180 x 24 x 2; the
  // membrane's floor 224^2 x 2, edges fixed.
  const int n = membrane ? 224 : 180;
  floor_and_walls(fm, 0, L, n, membrane ? 0 : 24, 0.02, t);
  if (membrane)
    for (size_t i = 0; i < fm.nodes(); ++i) {
      const Vec3 x = fm.x0[i];
      if (x.x < 1e-9 || x.y < 1e-9 || x.x > L - 1e-9 || x.y > L - 1e-9)
        fm.constraints.push_back({static_cast<int32_t>(i), 7u});
    }
  Simulation dem(std::move(dm), std::move(p), loading, time);
  fem::Structure fem(std::move(fm), loading);
  const double dt = std::min(dem.dt(), fem.stable_time_step());
  dem.set_time_step(dt);
  fem.set_time_step(dt);
  coupling::CouplingDefinition def;
  def.frics = 0.5;
  def.damp = 0.3;
  def.surface_parts = {0};
  for (size_t i = 0; i < dem.size(); ++i) def.spheres.push_back(dem.particles().id[i]);
  coupling::DeSurfaceCoupling cpl(std::move(def), dem, fem,
                                  grid ? coupling::BroadPhaseKind::Grid : coupling::BroadPhaseKind::FclTree);
  // The first call searches (broad phase: FCL's tree built, or the grid, then
  // the exact pruning); the calls of the loop below do not (a bed at rest).
  const auto s0 = Clock::now();
  cpl.add_forces(dem, fem);
  const double t_search = seconds(s0, Clock::now());
  double t_dem = 0.0, t_fem = 0.0, t_cpl = 0.0, dem_contacts = 0.0, cpl_contacts = 0.0;
  const int64_t searches0 = cpl.searches();
  for (int k = 0; k < 20 + steps; ++k) {
    const auto a = Clock::now();
    dem.step();
    const auto b = Clock::now();
    fem.step();
    const auto c = Clock::now();
    cpl.add_forces(dem, fem);
    const auto d = Clock::now();
    if (k < 20) continue;
    t_dem += seconds(a, b);
    t_fem += seconds(b, c);
    t_cpl += seconds(c, d);
    dem_contacts += static_cast<double>(dem.contacts());
    cpl_contacts += static_cast<double>(cpl.contacts());
  }
  const double total = t_dem + t_fem + t_cpl;
  std::printf("%s floor, %zu spheres, %zu triangles, %s broad phase, dt %.3g, %d steps\n",
              membrane ? "membrane" : "rigid box", dem.size(), fem.elements(), grid ? "grid" : "FCL tree", dt,
              steps);
  std::printf(
      "  per step: DEM %.3f ms (%.0f sphere-sphere contacts, %.1f ns each), FE %.3f ms, coupling %.3f ms "
      "(%.0f sphere-segment contacts, %.1f ns each; %.0f candidates; %lld searches)\n",
      1e3 * t_dem / steps, dem_contacts / steps, 1e9 * t_dem / dem_contacts, 1e3 * t_fem / steps,
      1e3 * t_cpl / steps, cpl_contacts / steps, 1e9 * t_cpl / cpl_contacts,
      static_cast<double>(cpl.candidates()), static_cast<long long>(cpl.searches() - searches0));
  std::printf("  coupling share of the step: %.1f %%\n", 100.0 * t_cpl / total);
  std::printf(
      "  a search (first call, contacts included): %.1f ms, %.2f us per sphere; every BSORT = 100 steps "
      "that is %.3f ms per step\n",
      1e3 * t_search, 1e6 * t_search / static_cast<double>(dem.size()), 1e3 * t_search / 100.0);
  return 0;
}
