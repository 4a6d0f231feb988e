// Isotropic compression of a simple-cubic lattice of equal spheres inside a
// membrane with the linear law (the soil laboratory's analytic check of the
// membrane, its follower pressure, the sphere-membrane coupling and the
// contact law together). The lattice, 4 x 4 x 8 spheres of radius R, sits
// in six membrane sheets whose nodes lie on the outer spheres' outer points,
// so each sheet is flat between them and a pressure p on it reaches the
// spheres through its nodes. Across any plane between two layers the
// contacts then carry p times the sheet's area, (n_b - 1)(n_c - 1) (2R)^2
// for n_b x n_c rows: the rows' mean contact force is
// F = p (2R)^2 (n_b - 1)(n_c - 1) / (n_b n_c) (p (2R)^2 far from the
// sheet's edges), its overlap F / K (NORMK < 0: K itself), and the rows'
// mean strain from their end spheres' centres F / (2 R K). Friction keeps
// the lattice stable (without it a row slides along its axis at no cost
// and the simple-cubic lattice shears away) and shares load between rows
// (the rows next to the sheets' edges carry more), not its mean.
//
// Why the sheets are separate and the pressure modest: the edges of a
// closed box, unsupported between two faces, buckle under the compression
// the lattice's strain puts in the membrane (an FE membrane has no bending
// stiffness), and a node pressed onto a sphere's top is stable only while
// the membrane's stiffness E t exceeds the node's load over the radius
// (p 4 R, 80 N/m here against E t = 280 N/m). The membrane's own share of
// the load, E t eps over the sheets crossing a plane, is below 0.1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "demfem/world/world.hpp"
#include "support/builders.hpp"
#include "support/fem_builders.hpp"

namespace demfem::world {
namespace {

constexpr int kNx = 4, kNz = 8;  // spheres along x and y, and along z (height twice the width)
constexpr double kR = 1e-3, kRho = 2650.0, kK = 2e5, kP = 20e3;
constexpr double kMembraneE = 1.4e6, kMembraneT = 0.2e-3;

// A face's grid lines along one axis: the planes of the spheres' centres.
std::vector<double> grid_lines(int spheres) {
  std::vector<double> c;
  for (int i = 0; i < spheres; ++i) c.push_back(2 * kR * i);
  return c;
}

// The face's offset from the spheres' centres: their outer points.
constexpr double kFace = kR;

struct Lattice {
  WorldModel model;
  std::map<std::array<int, 3>, int64_t> sphere;  // lattice index -> sphere node id
};

Lattice lattice_in_membrane() {
  Lattice l;
  WorldModel& m = l.model;
  m.dem = test::one_material(kRho, 1e7, 0.25);
  m.dem.de.normk = -kK;
  m.dem.de.ndamp = 0.5;
  m.dem.de.fric = 0.5;
  m.dem.de.tdamp = 0.5;
  int64_t id = 1;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNx; ++j)
      for (int i = 0; i < kNx; ++i) {
        l.sphere[{i, j, k}] = id;
        test::add_sphere(m.spheres, m.dem, id++, kR, {2 * kR * i, 2 * kR * j, 2 * kR * k});
      }
  // The membrane: as heavy per node as a sphere (density scaling; the
  // static answer does not depend on it), damped by *DAMPING_GLOBAL.
  const double node_area = 4 * kR * kR;
  const double membrane_rho = test::sphere_mass(kR, kRho) / (kMembraneT * node_area);
  const int32_t mi = m.fem.add_material(test::elastic(2, membrane_rho, kMembraneE, 0.49));
  const int32_t part = m.fem.add_part(test::part(2, mi, fem::Formulation::Membrane));
  const std::array<std::vector<double>, 3> lines = {grid_lines(kNx), grid_lines(kNx), grid_lines(kNz)};
  std::map<std::array<int, 3>, int32_t> node;
  auto node_at = [&](const std::array<int, 3>& g) {
    auto it = node.find(g);
    if (it != node.end()) return it->second;
    Vec3 x;
    for (int a = 0; a < 3; ++a)
      x[a] = g[a] < 0
                 ? lines[a].front() - kFace
                 : (g[a] >= static_cast<int>(lines[a].size()) ? lines[a].back() + kFace : lines[a][g[a]]);
    const int32_t n = m.fem.add_node(100001 + static_cast<int64_t>(node.size()), x);
    return node[g] = n;
  };
  Loading& loading = m.loading;
  loading.curves.push_back(test::curve(1, {0.0, 2e-3, 1.0}, {0.0, 1.0, 1.0}));
  int64_t eid = 1;
  // Each face: axis a at its first or last grid line, running axes (b, c)
  // cyclic so that the quad's normal points out of the box on the far side.
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const int nb = static_cast<int>(lines[b].size()), nc = static_cast<int>(lines[c].size());
      for (int u = 0; u + 1 < nb; ++u)
        for (int v = 0; v + 1 < nc; ++v) {
          auto at = [&](int du, int dv) {
            std::array<int, 3> g{};
            g[a] =
                side ? static_cast<int>(lines[a].size()) : -1;  // beyond the last centre, or before the first
            g[b] = u + du;
            g[c] = v + dv;
            return node_at(g);
          };
          std::array<int32_t, 4> q = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          if (side == 0) std::swap(q[1], q[3]);
          m.fem.add_shell(eid++, part, q, kMembraneT);
          fem::SegmentPressure sp;
          sp.node = q;
          sp.curve = 0;
          sp.scale = kP;
          m.fem.pressures.push_back(sp);
        }
    }
  m.fem.damping.value = 2000.0;
  coupling::CouplingDefinition cd;
  cd.damp = 0.3;
  cd.sft = 0.0;  // the membrane's contact face is its mid-surface, on the spheres' outer points
  for (int64_t s = 1; s < id; ++s) cd.spheres.push_back(s);
  cd.surface_parts = {part};
  m.couplings.push_back(cd);
  m.time.end_time = 1.0;
  return l;
}

