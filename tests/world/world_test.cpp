// Checks world/src/world.cpp and host_surfaces.cpp: host surfaces
// (placement over an interval, sub-cycling, the mean of their forces).
#include "demfem/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/builders.hpp"
#include "support/host_plate.hpp"

namespace demfem::world {
namespace {

constexpr double kR = 0.01, kRho = 2500.0, kG = 9.81;

// One sphere above a 2 x 2 quad plate at z = 0 that a host owns.
struct PlateWorld {
  WorldModel deck;
  HostSurfaceSpec plate = test::host_plate();
  PlateWorld(double z_sphere, double damp) {
    deck.dem = test::one_material(kRho, 1e7, 0.25);
    deck.loading.body_loads.push_back({2, -1, kG});
    test::add_sphere(deck.spheres, deck.dem, 1, kR, {0.0, 0.0, z_sphere});
    plate.coupling.damp = damp;
  }
  std::unique_ptr<World> build() {
    WorldModel m = deck;
    m.hosts = {plate};
    return std::make_unique<World>(std::move(m));
  }
};

std::vector<double> positions(const HostSurfaceSpec& s, double dz) {
  std::vector<double> x;
  for (const Vec3& p : s.x0) x.insert(x.end(), {p.x, p.y, p.z + dz});
  return x;
}

TEST(World, AdvanceSubCyclesTheHostStepInEqualStableSteps) {
  PlateWorld pw(0.5, 0.0);
  auto w = pw.build();
  const double dt = w->stable_dt();
  int64_t n = 0;
  ASSERT_EQ(w->advance(5.5 * dt, n), Status::Ok);
  EXPECT_EQ(n, 6);
  EXPECT_NEAR(w->time(), 5.5 * dt, 1e-12 * dt);
  EXPECT_EQ(w->dt(), dt);  // plain steps go on with the stable step
  ASSERT_EQ(w->advance(3.0 * dt, n), Status::Ok);
  EXPECT_EQ(n, 3);
  EXPECT_NEAR(w->time(), 8.5 * dt, 1e-12 * dt);
  EXPECT_NE(w->advance(-dt, n), Status::Ok);
  EXPECT_NE(w->advance(std::nan(""), n), Status::Ok);
}

TEST(World, HostNodesMoveLinearlyToTheTargetAndStayThere) {
  PlateWorld pw(0.5, 0.0);
  auto w = pw.build();
  const double h = 4.0 * w->dt(), dz = -0.002;
  const std::vector<double> target = positions(pw.plate, dz);
  ASSERT_EQ(w->set_host_target(0, target.data(), nullptr), Status::Ok);
  w->begin_host_interval(h);
  const fem::Structure& fe = *w->fem();
  const size_t first = fe.nodes() - pw.plate.x0.size();
  for (int k = 1; k <= 4; ++k) {
    ASSERT_EQ(w->step(), Status::Ok);
    for (size_t i = 0; i < pw.plate.x0.size(); ++i) {
      EXPECT_NEAR(fe.positions()[first + i].z, dz * k / 4.0, 1e-15) << "node " << i << " step " << k;
      // Without velocities the secant: dz / h.
      EXPECT_NEAR(fe.velocities()[first + i].z, dz / h, 1e-9 * std::abs(dz / h));
    }
  }
  ASSERT_EQ(w->step(), Status::Ok);  // past the interval: at rest at the target
  EXPECT_DOUBLE_EQ(fe.positions()[first].z, dz);
  EXPECT_EQ(fe.velocities()[first].z, 0.0);
}

TEST(World, HostForcesAreTheSpheresWeightOnARestingSphere) {
  // A damped sphere settles on the plate; the mean force on the plate's
  // nodes is its weight, downward.
  PlateWorld pw(kR, 0.5);
  auto w = pw.build();
  const double m = test::sphere_mass(kR, kRho);
  int64_t n = 0;
  const std::vector<double> still = positions(pw.plate, 0.0);
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(w->set_host_target(0, still.data(), nullptr), Status::Ok);
    ASSERT_EQ(w->advance(10.0 * w->stable_dt(), n), Status::Ok);
  }
  std::vector<double> f(3 * pw.plate.x0.size()), mom(f.size());
  w->host_forces(0, f.data(), mom.data());
  Vec3 total;
  for (size_t i = 0; i < pw.plate.x0.size(); ++i) total += Vec3{f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  EXPECT_NEAR(total.z, -m * kG, 1e-4 * m * kG);
  EXPECT_NEAR(total.x, 0.0, 1e-9 * m * kG);
  EXPECT_NEAR(total.y, 0.0, 1e-9 * m * kG);
}

TEST(World, ANonFiniteTargetIsRefusedAndChangesNothing) {
  PlateWorld pw(0.5, 0.0);
  auto w = pw.build();
  std::vector<double> bad = positions(pw.plate, 0.01);
  bad[4] = std::nan("");
  EXPECT_EQ(w->set_host_target(0, bad.data(), nullptr), Status::InvalidArgument);
  EXPECT_NE(w->last_error().find("node 1"), std::string::npos) << w->last_error();
  w->begin_host_interval(w->stable_dt());
  ASSERT_EQ(w->step(), Status::Ok);
  const fem::Structure& fe = *w->fem();
  EXPECT_EQ(fe.positions()[fe.nodes() - 9].z, 0.0);  // still where it started
}

}  // namespace
}  // namespace demfem::world

namespace demfem::world {
namespace {

TEST(World, PhaseSecondsAddUpWithinTheStepsTotal) {
  PlateWorld pw(kR + 0.001, 0.5);
  auto w = pw.build();
  EXPECT_EQ(w->phase_seconds().total, 0.0);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(w->step(), Status::Ok);
  const World::PhaseSeconds& s = w->phase_seconds();
  EXPECT_GT(s.dem, 0.0);
  EXPECT_GT(s.coupling, 0.0);  // the host plate's coupling
  EXPECT_GE(s.fe, 0.0);
  EXPECT_LE(s.dem + s.fe + s.coupling, s.total);
}

}  // namespace
}  // namespace demfem::world
