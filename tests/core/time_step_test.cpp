// Checks core/src/time_step.cpp.
// Reference spheres: r = 1 mm, E = 1e7 Pa, nu = 0.3, rho = 2500 kg/m^3:
//   m = 4/3 pi 1e-9 2500 = 1.0471976e-5 kg, k = 8.333333e6 Pa, k r = 8333.33 N/m.
// Linear law, NORMK = 0.01, identical spheres:
//   T = pi sqrt(m / (k r NORMK)) = pi sqrt(1.0471976e-5 / 83.3333) = 1.1136656e-3 s,
//   dt = 0.9 T / 20 = 5.0114952e-5 s.
#include "demfem/core/time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demfem/core/forces.hpp"
#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"

namespace demfem {
namespace {

constexpr double kR = 1e-3;
constexpr double kLinearT = 1.1136655993663415e-3;

Model base_model() { return test::one_material(2500.0, 1e7, 0.3); }

Particles pair_at_rest(const Model& m) {
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {3 * kR, 0, 0});
  return p;
}

double y_star() { return 1.0 / (2.0 * 0.91 / 1e7); }

TEST(TimeStep, DtinitWins) {
  Model m = base_model();
  TimeControl time;
  time.dtinit = 3.7e-7;
  const Particles p = pair_at_rest(m);
  const ContactParameters cp = ContactParameters::from(m);
  EXPECT_DOUBLE_EQ(stable_time_step(m, cp, p, time), 3.7e-7);
  m.de.law = NormalLaw::Hertz;
  EXPECT_DOUBLE_EQ(stable_time_step(m, ContactParameters::from(m), p, time), 3.7e-7);
  // larger than the automatic step: still used as given
  time.dtinit = 1.0;
  EXPECT_DOUBLE_EQ(stable_time_step(m, ContactParameters::from(m), p, time), 1.0);
}

TEST(TimeStep, LinearIdenticalSpheres) {
  Model m = base_model();
  m.de.normk = 0.01;
  TimeControl time;
  time.tssfac = 0.9;
  const Particles p = pair_at_rest(m);
  const ContactParameters cp = ContactParameters::from(m);
  EXPECT_NEAR(shortest_contact_time(m, cp, p), kLinearT, 1e-15);
  EXPECT_NEAR(stable_time_step(m, cp, p, time), 0.9 * kLinearT / 20.0, 1e-16);
  EXPECT_NEAR(stable_time_step(m, cp, p, time), 5.0114951971485374e-5, 1e-16);
  // TSSFAC scales it
  time.tssfac = 0.45;
  EXPECT_NEAR(stable_time_step(m, cp, p, time), 0.45 * kLinearT / 20.0, 1e-16);
}

TEST(TimeStep, LinearScalesWithNormk) {
  Model m = base_model();
  m.de.normk = 0.04;  // 4x stiffer: half the contact time
  const Particles p = pair_at_rest(m);
  EXPECT_NEAR(shortest_contact_time(m, ContactParameters::from(m), p), 0.5 * kLinearT, 1e-15);
}

TEST(TimeStep, LinearSmallestSphereSetsTheStep) {
  // T grows with r (m ~ r^3, k r ~ r): a 1 mm sphere next to a 4 mm one
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, 4 * kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {1e-2, 0, 0});
  EXPECT_NEAR(shortest_contact_time(m, ContactParameters::from(m), p), kLinearT, 1e-15);
}

TEST(TimeStep, LinearNegativeNormkUsesLightestSphere) {
  // Kn = 200 N/m, lightest m = 1.0471976e-5: T = pi sqrt(m/2 / 200) = 5.0831648e-4 s
  Model m = base_model();
  m.de.normk = -200.0;
  Particles p;
  test::add_sphere(p, m, 1, 2 * kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {1e-2, 0, 0});
  EXPECT_NEAR(shortest_contact_time(m, ContactParameters::from(m), p), 5.083164752420469e-4, 1e-15);
}

TEST(TimeStep, LinearTwoPartsTakesTheStiffer) {
  // part 2 has E = 1e8: own T = pi sqrt(m / (k2 r 0.01)) = 3.5217198e-4 s
  Model m = base_model();
  m.materials.push_back({2, 2500.0, 1e8, 0.3});
  Part part2;
  part2.id = 2;
  part2.material = 1;
  m.parts.push_back(part2);
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  const double mass = test::sphere_mass(kR, 2500.0);
  p.add(2, 1, kR, mass, 0.0, {1e-2, 0, 0});
  EXPECT_NEAR(shortest_contact_time(m, ContactParameters::from(m), p), 3.5217198457742103e-4, 1e-15);
}

