// Checks core/src/overlaps.cpp and the guards of core/src/simulation.cpp
// built on it: the set-up report of initial overlaps (PENTOL, PENCHK), the
// refusal of spheres placed inside each other, the blow-up guard on a
// contact deeper than kDeepOverlap, and a NaN velocity reported (std::max
// drops a NaN: the check once never fired).
#include "demfem/core/overlaps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "support/thrown.hpp"

namespace demfem {
namespace {

constexpr double kR = 1e-3;

Model base_model() { return test::one_material(2500.0, 1e7, 0.3); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string construction_error(const Model& m, const Particles& p) {
  return test::thrown_message([&] { Simulation sim(m, p); });
}

TEST(Overlaps, FindsTheDeepestPairAndCountsThoseBeyondTheFraction) {
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {1.98 * kR, 0, 0});  // 2 % of r
  test::add_sphere(p, m, 3, kR, {0, 1.9 * kR, 0});   // 10 % of r
  test::add_sphere(p, m, 4, kR, {0, 0, 5 * kR});     // apart
  Simulation sim(m, p);
  const OverlapReport r =
      find_overlaps(sim.particles(), sim.neighbours(), sim.wall_contacts(), m.walls, 0.01);
  EXPECT_EQ(r.count, 2);
  EXPECT_EQ(r.worst.id_i, 1);
  EXPECT_EQ(r.worst.id_j, 3);
  EXPECT_NEAR(r.worst.depth, 0.1 * kR, 1e-12);
  EXPECT_NEAR(r.worst.ratio, 0.1, 1e-9);
  EXPECT_EQ(find_overlaps(sim.particles(), sim.neighbours(), sim.wall_contacts(), m.walls, 0.05).count, 1);
}

TEST(Overlaps, InitialOverlapBeyondPentolIsAWarningWithCountDeepestAndIds) {
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 11, kR, {0, 0, 0});
  test::add_sphere(p, m, 12, kR, {1.5 * kR, 0, 0});    // 50 %
  test::add_sphere(p, m, 13, kR, {0, 1.999 * kR, 0});  // 0.1 %: below PENTOL = 1 %
  Simulation sim(m, p);
  ASSERT_EQ(sim.warnings().size(), 1u);
  const std::string& w = sim.warnings()[0];
  EXPECT_TRUE(contains(w, "1 initial overlap deeper than PENTOL")) << w;
  EXPECT_TRUE(contains(w, "nodes 11 and 12 overlap by 0.0005 (50 %")) << w;
}

TEST(Overlaps, PenchkOneRefusesTheInitialOverlaps) {
  Model m = base_model();
  m.de.penchk = 1;
  Particles p;
  test::add_sphere(p, m, 11, kR, {0, 0, 0});
  test::add_sphere(p, m, 12, kR, {1.9 * kR, 0, 0});
  const std::string e = construction_error(m, p);
  EXPECT_TRUE(contains(e, "nodes 11 and 12")) << e;
  EXPECT_TRUE(contains(e, "PENCHK = 1")) << e;
}

TEST(Overlaps, PentolAndPenchkOutOfRangeAreRefused) {
  Model m = base_model();
  m.de.pentol = 0.0;
  EXPECT_TRUE(contains(construction_error(m, {}), "PENTOL")) << "PENTOL = 0";
  m.de.pentol = 0.01;
  m.de.penchk = 2;
  EXPECT_TRUE(contains(construction_error(m, {}), "PENCHK"));
}

TEST(Overlaps, InitialOverlapWithAWallIsReported) {
  Model m = base_model();
  PlanarWall floor;
  floor.normal = {0, 0, 1};
  m.walls = {floor};
  Particles p;
  test::add_sphere(p, m, 5, kR, {0, 0, 0.01 * kR});  // 99 % through the wall
  Simulation sim(m, p);
  ASSERT_EQ(sim.warnings().size(), 1u);
  EXPECT_TRUE(contains(sim.warnings()[0], "node 5 overlaps *RIGIDWALL_PLANAR 1 by")) << sim.warnings()[0];
  EXPECT_TRUE(contains(sim.warnings()[0], "(99 % of its radius)")) << sim.warnings()[0];
}

// A blank coordinate is enough to put two spheres on one centre: the pair
// kernel's normal was 0/0 and the run ended "ok" with NaN energies.
TEST(Overlaps, SpheresOnOneCentreAreRefused) {
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {0, 0, 0});
  test::add_sphere(p, m, 3, kR, {0, 0, 5 * kR}, {0, 0, -1});
  const std::string e = construction_error(m, p);
  EXPECT_TRUE(contains(e, "nodes 1 and 2 overlap by 0.002 (200 %")) << e;
  EXPECT_TRUE(contains(e, "inside another")) << e;
}

