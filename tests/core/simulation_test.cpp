// Checks core/src/simulation.cpp: input validation, blow-up detection,
// removal at the domain boundary, periodic wrap, and the integrator.
#include "demfem/core/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/builders.hpp"

namespace demfem {
namespace {

constexpr double kR = 1e-3;

Model base_model() { return test::one_material(2500.0, 1e7, 0.3); }

// Runs the constructor and returns the message of the Error it throws.
std::string construction_error(const Model& m, const Particles& p, Status expected = Status::InvalidInput) {
  try {
    Simulation sim(m, p);
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the constructor did not throw";
  return {};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Index of node `id`, or size() when absent.
size_t index_of(const Simulation& sim, int64_t id) {
  const auto& ids = sim.particles().id;
  return static_cast<size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
}

// v(t) of node `id` (particles().v holds the leapfrog half-step values).
Vec3 velocity(const Simulation& sim, int64_t id) {
  std::vector<Vec3> v, w;
  sim.synchronous_velocities(v, w);
  return v.at(index_of(sim, id));
}

TEST(SimulationValidation, NegativeRadius) {
  const Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  p.add(4242, 0, -kR, 1e-5, 1e-12, {0.01, 0, 0});
  const std::string msg = construction_error(m, p);
  EXPECT_TRUE(contains(msg, "node 4242")) << msg;
  EXPECT_TRUE(contains(msg, "radius")) << msg;
}

TEST(SimulationValidation, WaveSpeedNoSolidHasIsWarnedNamingTheMaterial) {
  Model m = base_model();
  m.materials[0].youngs = 1e-90;  // legal, but a step longer than any run
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  const Simulation sim(m, p);
  ASSERT_EQ(sim.warnings().size(), 1u);
  EXPECT_TRUE(contains(sim.warnings()[0], "material " + std::to_string(m.materials[0].id)))
      << sim.warnings()[0];
  EXPECT_TRUE(contains(sim.warnings()[0], "wave speed")) << sim.warnings()[0];
  // and a real one is not
  const Simulation ok(base_model(), p);
  EXPECT_TRUE(ok.warnings().empty());
}

TEST(SimulationValidation, NanPosition) {
  const Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 4343, kR, {0.01, std::numeric_limits<double>::quiet_NaN(), 0});
  const std::string msg = construction_error(m, p);
  EXPECT_TRUE(contains(msg, "node 4343")) << msg;
}

TEST(SimulationValidation, InfiniteVelocity) {
  const Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 4344, kR, {0, 0, 0}, {std::numeric_limits<double>::infinity(), 0, 0});
  EXPECT_TRUE(contains(construction_error(m, p), "node 4344"));
}

TEST(SimulationValidation, SphereBehindWall) {
  Model m = base_model();
  PlanarWall w;
  w.point = {0, 0, 0};
  w.normal = {0, 0, 1};
  m.walls.push_back(w);
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 2 * kR});
  test::add_sphere(p, m, 4444, kR, {0.01, 0, -0.5 * kR});
  const std::string msg = construction_error(m, p);
  EXPECT_TRUE(contains(msg, "node 4444")) << msg;
  EXPECT_TRUE(contains(msg, "RIGIDWALL_PLANAR 1")) << msg;
  // a wall restricted to other nodes does not care
  m.walls[0].nodes = {1};
  EXPECT_NO_THROW(Simulation(m, p));
}

TEST(SimulationValidation, DuplicateId) {
  const Model m = base_model();
  Particles p;
  test::add_sphere(p, m, 4545, kR, {0, 0, 0});
  test::add_sphere(p, m, 7, kR, {0.01, 0, 0});
  test::add_sphere(p, m, 4545, kR, {0.02, 0, 0});
  const std::string msg = construction_error(m, p);
  EXPECT_TRUE(contains(msg, "node 4545")) << msg;
}

TEST(SimulationValidation, OutsideBoundedDomain) {
  Model m = base_model();
  m.domain.bounded = true;
  m.domain.lo = {0, 0, 0};
  m.domain.hi = {0.1, 0.1, 0.1};
  Particles p;
  test::add_sphere(p, m, 1, kR, {0.05, 0.05, 0.05});
  test::add_sphere(p, m, 4646, kR, {0.05, 0.15, 0.05});
  EXPECT_TRUE(contains(construction_error(m, p), "node 4646"));
}

