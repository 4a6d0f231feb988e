// Checks World::measure (world/src/world.cpp): the contacts with FE
// surfaces enter a region's stress at their contact points, and the contact
// forces are kept on the steps a measurement needs.
#include <gtest/gtest.h>

#include <cmath>

#include "demfem/world/world.hpp"
#include "support/builders.hpp"
#include "support/host_plate.hpp"

namespace demfem::world {
namespace {

constexpr double kR = 0.01, kRho = 2500.0, kG = 9.81;

WorldModel sphere_on_plate(bool any_step) {
  WorldModel m;
  m.dem = test::one_material(kRho, 1e7, 0.25);
  m.loading.body_loads.push_back({2, -1, kG});
  test::add_sphere(m.spheres, m.dem, 1, kR, {0.0, 0.0, kR});
  HostSurfaceSpec plate = test::host_plate();  // thickness 0: its surface is z = 0
  plate.coupling.damp = 0.5;
  m.hosts = {plate};
  MeasureRegion region;
  region.id = 7;
  region.a = {-0.05, -0.05, 0.0};
  region.b = {0.05, 0.05, 0.05};
  m.measure_regions = {region};
  m.measure_any_step = any_step;
  m.time.end_time = 1.0;
  return m;
}

// A damped sphere settled on a plate: the plate pushes up with m g at the
// contact point, its centre's height z below the centre, so the region's
// sigma_zz = -z m g / V (compression), and nothing else.
TEST(WorldMeasure, ASurfaceContactActsAtItsContactPoint) {
  World w(sphere_on_plate(true));
  for (int k = 0; k < 4000; ++k) ASSERT_EQ(w.step(), Status::Ok);
  Measurement out;
  ASSERT_EQ(w.measure(0, out), Status::Ok);
  const double weight = test::sphere_mass(kR, kRho) * kG;
  const double z = w.dem().particles().x[0].z;
  const double volume = w.measure_regions()[0].volume();
  EXPECT_EQ(out.spheres, 1);
  EXPECT_NEAR(out.stress[2] / (-z * weight / volume), 1.0, 1e-4);
  EXPECT_NEAR(out.stress[0], 0.0, 1e-9 * std::abs(out.stress[2]));
  EXPECT_NEAR(out.stress[5], 0.0, 1e-9 * std::abs(out.stress[2]));
  EXPECT_EQ(w.measure(1, out), Status::InvalidArgument);
}

// Without measure_any_step the forces are kept on the steps a region is
// due only (here: every glstat step, none set, so the end); measuring
// between them is refused, not answered from stale forces.
TEST(WorldMeasure, ForcesAreKeptOnlyWhereARegionIsDue) {
  WorldModel m = sphere_on_plate(false);
  World w(std::move(m));
  Measurement out;
  EXPECT_EQ(w.measure(0, out), Status::Ok);  // t = 0: the constructor's forces
  ASSERT_EQ(w.step(), Status::Ok);
  EXPECT_EQ(w.measure(0, out), Status::WrongPhase);
}

}  // namespace
}  // namespace demfem::world