// Two spheres that fly into each other in one step, centre onto centre.
TEST(BlowUpGuard, ContactDeeperThanTheRadiusStopsTheRunNamingThePair) {
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 7, kR, {-1.0, 0, 0}, {1.0, 0, 0});
  test::add_sphere(p, m, 9, kR, {1.0, 0, 0}, {-1.0, 0, 0});
  Simulation sim(m, p, {}, test::fixed_step(1.0));
  EXPECT_EQ(sim.step(), Status::NonFiniteState);
  EXPECT_TRUE(contains(sim.last_error(), "nodes 7 and 9 overlap by 0.002")) << sim.last_error();
  EXPECT_TRUE(contains(sim.last_error(), "at step 1")) << sim.last_error();
  EXPECT_TRUE(contains(sim.last_error(), "time step too large")) << sim.last_error();
  EXPECT_FALSE(sim.locked());
  // The force of coincident centres is zero, not NaN: the state stays finite.
  const Energies e = sim.energies();
  EXPECT_TRUE(std::isfinite(e.kinetic + e.rotational + e.elastic));
}

TEST(BlowUpGuard, SphereDrivenThroughAWallStopsTheRun) {
  Model m = base_model();
  PlanarWall floor;
  floor.normal = {0, 0, 1};
  m.walls = {floor};
  Particles p;
  test::add_sphere(p, m, 4, kR, {0, 0, 2 * kR}, {0, 0, -3e-3});
  Simulation sim(m, p, {}, test::fixed_step(1.0));
  EXPECT_EQ(sim.step(), Status::NonFiniteState);
  EXPECT_TRUE(contains(sim.last_error(), "node 4 overlaps *RIGIDWALL_PLANAR 1")) << sim.last_error();
}

TEST(BlowUpGuard, NanVelocityIsReportedNotDropped) {
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {0.1, 0, 0});
  test::add_sphere(p, m, 2, kR, {0, 0, 5 * kR});
  test::add_sphere(p, m, 3, kR, {0, 0, 10 * kR}, {0.2, 0, 0});
  Simulation sim(m, p);
  ASSERT_EQ(sim.step(), Status::Ok);
  // Behind the largest speed, so that std::max(vmax2, NaN) kept 0.04.
  const auto& ids = sim.particles().id;
  const size_t two = static_cast<size_t>(std::find(ids.begin(), ids.end(), 2) - ids.begin());
  sim.set_velocity(two, {std::numeric_limits<double>::quiet_NaN(), 0, 0});
  EXPECT_EQ(sim.step(), Status::NonFiniteState);
  EXPECT_TRUE(contains(sim.last_error(), "node 2 has a non-finite position or velocity")) << sim.last_error();
}

// Found by capi_fuzz: a finite velocity times the step overflowed the
// position to inf, which the check of the velocities let through; the
// rebuild then made a NaN of it and cast it to a cell index.
TEST(BlowUpGuard, PositionThatOverflowsIsReported) {
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {1e150, 0, 0});
  test::add_sphere(p, m, 2, kR, {0, 0, 5 * kR});
  Simulation sim(m, p, {}, test::fixed_step(1e160));
  EXPECT_EQ(sim.step(), Status::NonFiniteState);
  EXPECT_TRUE(contains(sim.last_error(), "node 1 has a non-finite position or velocity")) << sim.last_error();
}

TEST(BlowUpGuard, PositionsWrittenInsideAnotherSphereAreRefused) {
  Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {0, 0, 5 * kR});
  Simulation sim(m, p);
  const auto& ids = sim.particles().id;
  sim.set_position(static_cast<size_t>(std::find(ids.begin(), ids.end(), 2) - ids.begin()), {0, 0, 0});
  EXPECT_EQ(sim.refresh(), Status::InvalidArgument);
  EXPECT_TRUE(contains(sim.last_error(), "nodes 1 and 2")) << sim.last_error();
}

}  // namespace
}  // namespace demfem