TEST(SimulationValidation, BadMaterialAndControls) {
  Particles p;
  Model m = base_model();
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  m.materials[0].poisson = 0.5;
  EXPECT_TRUE(contains(construction_error(m, p), "material 1"));
  m = base_model();
  m.de.ndamp = 1.5;
  EXPECT_TRUE(contains(construction_error(m, p), "NDAMP"));
  m = base_model();
  m.de.law = NormalLaw::Hertz;
  m.de.cor = 0.0;
  EXPECT_TRUE(contains(construction_error(m, p), "COR"));
}

TEST(SimulationValidation, TooSmallPeriodicBox) {
  Model m = base_model();
  m.domain.bounded = true;
  m.domain.lo = {0, 0, 0};
  m.domain.hi = {5 * kR, 0.1, 0.1};  // < 3 * 2.2 r
  m.domain.periodic = {true, false, false};
  Particles p;
  test::add_sphere(p, m, 1, kR, {2 * kR, 0.05, 0.05});
  construction_error(m, p, Status::TooSmallPeriodicBox);
}

// A sphere on a floor under a ceiling with a time step 100 times too large:
// the amplitude grows until the state is not finite.
TEST(SimulationBlowUp, HugeDtReturnsNonFiniteStateNamingTheNode) {
  Model m = base_model();
  TimeControl time;
  time.dtinit = 1e-2;
  PlanarWall floor, ceiling;
  floor.point = {0, 0, 0};
  floor.normal = {0, 0, 1};
  ceiling.point = {0, 0, 4 * kR};
  ceiling.normal = {0, 0, -1};
  m.walls = {floor, ceiling};
  Particles p;
  test::add_sphere(p, m, 77, kR, {0, 0, 0.9 * kR});
  Simulation sim(m, p, {}, time);
  Status st = Status::Ok;
  int k = 0;
  for (; k < 5000 && st == Status::Ok; ++k) st = sim.step();
  EXPECT_EQ(st, Status::NonFiniteState) << "after " << k << " steps";
  EXPECT_TRUE(contains(sim.last_error(), "node 77")) << sim.last_error();
  EXPECT_FALSE(sim.locked());
}

// The same with a box of walls holding several spheres, so that the lists
// are rebuilt for spheres far apart before the state overflows. Fails at
// present: at step 3 NeighbourList::build (core/src/neighbour_list.cpp)
// throws std::length_error (its cell count overflows, see
// NeighbourList.FarAwaySphereInOpenDomain) and step() lets it escape.
TEST(SimulationBlowUp, HugeDtWithManySpheresNeverCrashes) {
  Model m = base_model();
  TimeControl time;
  time.dtinit = 1e-2;
  const double box = 10 * kR;
  for (int a = 0; a < 3; ++a) {
    PlanarWall lo, hi;
    lo.normal[a] = 1.0;
    hi.point[a] = box;
    hi.normal[a] = -1.0;
    m.walls.push_back(lo);
    m.walls.push_back(hi);
  }
  Particles p;
  int64_t id = 500;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c)
        test::add_sphere(p, m, id++, kR,
                         {0.9 * kR + 4.2 * kR * a, 3 * kR + 4 * kR * b, 3 * kR + 4.1 * kR * c},
                         {0.1 * a, -0.1 * b, 0.05});
  Simulation sim(m, p, {}, time);
  Status st = Status::Ok;
  for (int k = 0; k < 5000 && st == Status::Ok; ++k) st = sim.step();
  EXPECT_EQ(st, Status::NonFiniteState);
  EXPECT_TRUE(contains(sim.last_error(), "node 5")) << sim.last_error();
}

