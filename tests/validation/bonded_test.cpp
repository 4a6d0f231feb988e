// Bonded spheres as a solid (*DEFINE_DE_BOND, parallel bonds):
// - a simple cubic column under its own weight shortens as its bonds'
//   springs say, which gives the lattice's Young's modulus pi SFA^2 E_b / 4
//   (the bonds along the load carry the weight above them; the lateral ones
//   nothing: Poisson's ratio 0), the same for spheres of twice the size;
// - a chain of bonded spheres on two supports sags under its weight as an
//   Euler-Bernoulli beam of bending stiffness E_b I, I = pi R^4 / 4 of the
//   bond's section (5 w L^4 / (384 E_b I)), and as a cantilever clamped at
//   one end its tip sinks as the beam's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"

namespace demfem {
namespace {

constexpr double kRho = 2500.0, kEb = 1e8, kG = 9.81;

// Gravity on every bonded run below.
const Loading kGravity = test::gravity(kG);

Model bonded(double alpha) {
  Model m = test::one_material(kRho, 1e8, 0.25);
  m.de.ndamp = 0.5;
  BondDefinition b;
  b.parts = {0};
  b.pbn = kEb;
  b.pbs = 0.5;
  b.alpha = alpha;
  m.bonds.push_back(b);
  return m;
}

// The modulus of a 3 x 3 x n column of spheres of radius r resting on a
// floor, from the shortening of its height at rest.
double column_modulus(double r, int n) {
  Model m = bonded(0.5);
  m.walls.push_back({{0, 0, 0}, {0, 0, 1}, 0.0, {}});
  Particles p;
  int64_t id = 1;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) test::add_sphere(p, m, id++, r, {2 * r * i, 2 * r * j, r + 2 * r * k});
  Simulation sim(m, p, kGravity);
  const double mass = test::sphere_mass(r, kRho);
  // Settle: the column's period is about 4 L / c; 60 of them.
  const double c = std::sqrt(kEb / kRho);
  while (sim.time() < 60.0 * 4.0 * (2 * r * n) / c) EXPECT_EQ(sim.step(), Status::Ok);
  double z_bottom = 0.0, z_top = 0.0, spread = 0.0;
  for (size_t i = 0; i < sim.size(); ++i) {
    const int64_t k = (sim.particles().id[i] - 1) / 9;
    const Vec3& x = sim.particles().x[i];
    if (k == 0) z_bottom += x.z / 9.0;
    if (k == n - 1) {
      z_top += x.z / 9.0;
      // Lateral: the top layer keeps its lattice positions (Poisson's ratio 0).
      const int ij = static_cast<int>((sim.particles().id[i] - 1) % 9);
      spread = std::max({spread, std::abs(x.x - 2 * r * (ij % 3)), std::abs(x.y - 2 * r * (ij / 3))});
    }
  }
  const double shortening = 2 * r * (n - 1) - (z_top - z_bottom);
  EXPECT_LT(spread, 1e-3 * shortening);
  // Bond j from the bottom carries the n - 1 - j spheres above it: the
  // shortening is m g n (n - 1) / (2 k), k = kn A per bond, E = k / (2 r).
  const double k = mass * kG * n * (n - 1) / (2.0 * shortening);
  EXPECT_GT(sim.bonds().stats().intact, 0);
  EXPECT_EQ(sim.bonds().stats().broken, 0);
  return k / (2.0 * r);
}

TEST(BondedSolid, ColumnGivesTheLatticeModulusAtAnySphereSize) {
  const double expected = std::numbers::pi * kEb / 4.0;  // SFA = 1
  const double e1 = column_modulus(1e-3, 12), e2 = column_modulus(2e-3, 12);
  std::printf("bonded column: E = %.5e (r = 1 mm), %.5e (r = 2 mm), lattice pi E_b / 4 = %.5e\n", e1, e2,
              expected);
  EXPECT_NEAR(e1, expected, 0.01 * expected);
  EXPECT_NEAR(e2, expected, 0.01 * expected);
  EXPECT_NEAR(e1, e2, 0.01 * e1);
}

// The load comes at once: the beam swings about its static deflection,
// which is the mean over whole periods of the swing (from one rest near the
// unloaded shape to another; higher modes ripple the swing, so only
// turning points low in it count). Returns the mean over `periods` of them.
template <class Deflection>
double static_deflection(Simulation& sim, Deflection deflection, double expected, int periods) {
  double sum = 0.0, window = 0.0, last = deflection(), mean = 0.0;
  bool falling = false;
  int counted = 0;
  while (counted < periods && sim.time() < 2.0) {
    EXPECT_EQ(sim.step(), Status::Ok);
    const double s = deflection();
    sum += s * sim.dt();
    window += sim.dt();
    if (s < last) falling = true;
    if (falling && s > last && last < 0.3 * expected) {
      falling = false;
      ++counted;
      mean = sum / window;
    }
    last = s;
  }
  EXPECT_EQ(counted, periods);
  return mean;
}

TEST(BondedSolid, ChainOnTwoSupportsSagsAsABeam) {
  // 21 spheres along x, the two ends on a floor that holds only them.
  const double r = 1e-3;
  const int n = 21;
  Model m = bonded(0.0);
  m.walls.push_back({{0, 0, 0}, {0, 0, 1}, 0.0, {1, n}});
  Particles p;
  for (int i = 0; i < n; ++i) test::add_sphere(p, m, i + 1, r, {2 * r * i, 0, r});
  Simulation sim(m, p, kGravity);
  const double mass = test::sphere_mass(r, kRho), span = 2 * r * (n - 1);
  const double w = mass * n * kG / (span + 2 * r);  // weight per length of the chain
  const double bending = kEb * std::numbers::pi * std::pow(r, 4) / 4.0;
  const double expected = 5.0 * w * std::pow(span, 4) / (384.0 * bending);
  auto sag = [&] {
    double z_mid = 0.0, z_end = 0.0;
    for (size_t i = 0; i < sim.size(); ++i) {
      const int64_t id = sim.particles().id[i];
      if (id == (n + 1) / 2) z_mid = sim.particles().x[i].z;
      if (id == 1 || id == n) z_end += 0.5 * sim.particles().x[i].z;
    }
    return z_end - z_mid;
  };
  const double mean = static_deflection(sim, sag, expected, 10);
  std::printf("bonded chain: sag %.5e m over 10 periods, beam theory %.5e m (%+.2f %%)\n", mean, expected,
              100.0 * (mean / expected - 1.0));
  EXPECT_NEAR(mean, expected, 0.05 * expected);
}

TEST(BondedSolid, CantileverChainBendsAsABeam) {
  // 21 spheres along x, the first held still (position and rotation: the
  // clamp), the others loaded by their weight: by Euler-Bernoulli the tip
  // sinks sum_j P x_j^2 (3 L - x_j) / (6 E_b I) under the point loads P = m g
  // at x_j = 2 r j.
  const double r = 1e-3;
  const int n = 21;
  Model m = bonded(0.0);
  Particles p;
  for (int i = 0; i < n; ++i) test::add_sphere(p, m, i + 1, r, {2 * r * i, 0, 0});
  Simulation sim(m, p, kGravity);
  const double mass = test::sphere_mass(r, kRho), length = 2 * r * (n - 1);
  const double bending = kEb * std::numbers::pi * std::pow(r, 4) / 4.0;
  double expected = 0.0;
  for (int j = 1; j < n; ++j) {
    const double x = 2 * r * j;
    expected += mass * kG * x * x * (3 * length - x) / (6.0 * bending);
  }
  auto tip = [&] {
    // Hold the clamp: zero velocities after the coming kick.
    for (size_t i = 0; i < sim.size(); ++i) {
      const int64_t id = sim.particles().id[i];
      const Particles& q = sim.particles();
      if (id == 1) {
        sim.set_velocity(i, (-0.5 * sim.dt() * q.inv_mass[i]) * q.f[i] - Vec3{0, 0, -0.5 * sim.dt() * kG});
        sim.set_angular_velocity(i, (-0.5 * sim.dt() * q.inv_inertia[i]) * q.t[i]);
      }
    }
    for (size_t i = 0; i < sim.size(); ++i)
      if (sim.particles().id[i] == n) return -sim.particles().x[i].z;
    return 0.0;
  };
  const double mean = static_deflection(sim, tip, expected, 10);
  std::printf("bonded cantilever: tip %.5e m over 10 periods, beam theory %.5e m (%+.2f %%)\n", mean,
              expected, 100.0 * (mean / expected - 1.0));
  EXPECT_NEAR(mean, expected, 0.10 * expected);
}

}  // namespace
}  // namespace demfem
