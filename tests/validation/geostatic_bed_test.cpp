// The geostatic bed of the issue on pile driving: spheres generated loose in
// a cylindrical chamber (a rigid shell wall, a planar floor) and settled under
// gravity. Behind a frictionless wall the bed's vertical stress at depth is
// the weight above over the area (no arching onto the wall, Janssen's case
// with zero wall friction): the measurement regions' sigma_zz in layers
// against the weight of the spheres above each layer's cuts, from the
// settled positions, and against rho_bulk g z. The horizontal stress over the
// vertical one (K0) is reported beside Jaky's 1 - sin(phi).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "demfem/coupling/coupling.hpp"
#include "demfem/io/deck.hpp"
#include "demfem/world/world.hpp"

namespace demfem {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kChamber = 0.03;  // radius of the wall's mid-surface
constexpr double kRadius = 0.002;  // the spheres' (d = 4 mm: the chamber is 15 d across)
constexpr double kRho = 2650.0, kG = 9.81;
constexpr int kSpheres = 3000;
// Layers of the bed for the measurement regions (z from the floor).
const std::vector<std::pair<double, double>> kLayers = {{0.008, 0.020}, {0.020, 0.032}, {0.032, 0.044}};

// With `pile`: a rigid pile 12 mm across (3 d, a *DEMFEM_RIGID_SHAPE
// cylinder on a tube of rigid shells) on the chamber's axis above the
// loose cloud, held until t = 0.5 s, brought down at 300 mm/s to about
// 10 mm above the settled bed (t = 0.77 s), then jacked at 50 mm/s (x, y
// and the rotations held by its *MAT_RIGID). The floor is then a held
// rigid plate of shells instead of a planar wall, so that its reaction is a
// coupling's (rcforc).
std::string bed_deck(double end_time, bool pile = false) {
  std::ostringstream d;
  d << "*KEYWORD\n*CONTROL_TERMINATION\n" << end_time << "\n*LOAD_BODY_Z\n0,9.81\n";
  d << "*MAT_ELASTIC\n1," << kRho << ",5.0e7,0.25\n*PART\nsand\n1,0,1\n";
  d << "*CONTROL_DISCRETE_ELEMENT\n0.0,0.0,0.5\n*DEMFEM_DE_MODEL\n1,0.3\n";
  // The floor: a frictional planar wall at z = 0, or a plate (with the pile).
  if (!pile) d << "*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,1,0.5\n";
  // The wall: a held rigid cylinder of shells, 48 around, 16 up.
  d << "*MAT_RIGID\n2,7850.0,2.0e11,0.3\n1,7,7\n*SECTION_SHELL\n2,2\n0.001\n*PART\nwall\n2,2,2\n*NODE\n";
  const int around = 48, up = 16;
  const double height = 0.16;
  for (int k = 0; k <= up; ++k)
    for (int a = 0; a < around; ++a) {
      const double phi = 2.0 * kPi * a / around;
      d << 1000 + k * around + a << "," << kChamber * std::cos(phi) << "," << kChamber * std::sin(phi) << ","
        << height * k / up << "\n";
    }
  d << "*ELEMENT_SHELL\n";
  for (int k = 0; k < up; ++k)
    for (int a = 0; a < around; ++a) {
      const int n = 1000 + k * around;
      d << 1 + k * around + a << ",2," << n + a << "," << n + (a + 1) % around << ","
        << n + around + (a + 1) % around << "," << n + around + a << "\n";
    }
  // Spheres against the wall: frictionless (static and dynamic friction 0).
  d << "*DEFINE_DE_TO_SURFACE_COUPLING\n1,2,3,1\n0.0,0.0,0.3,100,0,0,0\n";
  if (pile) {
    // The floor plate (part 4), 4 x 4 quads, 80 mm square, its top at z = 0.
    d << "*SECTION_SHELL\n4,2\n0.002\n*PART\nfloor\n4,4,2\n*NODE\n";
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i)
        d << 5000 + 5 * j + i << "," << -0.04 + 0.02 * i << "," << -0.04 + 0.02 * j << ",-0.001\n";
    d << "*ELEMENT_SHELL\n";
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const int n = 5000 + 5 * j + i;
        d << 5000 + 4 * j + i << ",4," << n << "," << n + 1 << "," << n + 6 << "," << n + 5 << "\n";
      }
    d << "*DEFINE_DE_TO_SURFACE_COUPLING\n1,4,3,1\n0.5,0.5,0.3,100,0,0,0\n";
    // The pile (part 3): four rigid quads for its mass inside the cylinder.
    d << "*MAT_RIGID\n3,7850.0,2.0e11,0.3\n1,4,7\n*SECTION_SHELL\n3,2\n0.001\n*PART\npile\n3,3,3\n*NODE\n";
    const double h = 0.004, z0 = 0.15, z1 = 0.25;  // above the loose cloud
    const double c[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    for (int k = 0; k < 4; ++k) {
      d << 6000 + k << "," << c[k][0] << "," << c[k][1] << "," << z0 << "\n";
      d << 6004 + k << "," << c[k][0] << "," << c[k][1] << "," << z1 << "\n";
    }
    d << "*ELEMENT_SHELL\n";
    for (int k = 0; k < 4; ++k)
      d << 6000 + k << ",3," << 6000 + k << "," << 6000 + (k + 1) % 4 << "," << 6004 + (k + 1) % 4 << ","
        << 6004 + k << "\n";
    d << "*DEMFEM_RIGID_SHAPE\n3,2,0,0," << 0.5 * (z0 + z1) << "\n0,0,1\n0.006," << z1 - z0 << "\n";
    // Held, then down at 300 mm/s to 10 mm above the bed, then at 50 mm/s.
    d << "*DEFINE_CURVE\n9\n0.0,0.0\n0.5,0.0\n0.51,-6.0\n0.76,-6.0\n0.77,-1.0\n100.0,-1.0\n";
    d << "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n3,3,0,9,0.05\n";
    d << "*DEFINE_DE_TO_SURFACE_COUPLING\n1,3,3,1\n0.5,0.5,0.3,100,0,0,0\n";
  }
  // The mould for the generation: the chamber's inside, the loose cloud
  // about 0.3 solid, then the layers.
  d << "*DEMFEM_MEASURE_REGION\n1,2,0\n0,0,0.0,0,0,0.145," << kChamber - 0.0006 << "\n";
  for (size_t l = 0; l < kLayers.size(); ++l)
    d << "*DEMFEM_MEASURE_REGION\n"
      << 10 + l << ",2,0\n0,0," << kLayers[l].first << ",0,0," << kLayers[l].second << "," << kChamber
      << "\n";
  d << "*DEMFEM_GENERATE\n1," << kSpheres << "," << kRadius << "," << kRadius << ",3,1\n*END\n";
  return d.str();
}