TEST(TriaxialLattice, IsotropicCompressionInTheMembraneGivesTheAnalyticStrain) {
  Lattice l = lattice_in_membrane();
  World w(std::move(l.model));
  // The run keeps its spheres in its own order: find them by id.
  auto at = [&](const std::array<int, 3>& g) {
    const auto& ids = w.dem().particles().id;
    return static_cast<size_t>(std::find(ids.begin(), ids.end(), l.sphere.at(g)) - ids.begin());
  };
  const std::array<int, 3> size = {kNx, kNx, kNz};
  // The mean strain of the rows along `axis`, from their end spheres' centres.
  auto row_strain = [&](int axis) {
    const auto& x = w.dem().particles().x;
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    double sum = 0.0;
    for (int i = 0; i < size[b]; ++i)
      for (int j = 0; j < size[c]; ++j) {
        std::array<int, 3> first{}, last{};
        first[b] = last[b] = i;
        first[c] = last[c] = j;
        last[axis] = size[axis] - 1;
        sum += 1.0 - (x[at(last)][axis] - x[at(first)][axis]) / (2 * kR * (size[axis] - 1));
      }
    return sum / (size[b] * size[c]);
  };
  // The pressure ramps over 2 ms (40 periods of a sphere on one contact
  // spring) and holds: the lattice is still to 1e-6 of its strain from 3 ms.
  while (w.time() < 6e-3) ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    // The face's loaded area (between its outer rows' centres) over its rows.
    const double force = kP * 4 * kR * kR * (size[b] - 1) * (size[c] - 1) / (size[b] * size[c]);
    const double strain = force / (kK * 2 * kR);
    std::printf("axis %d: strain %.6g, analytic %.6g (%+.3g %%)\n", axis, row_strain(axis), strain,
                100 * (row_strain(axis) / strain - 1));
    EXPECT_NEAR(row_strain(axis) / strain, 1.0, 0.01) << "axis " << axis;  // measured -0.011 %
  }
}

}  // namespace
}  // namespace demfem::world
