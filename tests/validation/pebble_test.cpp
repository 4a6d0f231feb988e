// PEBBLE static friction benchmark (Cogliati & Ougouag, PHYSOR 2010; the LS-DYNA check of
// seed 000, Karajan et al. 2012, "Static Friction Benchmark").
//
// Four equal spheres touch in a square on a floor, a fifth rests on them (centres at
// (+-r, +-r, r) and (0, 0, r (1 + sqrt 2))), under gravity. The top contacts are at
// alpha = 45 deg from the vertical and the bottom spheres push apart (their mutual contacts
// carry nothing). Statics of one bottom sphere (normal N and friction F at the top contact,
// f at the floor): moments about its centre give F = f, horizontal balance
// N sin(alpha) - F cos(alpha) = f, so F / N = sin(alpha) / (1 + cos(alpha)) = tan(alpha / 2);
// the top sphere gives N = m g / 4, and the floor carries 5/4 m g. Hence the critical
// coefficients
//   mu_ss = tan(22.5 deg) = sqrt(2) - 1 = 0.41421,
//   mu_sw = tan(22.5 deg) / 5 = 1 / (5 (1 + sqrt 2)) = 0.08284.
// The benchmark: the pyramid stands with mu_ss + 0.001 and mu_sw + 0.001, and falls when
// either is below its critical value (here 0.9 x).
//
// Criteria: stable when the top sphere's drop, after the transient, stays below 1 % of r
// (its elastic settlement is ~2e-4 r) and it has come to rest; collapsed when it has
// dropped by more than 10 % of r. The contacts are stiff (static overlaps ~1e-4 r) so that
// the geometry barely changes: a bottom sphere that moves out by x raises alpha and the
// friction needed (d tan(alpha/2) / d alpha = 0.59 at 45 deg, so the 0.001 margin allows
// about 0.0017 rad, x ~ 0.0024 r). Gravity is ramped up over 0.1 s (a static benchmark):
// with a sudden gravity the dynamic transient slips the bottom spheres by ~7e-4 r at this
// stiffness, which eats ~0.0007 of the friction margin (the pyramid then still stands at
// +0.001 but not at +0.0005 for mu_ss). The linear law with NDAMP = TDAMP = 0.5 damps the
// vibrations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

constexpr double kG = 9.81;
constexpr double kR = 0.01;
constexpr double kRho = 2500.0;
constexpr double kE = 1.0e9;
constexpr double kNu = 0.3;
constexpr double kRamp = 0.1;  // s
const double kMuSS = std::numbers::sqrt2 - 1.0;
const double kMuSW = 1.0 / (5.0 * (1.0 + std::numbers::sqrt2));

struct Outcome {
  double max_drop_after_transient = 0.0;  // of the top sphere, from its start
  double final_drop = 0.0;
  double final_speed = 0.0;
};