TEST(GeostaticBed, VerticalStressIsTheWeightAboveBehindAFrictionlessWall) {
  world::World w(io::parse_deck(bed_deck(0.5), "bed.k"));
  while (w.time() < 0.5) ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
  const Particles& p = w.dem().particles();
  ASSERT_EQ(p.size(), static_cast<size_t>(kSpheres));
  // At rest: the kinetic energy a small part of the weight's over one radius.
  double ke = 0.0, weight = 0.0, top = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    ke += 0.5 * p.mass(i) * norm2(p.v[i]);
    weight += p.mass(i) * kG;
    top = std::max(top, p.x[i].z);
  }
  EXPECT_LT(ke, 1e-3 * weight * kRadius);
  const double area = kPi * kChamber * kChamber;
  // The weight above height z, by centres.
  auto above = [&](double z) {
    double sum = 0.0;
    for (size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z > z) sum += p.mass(i) * kG;
    return sum;
  };
  for (size_t l = 0; l < kLayers.size(); ++l) {
    Measurement m;
    ASSERT_EQ(w.measure(1 + l, m), Status::Ok);
    // The layer's mean of W(z) / A, by the midpoint rule on 50 cuts.
    const auto [z1, z2] = kLayers[l];
    double mean = 0.0;
    for (int c = 0; c < 50; ++c) mean += above(z1 + (z2 - z1) * (c + 0.5) / 50.0) / area / 50.0;
    const double rho_bulk = m.solid_fraction * kRho;
    const double depth = top + kRadius - 0.5 * (z1 + z2);
    std::printf(
        "bed layer %zu (z %.3f-%.3f): sigma_zz %.1f Pa, weight above / A %.1f Pa (%+.1f %%), rho_bulk g z "
        "%.1f Pa "
        "(solid fraction %.3f, depth %.4f m), K0 = sigma_h / sigma_v %.3f\n",
        l, z1, z2, -m.stress[2], mean, 100.0 * (-m.stress[2] / mean - 1.0), rho_bulk * kG * depth,
        m.solid_fraction, depth, 0.5 * (m.stress[0] + m.stress[1]) / m.stress[2]);
    // A layer is three diameters thick and its spheres count by centre: the
    // three give +5.3, -0.1, +2.1 %, within 10 %. (A wall with FRICS 0.5
    // gives +5.3, -4.6, -8.6 %: a poured bed, whose spheres slid down the
    // wall as it settled, arches little onto it over 15 diameters, so this
    // check shows the stress measure and the bed's weight, not the wall.)
    EXPECT_NEAR(-m.stress[2] / mean, 1.0, 0.10) << "layer " << l;
  }
}

