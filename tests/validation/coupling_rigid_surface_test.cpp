// Spheres against rigid FE surfaces through the DE-to-surface coupling: the
// static load on a plate, Chung & Ooi (2011) test 2 (elastic impact on a
// rigid plane), friction on an incline, and the sliding-to-rolling
// transition on a conveyor belt (LCVX).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/coupled_run.hpp"
#include "validation_support.hpp"

namespace demfem {
namespace {

using coupling::CouplingDefinition;
using test::CoupledRun;
using test::kPlateHalfThickness;

constexpr double kG = 9.81;

Model sphere_model(NormalLaw law, double density = 2500.0, double youngs = 1e7, double poisson = 0.3) {
  Model m = test::one_material(density, youngs, poisson);
  m.de.law = law;
  m.de.normk = 0.01;
  m.de.cor = 1.0;
  return m;
}

TEST(CouplingRigidSurface, RestingSphereCarriesExactlyItsWeight) {
  for (NormalLaw law : {NormalLaw::Linear, NormalLaw::Hertz}) {
    Model m = sphere_model(law);
    Loading dem_loading;
    dem_loading.body_loads.push_back({2, -1, kG});
    Particles p;
    const double r = 5e-3;
    test::add_sphere(p, m, 1, r, {0.01, 0.0, r + kPlateHalfThickness});
    const double mg = p.mass(0) * kG;
    CouplingDefinition def;
    def.damp = 0.5;
    CoupledRun run(std::move(m), std::move(p), test::fixed_rigid_plate(0.1, 4), def, 2e-6,
                   coupling::BroadPhaseKind::FclTree, std::move(dem_loading));
    for (int k = 0; k < 40000; ++k) ASSERT_EQ(run.step(), Status::Ok) << run.coupling->last_error();
    // At rest the contact carries m g; the plate receives it downward.
    const Vec3 f = run.surface_force();
    std::printf("%s: plate force %.12e, m g %.12e\n", law == NormalLaw::Hertz ? "Hertz" : "linear", -f.z, mg);
    EXPECT_NEAR(-f.z, mg, 1e-9 * mg);
    EXPECT_NEAR(f.x, 0.0, 1e-12 * mg);
    EXPECT_EQ(run.coupling->contacts(), 1);
  }
}

// Chung & Ooi (2011) test 2: an elastic sphere (aluminium alloy, R = 0.1 m,
// E = 70 GPa, nu = 0.33, rho = 2700) hits a rigid plane at 0.2 m/s. Hertz:
// contact time 2.87 (m^2 / (R E*^2 v))^(1/5) and peak overlap
// (15 m v^2 / (16 E* sqrt(R)))^(2/5), with E* = E / (1 - nu^2) for a rigid plane.
TEST(CouplingRigidSurface, ChungOoiTest2ElasticImpactOnARigidPlane) {
  const double r = 0.1, E = 70e9, nu = 0.33, rho = 2700.0, v0 = 0.2;
  Model m = sphere_model(NormalLaw::Hertz, rho, E, nu);
  Particles p;
  test::add_sphere(p, m, 1, r, {0.0, 0.0, r + kPlateHalfThickness + 1e-6}, {0.0, 0.0, -v0});
  const double mass = p.mass(0);
  const double e_star = E / (1.0 - nu * nu);
  const double t_c = 2.87 * std::pow(mass * mass / (r * e_star * e_star * v0), 0.2);
  const double d_max = std::pow(15.0 * mass * v0 * v0 / (16.0 * e_star * std::sqrt(r)), 0.4);
  CouplingDefinition def;  // DAMP = 0: elastic
  CoupledRun run(std::move(m), std::move(p), test::fixed_rigid_plate(1.0, 2), def, t_c / 2000.0);
  double t_in = -1.0, t_out = -1.0, peak = 0.0;
  for (int k = 0; k < 10000 && t_out < 0.0; ++k) {
    ASSERT_EQ(run.step(), Status::Ok);
    const double overlap = r + kPlateHalfThickness - run.dem->particles().x[0].z;
    if (overlap > 0.0 && t_in < 0.0) t_in = run.dem->time();
    if (overlap <= 0.0 && t_in >= 0.0) t_out = run.dem->time();
    peak = std::max(peak, overlap);
  }
  ASSERT_GT(t_out, 0.0);
  const double v_end = run.dem->particles().v[0].z;
  std::printf(
      "Chung & Ooi test 2: contact time %.6e s (Hertz %.6e, %.3f %%), peak overlap %.6e m (%.6e, %.3f %%), "
      "rebound %.6f of v0\n",
      t_out - t_in, t_c, 100.0 * (t_out - t_in - t_c) / t_c, peak, d_max, 100.0 * (peak - d_max) / d_max,
      v_end / v0);
  // Issue (and Chung & Ooi's acceptance): within 2 %; 2.87 is the rounded 2.868.
  EXPECT_NEAR((t_out - t_in) / t_c, 1.0, 0.02);
  EXPECT_NEAR(peak / d_max, 1.0, 0.02);
  EXPECT_NEAR(v_end / v0, 1.0, 1e-3) << "elastic: the sphere leaves at its impact speed";
}

// A sphere on a rigid plane tilted by theta, set down at rest; after 50 ms
// for the normal contact to settle, its velocity down the slope is sampled
// for 50 ms and fitted by a line.
struct InclineResult {
  double accel_along;   // down the slope (least-squares slope of the velocity)
  double max_speed;     // largest speed down the slope while sampled
  double max_spin;      // largest angular velocity while sampled
  double rolling_spin;  // the spin a rolling sphere would have at the final speed
};

InclineResult incline(double theta, double frics, double fricd, double damp = 0.7) {
  Model m = sphere_model(NormalLaw::Linear);
  Loading dem_loading;
  dem_loading.body_loads.push_back({2, -1, kG});
  Particles p;
  const double r = 5e-3;
  // Resting on the tilted plane (normal (sin, 0, cos)) at its centre.
  const Vec3 n{std::sin(theta), 0.0, std::cos(theta)};
  test::add_sphere(p, m, 1, r, (r + kPlateHalfThickness) * n);
  CouplingDefinition def;
  def.frics = frics;
  def.fricd = fricd;
  def.damp = damp;
  CoupledRun run(std::move(m), std::move(p), test::fixed_rigid_plate(0.4, 8, theta), def, 5e-6,
                 coupling::BroadPhaseKind::FclTree, std::move(dem_loading));
  const Vec3 down{std::cos(theta), 0.0, -std::sin(theta)};
  std::vector<double> t, v;
  InclineResult res{0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 20000; ++k) {
    EXPECT_EQ(run.step(), Status::Ok);
    if (k >= 10000 && k % 50 == 0) {
      const Particles& q = run.dem->particles();
      t.push_back(run.dem->time());
      v.push_back(dot(q.v[0], down));
      res.max_speed = std::max(res.max_speed, std::abs(v.back()));
      res.max_spin = std::max(res.max_spin, norm(q.w[0]));
    }
  }
  res.accel_along = validation::fit_slope(t, v);
  res.rolling_spin = std::abs(v.back()) / r;
  return res;
}

TEST(CouplingRigidSurface, InclineSticksBelowTheFrictionAngleAndSlidesAbove) {
  const double mu = 0.4;
  const double theta_below = std::atan(mu) - 0.05, theta_above = std::atan(mu) + 0.1;
  // Rolling held by a rolling friction larger than tan(theta).
  const InclineResult stick = incline(theta_below, mu, 1.0);
  const InclineResult slide = incline(theta_above, mu, 1.0);
  const double a_slide = kG * (std::sin(theta_above) - mu * std::cos(theta_above));
  std::printf(
      "incline: below the friction angle speed <= %.2e m/s; above a = %.6f (Coulomb %.6f, %.3f %%), "
      "spin %.3f of rolling\n",
      stick.max_speed, slide.accel_along, a_slide, 100.0 * (slide.accel_along / a_slide - 1.0),
      slide.max_spin / slide.rolling_spin);
  EXPECT_LT(stick.max_speed, 1e-4) << "sticks";
  EXPECT_NEAR(slide.accel_along / a_slide, 1.0, 0.01);
  EXPECT_LT(slide.max_spin, 0.05 * slide.rolling_spin) << "it slides, it does not roll";
}

TEST(CouplingRigidSurface, InclineRollsAtFiveSeventhsGSinTheta) {
  const double theta = 0.3;
  const InclineResult roll = incline(theta, 0.5, 0.0);  // mu > 2/7 tan(theta): rolling without slip
  const double a = 5.0 / 7.0 * kG * std::sin(theta);
  std::printf("incline roll: a = %.6f, 5/7 g sin(theta) = %.6f (%.3f %%)\n", roll.accel_along, a,
              100.0 * (roll.accel_along / a - 1.0));
  EXPECT_NEAR(roll.accel_along / a, 1.0, 0.01);
}

// A sphere set down on a belt moving at V (LCVX): friction mu g accelerates
// it and spins it up until the contact point moves with the belt, after
// V / (3.5 mu g); then it rolls at 2/7 V (FRICD = 0).
TEST(CouplingRigidSurface, BeltSlidesUntilRollingAtTwoSeventhsOfItsSpeed) {
  const double V = 0.5, mu = 0.3, r = 5e-3;
  Model m = sphere_model(NormalLaw::Linear);
  Loading dem_loading;
  dem_loading.body_loads.push_back({2, -1, kG});
  Particles p;
  test::add_sphere(p, m, 1, r, {0.0, 0.0, r + kPlateHalfThickness});
  fem::Model belt = test::fixed_rigid_plate(2.0, 4);
  Loading fem_loading;
  fem_loading.curves.push_back(test::curve(1, {0.0, 10.0}, {V, V}));
  CouplingDefinition def;
  def.frics = mu;
  def.damp = 0.3;
  def.lcvx = 0;
  CoupledRun run(std::move(m), std::move(p), std::move(belt), def, 5e-6, coupling::BroadPhaseKind::FclTree,
                 std::move(dem_loading), std::move(fem_loading), {});
  const double t_slip = V / (3.5 * mu * kG);
  double t_end = -1.0;
  const int steps = static_cast<int>(2.0 * t_slip / 5e-6);
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(run.step(), Status::Ok);
    const Particles& q = run.dem->particles();
    // Slip: the belt's speed minus the speed of the sphere's lowest point.
    const double slip = V - (q.v[0].x - r * q.w[0].y);
    if (t_end < 0.0 && slip < 1e-3 * V) t_end = run.dem->time();
  }
  const double v_final = run.dem->particles().v[0].x;
  std::printf(
      "belt: slip ends at %.6f s (V/(3.5 mu g) = %.6f, %.2f %%), rolls at %.6f m/s (2/7 V = %.6f, %.3f %%)\n",
      t_end, t_slip, 100.0 * (t_end / t_slip - 1.0), v_final, 2.0 / 7.0 * V,
      100.0 * (v_final / (2.0 / 7.0 * V) - 1.0));
  EXPECT_NEAR(t_end / t_slip, 1.0, 0.02);
  EXPECT_NEAR(v_final / (2.0 / 7.0 * V), 1.0, 0.01);
}

}  // namespace
}  // namespace demfem