Outcome run_pyramid(double mu_ss, double mu_sw, double end_time) {
  Model m = test::one_material(kRho, kE, kNu);
  m.de.law = NormalLaw::Linear;
  m.de.normk = 0.01;
  m.de.ndamp = 0.5;
  m.de.tdamp = 0.5;
  m.de.fric = mu_ss;
  BodyLoad g;
  g.axis = 2;
  g.scale = kG;
  // Gravity ramped up over kRamp (*DEFINE_CURVE 0 -> 1): a static test, loaded quasi-statically.
  Curve ramp;
  ramp.id = 1;
  ramp.abscissa = {0.0, kRamp};
  ramp.ordinate = {0.0, 1.0};
  Loading loading;
  loading.curves.push_back(ramp);
  g.curve = 0;
  loading.body_loads.push_back(g);
  PlanarWall floor;
  floor.point = {0.0, 0.0, 0.0};
  floor.normal = {0.0, 0.0, 1.0};
  floor.fric = mu_sw;
  m.walls.push_back(floor);
  // Fixed step: 1/40 of the stiffest (wall) contact's period.
  const double mass = test::sphere_mass(kR, kRho);
  const double kn_wall = m.materials[0].bulk_modulus() * kR * m.de.normk;
  TimeControl time;
  time.dtinit = std::numbers::pi * std::sqrt(mass / kn_wall) / 40.0;

  Particles p;
  int64_t id = 1;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) test::add_sphere(p, m, id++, kR, {sx * kR, sy * kR, kR});
  const double z_top = kR * (1.0 + std::numbers::sqrt2);
  test::add_sphere(p, m, 5, kR, {0.0, 0.0, z_top});
  Simulation sim(m, p, loading, time);

  auto top = [&]() -> size_t {
    const Particles& q = sim.particles();
    for (size_t i = 0; i < q.size(); ++i)
      if (q.id[i] == 5) return i;
    return 0;
  };
  const double transient = kRamp + 0.1;  // s
  Outcome o;
  while (sim.time() < end_time) {
    if (sim.step() != Status::Ok) {
      ADD_FAILURE() << sim.last_error();
      break;
    }
    const double drop = z_top - sim.particles().x[top()].z;
    if (sim.time() > transient) o.max_drop_after_transient = std::max(o.max_drop_after_transient, drop);
    if (drop > 0.5 * kR) break;  // collapsed: no need to follow it to the floor
  }
  o.final_drop = z_top - sim.particles().x[top()].z;
  o.final_speed = norm(sim.particles().v[top()]);
  return o;
}

TEST(Pebble, StableJustAboveCriticalFriction) {
  const Outcome o = run_pyramid(kMuSS + 0.001, kMuSW + 0.001, 0.6);
  std::printf("mu_ss + 0.001, mu_sw + 0.001: max drop after transient %.4g r, final %.4g r, speed %.3g m/s\n",
              o.max_drop_after_transient / kR, o.final_drop / kR, o.final_speed);
  EXPECT_LT(o.max_drop_after_transient, 0.01 * kR);
  EXPECT_LT(o.final_speed, 1e-4);
}

TEST(Pebble, CollapsesWithLowSphereSphereFriction) {
  const Outcome o = run_pyramid(0.9 * kMuSS, kMuSW + 0.001, 1.0);
  std::printf("0.9 mu_ss, mu_sw + 0.001: final drop %.4g r\n", o.final_drop / kR);
  EXPECT_GT(o.final_drop, 0.1 * kR);
}

TEST(Pebble, CollapsesWithLowSphereWallFriction) {
  const Outcome o = run_pyramid(kMuSS + 0.001, 0.9 * kMuSW, 1.0);
  std::printf("mu_ss + 0.001, 0.9 mu_sw: final drop %.4g r\n", o.final_drop / kR);
  EXPECT_GT(o.final_drop, 0.1 * kR);
}

// Sharper than the benchmark asks: the engine's threshold lies within [-0.0005, +0.0002] of
// each analytic value (LS-DYNA: stable down to +0.00017 and +0.000007, seed 000).
TEST(Pebble, ThresholdBracketsTheAnalyticValues) {
  const Outcome ss_up = run_pyramid(kMuSS + 0.0002, kMuSW + 0.001, 0.6);
  const Outcome sw_up = run_pyramid(kMuSS + 0.001, kMuSW + 0.0002, 0.6);
  const Outcome ss_down = run_pyramid(kMuSS - 0.0005, kMuSW + 0.001, 1.0);
  const Outcome sw_down = run_pyramid(kMuSS + 0.001, kMuSW - 0.0005, 1.0);
  std::printf(
      "mu_ss + 0.0002: drop %.4g r; mu_sw + 0.0002: drop %.4g r; mu_ss - 0.0005: drop %.4g r; "
      "mu_sw - 0.0005: drop %.4g r\n",
      ss_up.final_drop / kR, sw_up.final_drop / kR, ss_down.final_drop / kR, sw_down.final_drop / kR);
  EXPECT_LT(ss_up.max_drop_after_transient, 0.01 * kR);
  EXPECT_LT(sw_up.max_drop_after_transient, 0.01 * kR);
  EXPECT_GT(ss_down.final_drop, 0.1 * kR);
  EXPECT_GT(sw_down.final_drop, 0.1 * kR);
}

}  // namespace
}  // namespace demfem
