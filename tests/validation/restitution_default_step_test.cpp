// Restitution of LS-DYNA's linear spring-dashpot at the default time step
// (issue 12): a head-on impact, sphere on sphere and sphere on a planar wall,
// for NDAMP z in [0, 0.5] and with the first touch placed at 16 points
// within a step.
//
// Analytic: e = exp(-pi z / sqrt(1 - z^2)) (restitution_linear_test.cpp
// derives it). The automatic step is TSSFAC 0.9 x T0 / 20, T0 = pi
// sqrt(m* / Kn) the undamped contact time: about 22 steps a contact.
//
// Tolerance: 1 % on e at every phase (the issue's). Measured: within
// -0.23 % .. +0.35 % for every z. Without law/dashpot_step.hpp's corrections
// this test measured -4.7 % .. +1.3 % at z = 0.2 and -8.8 % .. +5.2 % over
// z <= 0.5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

using namespace validation::impact;
constexpr int kPhases = 16;  // first touches per step tried

Model linear_model(double z, bool wall) {
  Model m = test::one_material(kRho, kE, kNu);
  m.de.law = NormalLaw::Linear;
  m.de.normk = kNormk;
  m.de.ndamp = z;
  m.de.fric = 0.0;
  if (wall) {
    PlanarWall w;
    w.point = {0.0, 0.0, 0.0};
    w.normal = {0.0, 0.0, 1.0};
    w.fric = 0.0;
    m.walls.push_back(w);
  }
  return m;
}

// Two spheres approaching at kV along x, or one falling on the wall at kV
// (no gravity), `gap` apart; the automatic step.
Simulation make_impact(double z, bool wall, double gap) {
  const Model m = linear_model(z, wall);
  Particles p;
  if (wall) {
    test::add_sphere(p, m, 1, kR, {0.0, 0.0, kR + gap}, {0.0, 0.0, -kV});
  } else {
    test::add_sphere(p, m, 1, kR, {0.0, 0.0, 0.0}, {0.5 * kV, 0.0, 0.0});
    test::add_sphere(p, m, 2, kR, {2.0 * kR + gap, 0.0, 0.0}, {-0.5 * kV, 0.0, 0.0});
  }
  return Simulation(m, p, {}, TimeControl{});
}

// The separating normal velocity over the approach speed, once the contact
// has opened.
double restitution(Simulation& sim, bool wall) {
  auto rel_vn = [&] {
    const Particles& q = sim.particles();
    if (wall) return q.v[0].z;
    const size_t a = q.id[0] == 1 ? 0 : 1, b = 1 - a;
    return q.v[b].x - q.v[a].x;
  };
  bool touched = false;
  for (int k = 0; k < 10000; ++k) {
    if (sim.step() != Status::Ok) {
      ADD_FAILURE() << sim.last_error();
      return 0.0;
    }
    const bool in_contact = sim.contacts() + sim.wall_contact_count() > 0;
    if (in_contact) touched = true;
    // one more step after opening: the exit impulse is applied then
    if (!in_contact && touched) {
      if (sim.step() != Status::Ok) ADD_FAILURE() << sim.last_error();
      return rel_vn() / kV;
    }
  }
  ADD_FAILURE() << "the contact did not open";
  return 0.0;
}

class DefaultStepRestitution : public ::testing::TestWithParam<std::tuple<bool, double>> {};

TEST_P(DefaultStepRestitution, WithinOnePercentAtEveryPhase) {
  const auto [wall, z] = GetParam();
  const double dt = make_impact(z, wall, 1.0).dt();  // the step does not depend on the gap
  const double e = linear_restitution(z);
  double worst_lo = 0.0, worst_hi = 0.0;
  for (int k = 0; k < kPhases; ++k) {
    // the first touch falls (k + 0.5) / kPhases of a step into the 3rd drift
    const double gap = (2.0 + (k + 0.5) / kPhases) * kV * dt;
    Simulation sim = make_impact(z, wall, gap);
    ASSERT_EQ(sim.dt(), dt);
    const double err = restitution(sim, wall) / e - 1.0;
    worst_lo = std::min(worst_lo, err);
    worst_hi = std::max(worst_hi, err);
    EXPECT_LT(std::fabs(err), 0.01) << (wall ? "sphere-wall" : "sphere-sphere") << " z = " << z << ", phase "
                                    << k << ": e off by " << 100.0 * err << " %";
  }
  std::printf("%s z=%.2f dt=%.3g: e within %+.3f %% .. %+.3f %% of %.6f over %d phases\n",
              wall ? "sphere-wall  " : "sphere-sphere", z, dt, 100.0 * worst_lo, 100.0 * worst_hi, e,
              kPhases);
}

// The end-of-step velocity must vanish at rest, so that damping leaves the
// static overlaps to the springs: a sphere resting on another resting on
// the floor, NDAMP 0.5, gravity 9.81, the automatic step. Analytic: the
// pair's overlap m g / Kn (Kn = k r NORMK / 2), the floor's 2 m g / (k r NORMK).
// Tolerance 0.1 % (measured 1e-13 once the oscillation has decayed).
TEST(DefaultStepRestitution, DampingLeavesTheStaticOverlapsToTheSprings) {
  const double g = 9.81;
  Model m = linear_model(0.5, true);
  Particles p;
  test::add_sphere(p, m, 1, kR, {0.0, 0.0, kR}, {});
  test::add_sphere(p, m, 2, kR, {0.0, 0.0, 3.0 * kR}, {});
  Simulation sim(m, p, test::gravity(g), TimeControl{});
  for (int k = 0; k < 40000; ++k)  // ~1800 contact times
    ASSERT_EQ(sim.step(), Status::Ok) << sim.last_error();
  const Particles& q = sim.particles();
  const size_t lo = q.x[0].z < q.x[1].z ? 0 : 1, hi = 1 - lo;
  const double kr = m.materials[0].bulk_modulus() * kR * m.de.normk;
  const double mg = test::sphere_mass(kR, kRho) * g;
  const double pair = validation::relative_error(2.0 * kR - (q.x[hi].z - q.x[lo].z), mg / (0.5 * kr));
  const double floor = validation::relative_error(kR - q.x[lo].z, 2.0 * mg / kr);
  std::printf("resting overlaps, NDAMP 0.5: pair off by %.2g, floor by %.2g\n", pair, floor);
  EXPECT_LT(pair, 1e-3);
  EXPECT_LT(floor, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Ndamp, DefaultStepRestitution,
                         ::testing::Combine(::testing::Bool(),
                                            ::testing::Values(0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5)));

}  // namespace
}  // namespace demfem
