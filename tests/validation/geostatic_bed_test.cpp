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

std::string bed_deck(double end_time) {
  std::ostringstream d;
  d << "*KEYWORD\n*CONTROL_TERMINATION\n" << end_time << "\n*LOAD_BODY_Z\n0,9.81\n";
  d << "*MAT_ELASTIC\n1," << kRho << ",5.0e7,0.25\n*PART\nsand\n1,0,1\n";
  d << "*CONTROL_DISCRETE_ELEMENT\n0.0,0.0,0.5\n*DEMFEM_DE_MODEL\n1,0.3\n";
  // The floor: a frictional planar wall at z = 0.
  d << "*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,1,0.5\n";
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

}  // namespace
}  // namespace demfem