TEST(TimeStep, HertzContactTimeFormula) {
  // 2.87 (1e-10 / (2e-4 * 2.5e13 * 0.7))^(1/5) = 2.87 * (2.857143e-20)^(0.2) = 3.5405301e-4 s
  EXPECT_NEAR(hertz_contact_time(1e-5, 2e-4, 5e6, 0.7), 3.5405300751229873e-4, 1e-15);
  // v^(-1/5): 32 times faster, half as long
  EXPECT_NEAR(hertz_contact_time(1e-5, 2e-4, 5e6, 32 * 0.7) / hertz_contact_time(1e-5, 2e-4, 5e6, 0.7), 0.5,
              1e-14);
}

TEST(TimeStep, HertzUsesTwiceTheLargestSpeed) {
  // v = 2 * 0.5 = 1 m/s, m* = m/2, R* = r/2, Y* = 5.4945055e6 Pa: T = 2.0404027e-4 s
  Model m = base_model();
  m.de.law = NormalLaw::Hertz;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {0.5, 0, 0});
  test::add_sphere(p, m, 2, kR, {3 * kR, 0, 0}, {0, -0.3, 0});
  const ContactParameters cp = ContactParameters::from(m);
  const double mass = test::sphere_mass(kR, 2500.0);
  EXPECT_NEAR(shortest_contact_time(m, cp, p), hertz_contact_time(0.5 * mass, 0.5 * kR, y_star(), 1.0),
              1e-15);
  EXPECT_NEAR(shortest_contact_time(m, cp, p), 2.0404027490370454e-4, 1e-12);
  TimeControl time;
  time.tssfac = 0.8;
  EXPECT_NEAR(stable_time_step(m, cp, p, time), 0.8 * 2.0404027490370454e-4 / 20.0, 1e-13);
}

TEST(TimeStep, HertzGravityFallOverTheHeight) {
  // g = 9.81 along -z, spheres spread 0.1 m in z, at rest:
  //   v = sqrt(2 * 9.81 * 0.1) = 1.4007141 m/s -> T = 1.9074185e-4 s
  Model m = base_model();
  m.de.law = NormalLaw::Hertz;
  Loading loading;
  loading.body_loads.push_back({2, -1, 9.81});
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {0.05, 0, 0.1});
  EXPECT_NEAR(shortest_contact_time(m, ContactParameters::from(m), p, loading.body_acceleration(0.0)),
              1.9074185401930847e-4, 1e-12);
  // a bounded domain 0.4 m tall: the fall height is the domain's, v = sqrt(2 * 9.81 * 0.4)
  m.domain.bounded = true;
  m.domain.lo = {-1, -1, -0.2};
  m.domain.hi = {1, 1, 0.2};
  const double mass = test::sphere_mass(kR, 2500.0);
  EXPECT_NEAR(shortest_contact_time(m, ContactParameters::from(m), p, loading.body_acceleration(0.0)),
              hertz_contact_time(0.5 * mass, 0.5 * kR, y_star(), std::sqrt(2.0 * 9.81 * 0.4)), 1e-15);
}

TEST(TimeStep, HertzWithoutMotionUsesSoundSpeedFraction) {
  // v = 1e-3 sqrt(E / rho) = 1e-3 sqrt(4000) = 0.0632456 m/s -> T = 3.5441321e-4 s
  Model m = base_model();
  m.de.law = NormalLaw::Hertz;
  const Particles p = pair_at_rest(m);
  EXPECT_NEAR(shortest_contact_time(m, ContactParameters::from(m), p), 3.544132099434433e-4, 1e-12);
}

TEST(TimeStep, SimulationUsesTheStableStep) {
  Model m = base_model();
  const Particles p = pair_at_rest(m);
  const Simulation sim(m, p);
  EXPECT_NEAR(sim.dt(), 5.0114951971485374e-5, 1e-16);
  TimeControl time;
  time.dtinit = 1e-6;
  const Simulation fixed(m, p, {}, time);
  EXPECT_DOUBLE_EQ(fixed.dt(), 1e-6);
}

}  // namespace
}  // namespace demfem