// Jacking: the pile pushed into the settled bed at 50 mm/s. Quasi-static,
// the spheres' resistance on the pile goes to the floor (the wall is
// frictionless): the floor's reaction grows from the bed's weight by the
// pile's force, at every depth. Forces averaged over windows of 0.1 s (5 mm
// of penetration): over 20 ms the grains' stick-slip under a pile of 3 d
// exchanges momentum with the bed and the windows scatter by +-11 %; over
// 0.1 s the bed's momentum change is under 2 % of the pile's force.
TEST(GeostaticBed, JackingPileLoadsTheFloorByItsResistance) {
  world::World w(io::parse_deck(bed_deck(1.4, true), "jack.k"));
  auto force_on = [&](int64_t part) {
    for (const coupling::DeSurfaceCoupling& c : w.couplings())
      for (const coupling::SurfaceForce& f : c.surface_forces())
        if (f.part_id == part) return f.force.z;
    ADD_FAILURE() << "no coupling on part " << part;
    return 0.0;
  };
  const double window = 0.1;  // 5 mm of penetration
  double floor0 = 0.0, weight = 0.0;
  double sum_pile = 0.0, sum_floor = 0.0, sum_wall = 0.0, p_last = 0.0;
  int samples = 0, windows = 0;
  double worst = 0.0, largest = 0.0;
  double next = 0.5 + window;
  while (w.time() < 1.4) {
    ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
    const double t = w.time();
    if (t < 0.45) continue;
    if (t < 0.5) {  // the settled bed on the floor, before the pile moves
      floor0 += -force_on(4);
      ++samples;
      continue;
    }
    if (weight == 0.0) {
      floor0 /= samples;
      for (size_t i = 0; i < w.dem().particles().size(); ++i) weight += w.dem().particles().mass(i) * kG;
      EXPECT_NEAR(floor0 / weight, 1.0, 0.02) << "the floor carries the settled bed";
      samples = 0;
    }
    sum_pile += force_on(3);
    sum_floor += -force_on(4) - floor0;
    sum_wall += force_on(2);
    ++samples;
    if (t >= next) {
      const double pile = sum_pile / samples, floor = sum_floor / samples, wall = sum_wall / samples;
      double pz = 0.0;
      for (size_t i = 0; i < w.dem().particles().size(); ++i)
        pz += w.dem().particles().mass(i) * w.dem().particles().v[i].z;
      const double dpdt = (pz - p_last) / window;
      p_last = pz;
      largest = std::max(largest, pile);
      if (pile > 0.2 * largest && pile > 0.05 * weight) {
        worst = std::max(worst, std::abs(floor - pile) / pile);
        ++windows;
      }
      std::printf(
          "jacking, t %.3f s: pile %.4g N, floor - bed %.4g N (%+.1f %%), wall %.3g N, bed's dP/dt %.3g N\n",
          t, pile, floor, pile > 0.0 ? 100.0 * (floor / pile - 1.0) : 0.0, wall, dpdt);
      sum_pile = sum_floor = sum_wall = 0.0;
      samples = 0;
      next += window;
    }
  }
  EXPECT_GE(windows, 4) << "the pile in the bed, carrying a load";
  EXPECT_LT(worst, 0.02);
}

}  // namespace
}  // namespace demfem