TEST(SimulationDomain, SpheresLeavingAreRemovedAndCounted) {
  Model m = base_model();
  m.domain.bounded = true;
  m.domain.lo = {0, 0, 0};
  m.domain.hi = {0.1, 0.1, 0.1};
  TimeControl time;
  time.dtinit = 1e-4;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0.05, 0.05, 0.05}, {1, 0, 0});
  test::add_sphere(p, m, 2, kR, {0.02, 0.05, 0.05}, {0, -1, 0});
  test::add_sphere(p, m, 3, kR, {0.05, 0.02, 0.05}, {0, 0, 2});
  test::add_sphere(p, m, 4, kR, {0.08, 0.08, 0.08});
  test::add_sphere(p, m, 5, kR, {0.02, 0.08, 0.02}, {0.1, 0, 0});
  Simulation sim(m, p, {}, time);
  EXPECT_EQ(sim.removed(), 0);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(sim.step(), Status::Ok);  // t = 0.02: none left yet
  EXPECT_EQ(sim.removed(), 0);
  EXPECT_EQ(sim.particles().size(), 5u);
  for (int k = 0; k < 800; ++k) ASSERT_EQ(sim.step(), Status::Ok);  // t = 0.1
  EXPECT_EQ(sim.removed(), 3);
  ASSERT_EQ(sim.particles().size(), 2u);
  std::vector<int64_t> ids = sim.particles().id;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int64_t>{4, 5}));
  for (const Vec3& x : sim.particles().x)
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(x[a], 0.0);
      EXPECT_LE(x[a], 0.1);
    }
  // the one moving slowly is where it should be: 0.02 + 0.1 * 0.1
  EXPECT_NEAR(sim.particles().x.at(index_of(sim, 5)).x, 0.03, 1e-9);
}

TEST(SimulationDomain, PeriodicWrap) {
  Model m = base_model();
  const double L = 0.02;
  m.domain.bounded = true;
  m.domain.lo = {0, 0, 0};
  m.domain.hi = {L, L, L};
  m.domain.periodic = {true, false, false};
  TimeControl time;
  time.dtinit = 1e-5;
  Particles p;
  test::add_sphere(p, m, 1, kR, {L - 0.5e-3, 0.01, 0.01}, {1, 0, 0});
  Simulation sim(m, p, {}, time);
  for (int k = 0; k < 500; ++k) ASSERT_EQ(sim.step(), Status::Ok);
  // unwrapped: L - 0.5e-3 + 1 * 500 * 1e-5 = L + 4.5e-3; wrapped 4.5e-3, up to the
  // half skin (0.1 r) it may have moved since the last rebuild
  const double x = sim.particles().x[0].x;
  EXPECT_EQ(sim.removed(), 0);
  EXPECT_GE(x, 0.0);
  EXPECT_LT(x, L);
  EXPECT_NEAR(x, 4.5e-3, 1e-9);
  EXPECT_NEAR(sim.time(), 5e-3, 1e-15);
  EXPECT_EQ(sim.steps(), 500);
}

TEST(SimulationDomain, ContactThroughPeriodicBoundaryRepels) {
  Model m = base_model();
  const double L = 0.02;
  m.domain.bounded = true;
  m.domain.lo = {0, 0, 0};
  m.domain.hi = {L, L, L};
  m.domain.periodic = {true, true, true};
  Particles p;
  test::add_sphere(p, m, 1, kR, {0.95e-3, 0.01, 0.01});
  test::add_sphere(p, m, 2, kR, {L - 1.0e-3, 0.01, 0.01});  // 1.95e-3 apart through x = 0
  Simulation sim(m, p);
  EXPECT_EQ(sim.contacts(), 1);
  ASSERT_EQ(sim.step(), Status::Ok);
  EXPECT_GT(velocity(sim, 1).x, 0.0);
  EXPECT_LT(velocity(sim, 2).x, 0.0);
}

TEST(SimulationIntegrator, FreeFallIsExactForConstantAcceleration) {
  Model m = base_model();
  Loading loading;
  loading.body_loads.push_back({2, -1, 9.81});  // positive SF pulls toward -z
  TimeControl time;
  time.dtinit = 1e-4;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 1.0}, {0.5, 0, 0});
  Simulation sim(m, p, loading, time);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(sim.step(), Status::Ok);
  const double t = 0.1;
  EXPECT_NEAR(sim.time(), t, 1e-12);
  EXPECT_NEAR(velocity(sim, 1).z, -9.81 * t, 1e-10);
  EXPECT_NEAR(velocity(sim, 1).x, 0.5, 1e-12);
  EXPECT_NEAR(sim.particles().x[0].z, 1.0 - 0.5 * 9.81 * t * t, 1e-10);
  EXPECT_NEAR(sim.particles().x[0].x, 0.05, 1e-12);
  EXPECT_NEAR(sim.energies().kinetic, 0.5 * sim.particles().mass(0) * (0.25 + 9.81 * 9.81 * t * t), 1e-12);
}

