// Checks core/src/measure.cpp: the regions' rules and shapes, and what a
// region measures against analytic values: the Love-Weber stress of a
// periodic FCC crystal compressed by the Hertz law (the validation of the
// triaxial issue: within 0.5 %; it is exact to rounding here), its solid
// fraction and coordination (exact), a sphere pressed on a wall, a contact
// with one centre outside, and the rattlers.
#include "demfem/core/measure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "demfem/core/law/normal_hertz.hpp"
#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"

namespace demfem {
namespace {

constexpr double kE = 1e7, kNu = 0.3, kRho = 2500.0;

Model hertz_model() {
  Model m = test::one_material(kRho, kE, kNu);
  m.de.law = NormalLaw::Hertz;
  return m;
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

MeasureRegion box(const Vec3& a, const Vec3& b) {
  MeasureRegion r;
  r.id = 1;
  r.a = a;
  r.b = b;
  return r;
}

TEST(MeasureRegion, RulesNameTheField) {
  MeasureRegion r = box({0, 0, 0}, {1, 1, 1});
  EXPECT_FALSE(r.check());
  r.id = 0;
  EXPECT_EQ(r.check()->field, "ID");
  r = box({0, 0, 0}, {1, 0, 1});
  EXPECT_EQ(r.check()->field, "Y2");
  r = box({0, 0, 0}, {1, 1, 1});
  r.dt = -1.0;
  EXPECT_EQ(r.check()->field, "DT");
  r = box({0, 0, std::nan("")}, {1, 1, 1});
  EXPECT_EQ(r.check()->field, "Z1");
  r = box({0, 0, 0}, {0, 0, 1});
  r.shape = MeasureRegion::Shape::Cylinder;
  EXPECT_EQ(r.check()->field, "R");
  r.radius = 0.5;
  EXPECT_FALSE(r.check());
  r.b = r.a;
  EXPECT_EQ(r.check()->field, "X2");
  r.shape = static_cast<MeasureRegion::Shape>(3);
  EXPECT_EQ(r.check()->field, "TYPE");
}

TEST(MeasureRegion, ShapesAndVolumes) {
  const MeasureRegion b = box({1, 2, 3}, {0, 0, 0});  // corners in any order
  EXPECT_DOUBLE_EQ(b.volume(), 6.0);
  EXPECT_TRUE(b.contains({0.5, 1.0, 2.9}));
  EXPECT_FALSE(b.contains({0.5, 2.1, 1.0}));
  MeasureRegion c = box({1, 1, 0}, {1, 1, 2});  // a cylinder along z through (1, 1)
  c.shape = MeasureRegion::Shape::Cylinder;
  c.radius = 0.5;
  EXPECT_NEAR(c.volume(), std::numbers::pi * 0.25 * 2.0, 1e-15);
  EXPECT_TRUE(c.contains({1.3, 1.3, 1.9}));
  EXPECT_FALSE(c.contains({1.4, 1.4, 1.0}));  // 0.566 from the axis
  EXPECT_FALSE(c.contains({1.0, 1.0, 2.1}));  // beyond an end
  // An oblique cylinder: along (1, 1, 1) from the origin.
  MeasureRegion o = box({0, 0, 0}, {1, 1, 1});
  o.shape = MeasureRegion::Shape::Cylinder;
  o.radius = 0.1;
  EXPECT_TRUE(o.contains({0.5, 0.5, 0.55}));
  EXPECT_FALSE(o.contains({0.5, 0.5, 0.7}));
}

// A periodic FCC crystal of 3 x 3 x 3 cells (108 spheres) whose spheres
// overlap their 12 neighbours by d: each contact carries the Hertz force
// F = 4/3 Y* sqrt(R*) d^(3/2), and sigma = -(1/V) sum l (x) f gives an
// isotropic -8 l F / a^3 (4 spheres per cell, 6 contacts each, <n_x^2> = 1/3).
TEST(Measure, PeriodicFccCrystalHasTheAnalyticStressFractionAndCoordination) {
  const double a = 1e-3, r = 0.36e-3;
  const int cells = 3;
  const double side = cells * a;
  Model m = hertz_model();
  m.domain.bounded = true;
  m.domain.lo = {0, 0, 0};
  m.domain.hi = {side, side, side};
  m.domain.periodic = {true, true, true};
  Particles p;
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  int64_t id = 1;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const Vec3& b : basis)
          test::add_sphere(p, m, id++, r, a * (Vec3{i + 0.25, j + 0.25, k + 0.25} + b));
  const Simulation sim(m, p, {}, test::fixed_step(1e-7));
  ASSERT_TRUE(sim.contact_forces_current());
  const Measurement out = measure(box({0, 0, 0}, {side, side, side}), sim, {});

  const double l = a / std::sqrt(2.0), overlap = 2.0 * r - l;
  const double y_eff = law::hertz_y_eff(kE, kNu, kE, kNu);
  const double force = 4.0 / 3.0 * y_eff * std::sqrt(0.5 * r) * std::pow(overlap, 1.5);
  const double pressure = 8.0 * l * force / (a * a * a);
  EXPECT_EQ(out.spheres, 108);
  EXPECT_NEAR(out.solid_fraction, 108 * sphere_volume(r) / (side * side * side), 1e-14);
  EXPECT_DOUBLE_EQ(out.coordination, 12.0);
  EXPECT_DOUBLE_EQ(out.coordination_mech, 12.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(out.stress[k] / -pressure, 1.0, 1e-9) << k;
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(out.stress[k] / pressure, 0.0, 1e-9) << k;
}

// A sphere pressed into the floor z = 0 by d: the wall's force F (Hertz
// against a half-space, R* = R) acts at the wall's plane, a lever R - d
// below the centre: sigma_zz = -(R - d) F / V, nothing else.
TEST(Measure, WallContactActsAtTheWallsPlane) {
  const double r = 1e-3, overlap = 2e-5;
  Model m = hertz_model();
  PlanarWall floor;
  floor.normal = {0, 0, 1};
  m.walls.push_back(floor);
  Particles p;
  test::add_sphere(p, m, 1, r, {0, 0, r - overlap});
  const Simulation sim(m, p, {}, test::fixed_step(1e-7));
  const MeasureRegion region = box({-2e-3, -2e-3, 0}, {2e-3, 2e-3, 2e-3});
  const Measurement out = measure(region, sim, {});
  // The wall is a half-space of the sphere's material.
  const double force = 4.0 / 3.0 * law::hertz_y_eff(kE, kNu, kE, kNu) * std::sqrt(r) * std::pow(overlap, 1.5);
  EXPECT_NEAR(out.stress[2] / (-(r - overlap) * force / region.volume()), 1.0, 1e-12);
  EXPECT_EQ(out.stress[0], 0.0);
  EXPECT_EQ(out.stress[3], 0.0);
  EXPECT_EQ(out.coordination, 0.0);  // a wall contact is not a sphere-sphere contact
}

// Two equal spheres touching along x, the region holding one of them: its
// coordination is 2 x (1/2) / 1 = 1 and the stress its own share, half
// what the region holding both measures (per its volume).
TEST(Measure, ContactWithOneCentreOutsideCountsHalf) {
  const double r = 1e-3, overlap = 1e-5;
  Model m = hertz_model();
  Particles p;
  test::add_sphere(p, m, 1, r, {0, 0, 0});
  test::add_sphere(p, m, 2, r, {2 * r - overlap, 0, 0});
  const Simulation sim(m, p, {}, test::fixed_step(1e-7));
  const MeasureRegion one = box({-r, -r, -r}, {r, r, r});
  const MeasureRegion both = box({-r, -r, -r}, {3 * r, r, r});
  const Measurement m1 = measure(one, sim, {}), m2 = measure(both, sim, {});
  EXPECT_EQ(m1.spheres, 1);
  EXPECT_DOUBLE_EQ(m1.coordination, 1.0);
  EXPECT_DOUBLE_EQ(m2.coordination, 1.0);
  EXPECT_DOUBLE_EQ(m1.coordination_mech, 0.0);  // a chain of two: both rattlers
  const double force =
      4.0 / 3.0 * law::hertz_y_eff(kE, kNu, kE, kNu) * std::sqrt(0.5 * r) * std::pow(overlap, 1.5);
  const double l = 2 * r - overlap;
  EXPECT_NEAR(m2.stress[0] / (-l * force / both.volume()), 1.0, 1e-12);
  EXPECT_NEAR(m1.stress[0] * one.volume() / (m2.stress[0] * both.volume()), 0.5, 1e-12);
  EXPECT_EQ(m1.stress[1], 0.0);
}

// A triangle of touching spheres with a fourth touching one corner: the
// fourth is a rattler (one contact); once it leaves, the corner keeps 2.
TEST(Measure, RattlersLeaveTheMechanicalCoordination) {
  const double r = 1e-3, d = 2 * r - 1e-5;
  Model m = hertz_model();
  Particles p;
  test::add_sphere(p, m, 1, r, {0, 0, 0});
  test::add_sphere(p, m, 2, r, {d, 0, 0});
  test::add_sphere(p, m, 3, r, {0.5 * d, 0.5 * std::sqrt(3.0) * d, 0});
  test::add_sphere(p, m, 4, r, {-d, 0, 0});
  const Simulation sim(m, p, {}, test::fixed_step(1e-7));
  const Measurement out = measure(box({-5 * r, -5 * r, -5 * r}, {5 * r, 5 * r, 5 * r}), sim, {});
  EXPECT_EQ(out.spheres, 4);
  EXPECT_DOUBLE_EQ(out.coordination, (2 + 2 + 3 + 1) / 4.0);
  EXPECT_DOUBLE_EQ(out.coordination_mech, 2.0);
}

// Surface contacts (from a coupling) act at their contact points.
TEST(Measure, SurfaceContactsAddTheirDyads) {
  const double r = 1e-3;
  const Model m = hertz_model();
  Particles p;
  test::add_sphere(p, m, 1, r, {0, 0, 0});
  const Simulation sim(m, p, {}, test::fixed_step(1e-7));
  const MeasureRegion region = box({-r, -r, -r}, {r, r, r});
  const std::vector<PointContact> surface = {{0, {0, 0, 2.0}, {0, 0, -0.9 * r}},
                                             {0, {0.5, 0, 0}, {-0.9 * r, 0, 0}}};
  const Measurement out = measure(region, sim, surface);
  const double v = region.volume();
  EXPECT_DOUBLE_EQ(out.stress[2], -0.9 * r * 2.0 / v);
  EXPECT_DOUBLE_EQ(out.stress[0], -0.9 * r * 0.5 / v);
  EXPECT_EQ(out.stress[5], 0.0);
}

}  // namespace
}  // namespace demfem
