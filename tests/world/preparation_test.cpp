// Checks the radius expansion (world/src/preparation.cpp, with
// Simulation::grow_radii): spheres generated loose in a periodic cell grow
// to a target solid fraction or mean stress and stop there; the growth's
// work keeps the energy balance; a target stress is held; frictionless
// growth packs denser than frictional growth of the same grains, at the
// fractions and coordinations the jamming literature gives near jamming
// (random close packing 0.64 and the isostatic 6 without friction; about
// 0.58 and 4.6 at mu = 0.5: Silbert 2010, Soft Matter 6, 2918; seed 002's
// constraint counting).
#include <gtest/gtest.h>

#include <cmath>

#include "demfem/core/packing.hpp"
#include "demfem/world/world.hpp"
#include "support/builders.hpp"

namespace demfem::world {
namespace {

constexpr double kSide = 0.018;

// 400 spheres of radii in [0.9, 1.1] mm at a solid fraction of 0.29 in a
// periodic cube of 18 mm, the region the whole cell; linear law, NDAMP 0.5.
WorldModel loose_cell(double fric, RadiusExpansion::Target mode, double target) {
  WorldModel m;
  m.dem = test::one_material(2500.0, 1e8, 0.3);
  m.dem.de.ndamp = 0.5;
  m.dem.de.tdamp = 0.5;
  m.dem.de.fric = fric;
  m.dem.domain.bounded = true;
  m.dem.domain.hi = {kSide, kSide, kSide};
  m.dem.domain.periodic = {true, true, true};
  MeasureRegion cell;
  cell.id = 1;
  cell.b = {kSide, kSide, kSide};
  m.measure_regions = {cell};
  SphereGeneration g;
  g.part = 0;
  g.count = 400;
  g.r_min = 0.9e-3;
  g.r_max = 1.1e-3;
  g.seed = 3;
  g.region = cell;
  generate_spheres(g, 2500.0, m.spheres);
  m.expansion.region_id = 1;
  m.expansion.mode = mode;
  m.expansion.target = target;
  m.expansion.rate = 2.0;  // per second: a relative growth of about 1e-4 a step
  m.time.end_time = 10.0;
  return m;
}

// Steps until the expansion stops (and `relax` steps more); false if it
// does not within `limit` steps.
bool grow(World& w, int64_t limit, int64_t relax = 0) {
  for (int64_t k = 0; k < limit && w.expanding(); ++k)
    if (w.step() != Status::Ok) return false;
  for (int64_t k = 0; k < relax; ++k)
    if (w.step() != Status::Ok) return false;
  return !w.expanding();
}

double fraction(const World& w) {
  Measurement m = w.measure(w.measure_regions()[0]);
  return m.solid_fraction;
}

TEST(RadiusExpansion, GrowsToTheTargetFractionAndStops) {
  World w(loose_cell(0.0, RadiusExpansion::Target::SolidFraction, 0.5));
  const double r0 = w.dem().particles().radius[0];
  const double phi0 = fraction(w);
  EXPECT_NEAR(phi0, 0.29, 0.01);
  ASSERT_TRUE(grow(w, 200000));
  EXPECT_GE(w.expansion_value(), 0.5);
  // The overshoot of one check: 3 RATE dt kExpansionCheckSteps (relative).
  EXPECT_LT(w.expansion_value(), 0.5 * (1.0 + 3.0 * 2.0 * w.dt() * kExpansionCheckSteps) + 1e-12);
  const double r1 = w.dem().particles().radius[0];
  EXPECT_NEAR(std::pow(r1 / r0, 3), w.expansion_value() / phi0, 1e-9);  // every radius by one factor
  for (int k = 0; k < 100; ++k) ASSERT_EQ(w.step(), Status::Ok);
  EXPECT_EQ(w.dem().particles().radius[0], r1);  // stopped for good
  EXPECT_GT(w.expansion_reached_time(), 0.0);
  // Mass with the radius at the density: m = 4/3 pi r^3 rho.
  EXPECT_NEAR(w.dem().particles().mass(0), test::sphere_mass(r1, 2500.0), 1e-9 * w.dem().particles().mass(0));
}

TEST(RadiusExpansion, TheGrowthsWorkKeepsTheEnergyBalance) {
  World w(loose_cell(0.0, RadiusExpansion::Target::MeanStress, 2000.0));
  ASSERT_TRUE(grow(w, 400000, 3000));  // reached, then held (radii up and down)
  const EnergyBalance b = w.energy_balance();
  EXPECT_GT(w.dem().work().growth, 0.0);
  // The dashpots dissipate what the growth put in beyond what the springs hold.
  EXPECT_GT(b.dissipated(), -0.01 * b.external);
  EXPECT_LT(b.dissipated(), b.external);
}

TEST(RadiusExpansion, ContactsTheGrowthClosesAreCountedFromTheFirstStep) {
  // Fast growth (RATE dt about 1e-2) of grains that touch nothing: each
  // step closes contacts from no force, whose springs a count with the
  // forces before the growth alone would miss (energy from nowhere, which
  // the guard stops at the first step: nothing was given yet). The
  // trapezoid counts them: every step goes, and the balance holds.
  WorldModel m = loose_cell(0.0, RadiusExpansion::Target::MeanStress, 2000.0);
  m.expansion.rate = 200.0;
  World w(std::move(m));
  for (int k = 0; k < 300; ++k) ASSERT_EQ(w.step(true), Status::Ok) << w.last_error();
  const EnergyBalance b = w.energy_balance();
  ASSERT_GT(b.elastic, 0.0);
  EXPECT_GT(b.dissipated(), -1e-3 * b.external);
  EXPECT_LT(b.dissipated(), b.external);
}

// The same grains grown to the same small mean stress, 200 Pa (overlaps of
// about 1e-3 of the diameter: near jamming), without and with friction,
// then held there for 12000 steps: the first reach is dynamic (at a
// fraction near 0.60 without friction), the held stress lets the packing
// creep to its jammed state (0.638 after about 8000 steps).
TEST(RadiusExpansion, FrictionlessGrowthPacksDenserThanFrictional) {
  World dense(loose_cell(0.0, RadiusExpansion::Target::MeanStress, 200.0));
  World loose(loose_cell(0.5, RadiusExpansion::Target::MeanStress, 200.0));
  ASSERT_TRUE(grow(dense, 400000, 12000));
  ASSERT_TRUE(grow(loose, 400000, 12000));
  const Measurement md = dense.measure(dense.measure_regions()[0]);
  const Measurement ml = loose.measure(loose.measure_regions()[0]);
  // The stress is held (measured 200.0 and 199.9 Pa).
  EXPECT_NEAR(-(md.stress[0] + md.stress[1] + md.stress[2]) / 3.0, 200.0, 4.0);
  EXPECT_NEAR(-(ml.stress[0] + ml.stress[1] + ml.stress[2]) / 3.0, 200.0, 4.0);
  // Measured 0.638 and 0.576; Z_mech 6.2 and 4.63.
  EXPECT_NEAR(md.solid_fraction, 0.64, 0.015);
  EXPECT_NEAR(ml.solid_fraction, 0.58, 0.02);
  EXPECT_GT(md.solid_fraction - ml.solid_fraction, 0.04);
  EXPECT_NEAR(md.coordination_mech, 6.0, 0.4);
  EXPECT_NEAR(ml.coordination_mech, 4.6, 0.4);
}

TEST(RadiusExpansion, BadDefinitionsAreRefused) {
  WorldModel m = loose_cell(0.0, RadiusExpansion::Target::SolidFraction, 1.5);
  try {
    World w(std::move(m));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("field TARGET must lie in (0, 1)"), std::string::npos) << e.what();
  }
  m = loose_cell(0.0, RadiusExpansion::Target::SolidFraction, 0.5);
  m.expansion.region_id = 9;
  try {
    World w(std::move(m));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("region 9 is not defined"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace demfem::world