TEST(SimulationIntegrator, BodyLoadFollowsItsCurve) {
  Model m = base_model();
  Curve c;
  c.id = 3;
  c.abscissa = {0.0, 1.0};
  c.ordinate = {0.0, 2.0};  // acceleration 2 t along -x
  Loading loading;
  loading.curves.push_back(c);
  loading.body_loads.push_back({0, 0, 1.0});
  EXPECT_DOUBLE_EQ(loading.body_acceleration(0.25).x, -0.5);
  EXPECT_EQ(loading.body_acceleration(0.25).z, 0.0);
  TimeControl time;
  time.dtinit = 1e-3;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  Simulation sim(m, p, loading, time);
  for (int k = 0; k < 500; ++k) ASSERT_EQ(sim.step(), Status::Ok);
  // v = -integral of 2 t = -t^2 = -0.25 at t = 0.5 (trapezoidal: exact for linear)
  EXPECT_NEAR(velocity(sim, 1).x, -0.25, 1e-9);
}

TEST(SimulationIntegrator, CollisionConservesMomenta) {
  // oblique, spinning, frictional Hertz collision
  Model m = base_model();
  m.de.law = NormalLaw::Hertz;
  m.de.cor = 0.7;
  m.de.fric = 0.4;
  m.de.fricr = 0.05;
  m.de.frict = 0.1;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {0.2, 0.05, 0}, {0, 0, 30});
  test::add_sphere(p, m, 2, 1.5 * kR, {2.7e-3, 0.8e-3, 0.1e-3}, {-0.1, 0, 0.02}, {10, 0, 0});
  Simulation sim(m, p);
  const Vec3 p0 = sim.linear_momentum(), l0 = sim.angular_momentum();
  int touching = 0;
  for (int k = 0; k < 4000 && sim.time() < 0.01; ++k) {
    ASSERT_EQ(sim.step(), Status::Ok);
    touching += sim.contacts() > 0;
  }
  ASSERT_GT(touching, 10);
  EXPECT_EQ(sim.contacts(), 0);
  const Vec3 p1 = sim.linear_momentum(), l1 = sim.angular_momentum();
  const double pscale = norm(p0), lscale = norm(l0);
  EXPECT_LT(norm(p1 - p0), 1e-12 * pscale);
  EXPECT_LT(norm(l1 - l0), 1e-9 * lscale);
  // and the collision changed the motion
  EXPECT_GT(norm(velocity(sim, 1) - Vec3{0.2, 0.05, 0}), 0.05);
}

TEST(SimulationIntegrator, EnergiesAndCounters) {
  Model m = base_model();
  TimeControl time;
  time.dtinit = 1e-6;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {1, 2, 0}, {0, 0, 10});
  Simulation sim(m, p, {}, time);
  const double mass = test::sphere_mass(kR, 2500.0);
  const Energies e = sim.energies();
  EXPECT_NEAR(e.kinetic, 0.5 * mass * 5.0, 1e-18);
  EXPECT_NEAR(e.rotational, 0.5 * 0.4 * mass * kR * kR * 100.0, 1e-22);
  EXPECT_EQ(e.elastic, 0.0);
  EXPECT_EQ(sim.steps(), 0);
  EXPECT_EQ(sim.time(), 0.0);
  ASSERT_EQ(sim.step(), Status::Ok);
  EXPECT_EQ(sim.steps(), 1);
  EXPECT_DOUBLE_EQ(sim.time(), 1e-6);
  EXPECT_FALSE(sim.locked());
}

}  // namespace
}  // namespace demfem

