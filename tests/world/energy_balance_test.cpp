// Checks world/src/energy.cpp: the whole run's energy balance (what it holds
// against what it was given) on cases whose answer is known, and the
// blow-up guard's energy test on runs that gain energy from nowhere.
//   - free fall: the body load's work is m g times the drop (exactly, the
//     drift's own displacement), and nothing is lost;
//   - undamped contacts (a wall, another sphere, a capillary bridge, a free
//     rigid FE plate through a coupling, a host surface): the total stays
//     initial + external to the leapfrog's error;
//   - a damped head-on impact dissipates 1/2 m* v^2 (1 - e^2), e the linear
//     law's restitution at its NDAMP;
//   - a belt sets a sphere rolling: it does the work m V^2 / 3.5 (the
//     friction mu m g over the slip time V / (3.5 mu g), at the belt's V);
//   - a time step above the stable one stops the run naming the cause.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "demfem/world/world.hpp"
#include "support/builders.hpp"
#include "support/coupled_run.hpp"
#include "support/fem_builders.hpp"
#include "support/host_plate.hpp"
#include "validation/validation_support.hpp"

namespace demfem::world {
namespace {

constexpr double kR = 0.01, kRho = 2500.0, kE = 1e7, kG = 9.81;

double mass() { return test::sphere_mass(kR, kRho); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The largest |dissipated| over the run, relative to the most it was
// given (as the guard measures it).
struct BalanceWatch {
  double most_dissipated = 0.0, most_given = 0.0;
  void look(const World& w) {
    const EnergyBalance b = w.energy_balance();
    most_dissipated = std::max(most_dissipated, std::abs(b.dissipated()));
    most_given = std::max(most_given, std::abs(b.initial + b.external));
  }
  double worst() const { return most_dissipated / most_given; }
};

TEST(EnergyBalance, FreeFallGravityWorkIsTheWeightTimesTheDrop) {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  m.loading = test::gravity(kG);
  test::add_sphere(m.spheres, m.dem, 1, kR, {0.0, 0.0, 1.0}, {0.3, 0.0, 0.5});
  World w(std::move(m));
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(w.step(true), Status::Ok);
  const EnergyBalance b = w.energy_balance();
  const double drop = 1.0 - w.dem().particles().x[0].z;
  EXPECT_NEAR(b.external, mass() * kG * drop, 1e-12 * mass() * kG * std::abs(drop));
  EXPECT_NEAR(b.initial, 0.5 * mass() * (0.09 + 0.25), 1e-15);
  EXPECT_NEAR(b.dissipated(), 0.0, 1e-12 * b.total());
}

TEST(EnergyBalance, UndampedBouncesOnAWallKeepTheBalance) {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  m.dem.walls.push_back({{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0.0, {}});
  m.loading = test::gravity(kG);
  test::add_sphere(m.spheres, m.dem, 1, kR, {0.0, 0.0, 2.0 * kR});
  World w(std::move(m));
  BalanceWatch watch;
  int bounces = 0;
  double vz_before = 0.0;
  for (int k = 0; k < 200000 && bounces < 3; ++k) {
    ASSERT_EQ(w.step(true), Status::Ok);
    watch.look(w);
    const double vz = w.dem().particles().v[0].z;
    bounces += vz > 0.0 && vz_before <= 0.0;
    vz_before = vz;
  }
  EXPECT_EQ(bounces, 3);
  std::printf("wall bounces: |dissipated| <= %.3g of what was given\n", watch.worst());
  EXPECT_LT(watch.worst(), 1e-2);
}

// Two spheres head-on at v each, no gravity: after they part, the balance
// has lost 1/2 m* (2 v)^2 (1 - e^2).
void head_on(double ndamp, double& dissipated, double& expected) {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  m.dem.de.ndamp = ndamp;
  const double v = 0.5;
  test::add_sphere(m.spheres, m.dem, 1, kR, {-1.2 * kR, 0.0, 0.0}, {v, 0.0, 0.0});
  test::add_sphere(m.spheres, m.dem, 2, kR, {1.2 * kR, 0.0, 0.0}, {-v, 0.0, 0.0});
  World w(std::move(m));
  for (int k = 0; k < 100000; ++k) {
    ASSERT_EQ(w.step(true), Status::Ok);
    if (w.dem().particles().v[0].x < 0.0 && w.dem().contacts() == 0) break;
  }
  ASSERT_EQ(w.dem().contacts(), 0);
  const double e = validation::impact::linear_restitution(ndamp);
  dissipated = w.energy_balance().dissipated();
  expected = 0.5 * (0.5 * mass()) * (2.0 * v) * (2.0 * v) * (1.0 - e * e);
}

TEST(EnergyBalance, DampedImpactDissipatesWhatTheRestitutionSays) {
  for (double ndamp : {0.1, 0.3, 0.6}) {
    double dissipated = 0.0, expected = 0.0;
    head_on(ndamp, dissipated, expected);
    std::printf("NDAMP %.1f: dissipated %.6e, 1/2 m* v^2 (1 - e^2) %.6e (%.3f %%)\n", ndamp, dissipated,
                expected, 100.0 * (dissipated / expected - 1.0));
    EXPECT_NEAR(dissipated / expected, 1.0, 0.01) << "NDAMP " << ndamp;
  }
  double dissipated = 0.0, expected = 0.0;
  head_on(0.0, dissipated, expected);
  EXPECT_NEAR(dissipated, 0.0, 5e-3 * mass() * 0.25);  // the leapfrog's error, by phase
}

// Two spheres a bridge apart pull together, collide, part and meet again:
// the bridge's potential (< 0) holds what their kinetic energy gains.
TEST(EnergyBalance, ACapillaryBridgeKeepsTheBalance) {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  m.dem.de.cap = 1;
  m.dem.de.gamma = 0.072;
  m.dem.de.capvol = 0.01;
  m.dem.de.capang = 20.0;
  test::add_sphere(m.spheres, m.dem, 1, kR, {-kR - 2e-4, 0.0, 0.0});
  test::add_sphere(m.spheres, m.dem, 2, kR, {kR + 2e-4, 0.0, 0.0});
  World w(std::move(m));
  const EnergyBalance b0 = w.energy_balance();
  ASSERT_LT(b0.capillary, 0.0);  // 4e-4 apart: inside the bridge's reach
  double vmax = 0.0, worst = 0.0;
  for (int k = 0; k < 40000; ++k) {
    ASSERT_EQ(w.step(true), Status::Ok);
    vmax = std::max(vmax, std::abs(w.dem().particles().v[0].x));
    worst = std::max(worst, std::abs(w.energy_balance().dissipated()) / std::abs(b0.capillary));
  }
  EXPECT_GT(0.5 * mass() * vmax * vmax, 0.1 * std::abs(b0.capillary));  // the bridge did pull
  std::printf("capillary: |dissipated| <= %.3g of the bridge's energy\n", worst);
  EXPECT_LT(worst, 1e-2);
}

// A sphere strikes a free rigid FE plate, no gravity, undamped: the plate
// takes momentum and energy through the coupling, the balance holds.
TEST(EnergyBalance, ASphereStrikingAFreeRigidPlateKeepsTheBalance) {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  test::add_sphere(m.spheres, m.dem, 1, kR, {0.05, 0.05, kR + 2e-3}, {0.0, 0.0, -0.5});
  const int32_t mat = m.fem.add_material(test::rigid(1, 500.0, 1e9, 0.3));
  const int32_t part = m.fem.add_part(test::part(1, mat, fem::Formulation::BelytschkoTsay));
  test::add_plate(m.fem, part, 0.1, 0.1, 2, 2, 1e-3, 101);
  coupling::CouplingDefinition def;
  def.spheres = m.spheres.id;
  def.surface_parts = {part};
  m.couplings.push_back(def);
  World w(std::move(m));
  BalanceWatch watch;
  for (int k = 0; k < 20000; ++k) {
    ASSERT_EQ(w.step(true), Status::Ok);
    watch.look(w);
  }
  const EnergyBalance b = w.energy_balance();
  const double fe_kinetic = w.fem()->energies().kinetic;
  EXPECT_GT(fe_kinetic, 0.1 * b.initial);       // the plate took part of it
  EXPECT_GT(w.dem().particles().v[0].z, -0.5);  // slowed by what the plate took
  std::printf("rigid plate: FE kinetic %.3g of the initial, |dissipated| <= %.3g\n", fe_kinetic / b.initial,
              watch.worst());
  EXPECT_LT(watch.worst(), 1e-2);
}

// A host plate pushed up at V into a sphere at rest, no gravity: the host
// does the work; the sphere leaves at 2 V (an elastic bounce off a wall
// that a host moves: infinitely heavy).
TEST(EnergyBalance, AHostSurfaceDoesTheWorkOfItsContacts) {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  test::add_sphere(m.spheres, m.dem, 1, kR, {0.0, 0.0, kR + 1e-4});
  const HostSurfaceSpec plate = test::host_plate();
  m.hosts = {plate};
  World w(std::move(m));
  const double V = 0.2, dt = w.dt();
  BalanceWatch watch;
  // Zero velocities, on purpose: the host's work is that of its motion.
  const std::vector<double> v(3 * plate.x0.size(), 0.0);
  for (int k = 1; k <= 100; ++k) {
    std::vector<double> x;
    for (const Vec3& p : plate.x0) x.insert(x.end(), {p.x, p.y, p.z + V * dt * k});
    ASSERT_EQ(w.set_host_target(0, x.data(), v.data()), Status::Ok);
    w.begin_host_interval(dt);
    ASSERT_EQ(w.step(true), Status::Ok);
    watch.look(w);
  }
  ASSERT_EQ(w.surface_contacts(), 0);  // it left
  const double vz = w.dem().particles().v[0].z;
  EXPECT_NEAR(vz / (2.0 * V), 1.0, 0.01);
  const EnergyBalance b = w.energy_balance();
  EXPECT_NEAR(b.external / (0.5 * mass() * 4.0 * V * V), 1.0, 0.02);
  std::printf("host surface: external work %.6e, 1/2 m (2V)^2 %.6e; |dissipated| <= %.3g\n", b.external,
              0.5 * mass() * 4.0 * V * V, watch.worst());
  EXPECT_LT(watch.worst(), 1e-2);
}

// A sphere set down on a belt moving at V: friction mu m g acts over the
// slip time V / (3.5 mu g) at the belt's speed, the belt's work m V^2 / 3.5;
// the sphere rolls on at 2/7 V with m V^2 / 7, the rest went into the
// sliding.
TEST(EnergyBalance, ABeltDoesTheWorkOfTheFrictionAtItsSpeed) {
  const double V = 0.5, mu = 0.3, r = 5e-3;
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  m.loading = test::gravity(kG);
  test::add_sphere(m.spheres, m.dem, 1000, r, {0.0, 0.0, r + test::kPlateHalfThickness});
  m.fem = test::fixed_rigid_plate(2.0, 4);
  m.loading.curves.push_back(test::curve(1, {0.0, 10.0}, {V, V}));
  coupling::CouplingDefinition def;
  def.spheres = m.spheres.id;
  def.surface_parts = {0};
  def.frics = mu;
  def.damp = 0.3;
  def.lcvx = 0;
  m.couplings.push_back(def);
  m.time.dtinit = 5e-6;
  World w(std::move(m));
  const double t_slip = V / (3.5 * mu * kG);
  while (w.time() < 2.0 * t_slip) ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
  ASSERT_EQ(w.step(true), Status::Ok);
  const double ms = test::sphere_mass(r, kRho);
  // It rolls at 2/7 V spinning at 5/7 V / r: 1/2 m V^2 (4 + 2/5 25) / 49 = m V^2 / 7.
  const double belt = w.couplings()[0].belt_work(), sliding = ms * V * V / 3.5 - ms * V * V / 7.0;
  const EnergyBalance b = w.energy_balance();
  std::printf("belt: work %.6e, m V^2 / 3.5 %.6e (%.3f %%); dissipated %.6e, sliding %.6e (%.3f %%)\n", belt,
              ms * V * V / 3.5, 100.0 * (belt / (ms * V * V / 3.5) - 1.0), b.dissipated(), sliding,
              100.0 * (b.dissipated() / sliding - 1.0));
  EXPECT_NEAR(belt / (ms * V * V / 3.5), 1.0, 0.02);
  EXPECT_NEAR(b.dissipated() / sliding, 1.0, 0.03);
}

// A host that writes velocities between steps does the work of the kinetic
// energy they add: set a free sphere moving and spinning, then stop it.
TEST(EnergyBalance, VelocitiesAHostWritesCountAsItsWork) {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  m.dem.de.fric = 0.3;  // the spheres turn
  test::add_sphere(m.spheres, m.dem, 1, kR, {0.0, 0.0, 0.0});
  World w(std::move(m));
  ASSERT_EQ(w.step(true), Status::Ok);
  w.dem().set_velocity(0, {1.0, 0.0, 0.0});
  w.dem().set_angular_velocity(0, {0.0, 0.0, 10.0});
  const double ke = 0.5 * mass() * 1.0 + 0.5 * 0.4 * mass() * kR * kR * 100.0;
  for (int k = 0; k < 10; ++k) ASSERT_EQ(w.step(true), Status::Ok);
  EXPECT_NEAR(w.energy_balance().external, ke, 1e-12 * ke);
  EXPECT_NEAR(w.energy_balance().dissipated(), 0.0, 1e-12 * ke);
  w.dem().set_velocity(0, {});
  w.dem().set_angular_velocity(0, {});
  EXPECT_NEAR(w.energy_balance().external, 0.0, 1e-12 * ke);
}

// A free shell plate with a small velocity, run at three times its stable
// step: the energy grows from nowhere until the guard stops it, before any
// number overflows.
TEST(EnergyGuard, AStepAboveTheStableOneStopsTheRunNamingTheCause) {
  WorldModel m;
  const int32_t mat = m.fem.add_material(test::elastic(1, 1000.0, 1e6, 0.3));
  const int32_t part = m.fem.add_part(test::part(1, mat, fem::Formulation::BelytschkoTsay));
  test::add_plate(m.fem, part, 1.0, 1.0, 4, 4, 0.01);
  for (size_t i = 0; i < m.fem.nodes(); ++i) m.fem.v0[i].z = 1e-3 * (static_cast<double>(i % 3) - 1.0);
  fem::Structure probe(m.fem, {}, 0.9);
  m.time.dtinit = 3.0 * probe.stable_time_step();
  m.time.end_time = 1e3;
  World w(std::move(m));
  Status s = Status::Ok;
  int64_t k = 0;
  for (; k < 100000 && s == Status::Ok; ++k) s = w.step(true);
  ASSERT_EQ(s, Status::NonFiniteState);
  std::printf("guard: %s\n", w.last_error().c_str());
  EXPECT_TRUE(contains(w.last_error(), "energy from nowhere")) << w.last_error();
  EXPECT_TRUE(contains(w.last_error(), "FE node")) << w.last_error();
  EXPECT_TRUE(contains(w.last_error(), "DTINIT")) << w.last_error();
  EXPECT_TRUE(w.dem().state_finite());
}

// Two spheres at rest overlapping by 4e-5, no gravity.
WorldModel touching_pair() {
  WorldModel m;
  m.dem = test::one_material(kRho, kE, 0.25);
  test::add_sphere(m.spheres, m.dem, 1, kR, {-kR + 2e-5, 0.0, 0.0});
  test::add_sphere(m.spheres, m.dem, 2, kR, {kR - 2e-5, 0.0, 0.0});
  return m;
}

// Two touching spheres at rest, no gravity, run at 40 times the automatic
// step (about 11 / omega): the first (half) kick flings them apart with
// about 4 times the spring's energy. No overlap gets deep and nothing
// overflows: the energy test is what stops it, at its first look.
TEST(EnergyGuard, SpheresFlungApartByATooLongStepStopTheRun) {
  WorldModel m = touching_pair();
  const double dt = World(m).dt();
  m.time.dtinit = 40.0 * dt;
  World w(std::move(m));
  Status s = Status::Ok;
  int64_t k = 0;
  for (; k < 2000 && s == Status::Ok; ++k) s = w.step();  // no output asked: the guard looks anyway
  ASSERT_EQ(s, Status::NonFiniteState);
  EXPECT_EQ(k, kEnergyCheckSteps);
  EXPECT_TRUE(contains(w.last_error(), "energy from nowhere")) << w.last_error();
  EXPECT_TRUE(contains(w.last_error(), "node 1 (part 1)") || contains(w.last_error(), "node 2 (part 1)"))
      << w.last_error();
  EXPECT_TRUE(w.dem().state_finite());
}

// The same spheres at the automatic step run to the end: no false alarm
// while the spring pushes them apart.
TEST(EnergyGuard, TheSameSpheresAtTheStableStepRunOn) {
  World w(touching_pair());
  for (int k = 0; k < 3000; ++k) ASSERT_EQ(w.step(true), Status::Ok) << w.last_error();
  const EnergyBalance b = w.energy_balance();
  EXPECT_NEAR(b.kinetic / b.initial, 1.0, 1e-2);  // the spring's energy, now the spheres'
}

}  // namespace
}  // namespace demfem::world