namespace demfem {
namespace {

// A small random gas with friction in a periodic box.
Simulation frictional_gas(uint64_t seed) {
  Model m = test::one_material(2500.0, 1e7, 0.3);
  m.de.law = NormalLaw::Hertz;
  m.de.cor = 0.5;
  m.de.fric = 0.5;
  m.domain.bounded = true;
  m.domain.lo = {0, 0, 0};
  m.domain.hi = {0.02, 0.02, 0.02};
  m.domain.periodic = {true, true, true};
  Particles p;
  uint64_t state = seed;
  auto uniform = [&] {  // splitmix64: the same numbers on every platform
    state += 0x9e3779b97f4a7c15ULL;
    uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  int64_t id = 1;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k)
        test::add_sphere(p, m, id++, 1e-3, {(i + 0.5) * 2.5e-3, (j + 0.5) * 2.5e-3, (k + 0.5) * 2.5e-3},
                         {uniform() - 0.5, uniform() - 0.5, uniform() - 0.5});
  return Simulation(m, p);
}

// The brief's determinism rule: the same input on the same build gives the
// same bits in serial, through rebuilds and re-sorting.
TEST(SimulationDeterminism, SameInputSameBits) {
  Simulation a = frictional_gas(7), b = frictional_gas(7);
  for (int s = 0; s < 3000; ++s) {
    ASSERT_EQ(a.step(), Status::Ok);
    ASSERT_EQ(b.step(), Status::Ok);
  }
  ASSERT_GT(a.rebuilds(), 2);
  ASSERT_GT(a.contacts(), 0);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.particles().id[i], b.particles().id[i]);
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(a.particles().x[i][c], b.particles().x[i][c]) << "sphere " << i;
      ASSERT_EQ(a.particles().w[i][c], b.particles().w[i][c]) << "sphere " << i;
    }
  }
}

// LS-DYNA: FRIC = 0 is a central force system, 3 DOF per sphere (spins are
// left as they are); FRIC > 0 gives 6 DOF.
TEST(SimulationDegreesOfFreedom, FrictionlessSpheresKeepTheirSpin) {
  Model m = test::one_material(2500.0, 1e7, 0.3);
  m.de.ndamp = 0.2;
  Particles p;
  test::add_sphere(p, m, 1, 1e-3, {0, 0, 0}, {0.2, 0.05, 0}, {0, 0, 30.0});
  test::add_sphere(p, m, 2, 1e-3, {2.2e-3, 0, 0}, {-0.2, 0, 0}, {10.0, 0, 0});
  for (double fric : {0.0, 0.4}) {
    m.de.fric = fric;
    Simulation sim(m, p);
    int touched = 0;
    for (int s = 0; s < 4000; ++s) {
      ASSERT_EQ(sim.step(), Status::Ok);
      touched += sim.contacts() > 0;
    }
    ASSERT_GT(touched, 5);
    std::vector<Vec3> v, w;
    sim.synchronous_velocities(v, w);
    const size_t a = sim.particles().id[0] == 1 ? 0 : 1;
    if (fric == 0.0) {
      EXPECT_EQ(w[a].z, 30.0);
      EXPECT_EQ(w[1 - a].x, 10.0);
    } else {
      EXPECT_GT(std::fabs(w[a].z - 30.0), 1e-3);  // the glancing contact changed the spin
    }
  }
}

// One sphere flying at 10 m/s past a packing at rest (a sphere falling out
// of a hopper beside its bulk): with a skin of its own, four times the
// others', it asks for a rebuild a quarter as often as a shared skin would
// have it (one per half skin of its flight), and still finds its partners.
TEST(SimulationRebuilds, AFastSphereFarFromTheRestRebuildsByItsOwnSkin) {
  const Model m = base_model();
  Particles p;
  int64_t id = 1;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) test::add_sphere(p, m, id++, kR, {3.0 * kR * a, 3.0 * kR * b, 0.0});
  // flies along a row of the lattice, grazing each sphere of it (5 % of
  // the radius deep) on its way
  test::add_sphere(p, m, id, kR, {-0.01, 0.0, 1.95 * kR}, {10.0, 0.0, 0.0});
  Simulation sim(m, p, {}, test::fixed_step(1e-6));
  const int64_t before = sim.neighbours().builds;
  const int steps = 4000;  // 40 mm of flight, across the lattice
  int touching_steps = 0;
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(sim.step(), Status::Ok);
    touching_steps += sim.contacts() > 0;
  }
  // Each of the 8 grazes lasts 2 sqrt(4 - 1.95^2) r / v, some 90 steps: all
  // found.
  EXPECT_GT(touching_steps, 8 * 40);
  const double half_skin = 0.5 * sim.neighbours().skin;
  const double shared = 10.0 * 1e-6 * steps / half_skin;  // rebuilds with one skin for all
  const double builds = static_cast<double>(sim.neighbours().builds - before);
  EXPECT_LT(builds, 0.3 * shared);
  EXPECT_GT(builds, 0.2 * shared);
}

}  // namespace
}  // namespace demfem
