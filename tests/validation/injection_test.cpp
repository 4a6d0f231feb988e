// Particle sources and sinks in a running simulation: the injected mass
// against RMASS (within 2 %), no overlap at insertion (within 0.1 % of a
// radius), stable unique ids, the active region deleting and counting what
// leaves it, and a reproducible random stream.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "support/coupled_run.hpp"

namespace demfem {
namespace {

constexpr double kRho = 2500.0, kG = 9.81, kRate = 0.05;

// A source 0.5 m up, spheres of 1-2 mm falling out of an active region
// that ends 0.3 m below it.
// Gravity on every run below; the end time as the decks give it.
const Loading kGravity = test::gravity(kG);
TimeControl end_time() {
  TimeControl t;
  t.end_time = 1.0;
  return t;
}

Model source_model(uint64_t seed = 3) {
  Model m = test::one_material(kRho, 1e7, 0.3);
  m.de.ndamp = 0.3;
  Injection in;
  in.part = 0;
  in.centre = {0.0, 0.0, 0.5};
  in.length_x = in.length_y = 0.05;
  in.mass_rate = kRate;
  in.r_min = 1e-3;
  in.r_max = 2e-3;
  in.velocity = {0.0, 0.0, -0.5};
  in.seed = seed;
  m.injections.push_back(in);
  m.active_region = {true, {-0.1, -0.1, 0.2}, {0.1, 0.1, 0.6}};
  return m;
}

TEST(Injection, MassMatchesTheRateWithoutOverlapAtInsertion) {
  Simulation sim(source_model(), Particles{}, kGravity, end_time());
  int64_t next_new = 1;  // ids at or above it are new since the last check
  double worst_overlap = 0.0;
  int64_t checked = 0;
  double last_check = 0.0, worst_rate = 0.0;
  while (sim.time() < 0.5) {
    ASSERT_EQ(sim.step(), Status::Ok) << sim.last_error();
    const Particles& p = sim.particles();
    // The new spheres sit where they were placed: compare with every other.
    for (size_t i = 0; i < p.size(); ++i) {
      if (p.id[i] < next_new) continue;
      ++checked;
      for (size_t j = 0; j < p.size(); ++j)
        if (j != i) {
          const double overlap = p.radius[i] + p.radius[j] - norm(p.x[i] - p.x[j]);
          worst_overlap = std::max(worst_overlap, overlap / std::min(p.radius[i], p.radius[j]));
        }
    }
    for (int64_t id : p.id) next_new = std::max(next_new, id + 1);
    // Over every window [0, t] from 0.2 s (about 100 events) on, within 2 %
    // of RMASS t.
    if (sim.time() >= 0.2 && sim.time() - last_check > 0.01) {
      last_check = sim.time();
      worst_rate = std::max(worst_rate, std::abs(sim.injected_mass() / (kRate * sim.time()) - 1.0));
      EXPECT_NEAR(sim.injected_mass(), kRate * sim.time(), 0.02 * kRate * sim.time()) << "t = " << sim.time();
    }
  }
  EXPECT_NEAR(sim.injected_mass(), kRate * sim.time(), 0.01 * kRate * sim.time());
  std::printf(
      "injection: %lld spheres in 0.5 s, mass off RMASS t by %.2f %% at the end, %.2f %% at worst over "
      "[0, t >= 0.2 s]; worst overlap at insertion %.1e of a radius; %lld placements deferred\n",
      static_cast<long long>(sim.injected()), 100.0 * (sim.injected_mass() / (kRate * sim.time()) - 1.0),
      100.0 * worst_rate, worst_overlap, static_cast<long long>(sim.injectors()[0].failed_placements()));
  EXPECT_EQ(checked, sim.injected());
  EXPECT_GT(sim.injected(), 500);
  EXPECT_LE(worst_overlap, 1e-3) << "an injected sphere overlapped another at insertion";
  // Spheres fell out of the region: deleted, counted and weighed.
  EXPECT_GT(sim.removed(), 100);
  double present = 0.0;
  for (size_t i = 0; i < sim.size(); ++i) present += sim.particles().mass(i);
  EXPECT_NEAR(present + sim.removed_mass(), sim.injected_mass(), 1e-12 * sim.injected_mass());
  EXPECT_EQ(static_cast<int64_t>(sim.size()) + sim.removed(), sim.injected());
}

TEST(Injection, NewSpheresJoinTheListsWithoutRebuildsAndEveryContactIsListed) {
  // The source's spheres pile up on a floor 0.2 m under it; each event's
  // spheres join the list as it stands (neighbour_insert.cpp) unless the
  // step rebuilds anyway, and every tenth step each touching pair is in the
  // list (against every pair of the spheres, O(n^2)).
  Model m = source_model();
  m.walls.push_back({{0, 0, 0.3}, {0, 0, 1}, 0.0, {}});
  Simulation sim(m, Particles{}, kGravity, end_time());
  int64_t events = 0, checked_pairs = 0;
  size_t last_n = 0;
  while (sim.time() < 0.4) {
    ASSERT_EQ(sim.step(), Status::Ok) << sim.last_error();
    const Particles& p = sim.particles();
    events += p.size() > last_n;
    last_n = p.size();
    if (sim.steps() % 10 != 0) continue;
    const NeighbourList& nl = sim.neighbours();
    std::vector<std::pair<int64_t, int64_t>> listed;
    for (size_t i = 0; i < p.size(); ++i)
      for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
        listed.emplace_back(std::min(p.id[i], p.id[nl.partner[k]]), std::max(p.id[i], p.id[nl.partner[k]]));
    std::sort(listed.begin(), listed.end());
    for (size_t i = 0; i < p.size(); ++i)
      for (size_t j = i + 1; j < p.size(); ++j)
        if (norm(p.x[i] - p.x[j]) < p.radius[i] + p.radius[j]) {
          ++checked_pairs;
          ASSERT_TRUE(
              std::binary_search(listed.begin(), listed.end(),
                                 std::make_pair(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]))))
              << "spheres " << p.id[i] << " and " << p.id[j] << " touch unlisted at step " << sim.steps();
        }
  }
  const NeighbourList& nl = sim.neighbours();
  std::printf(
      "injection into the lists: %lld events, %lld insertions, %lld builds, %lld touching pairs checked\n",
      static_cast<long long>(events), static_cast<long long>(nl.insertions),
      static_cast<long long>(nl.builds), static_cast<long long>(checked_pairs));
  EXPECT_GT(events, 100);
  EXPECT_GT(checked_pairs, 1000);
  // An event on a step whose motion rebuilds anyway goes with the build
  // (the falling stream rebuilds every few steps here); the others join.
  EXPECT_GT(nl.insertions, events / 2);
}

TEST(Injection, IdsAreUniqueStableAndAboveTheDecksNodes) {
  Model m = source_model();
  m.first_injected_id = 1000;
  Particles p;
  test::add_sphere(p, m, 7, 2e-3, {0.05, 0.05, 0.3});  // resting out of the stream's way
  m.walls.push_back({{0, 0, 0.298}, {0, 0, 1}, 0.0, {7}});
  Simulation sim(m, p, kGravity, end_time());
  std::vector<int64_t> seen;
  while (sim.time() < 0.1) ASSERT_EQ(sim.step(), Status::Ok);
  std::vector<int64_t> ids = sim.particles().id;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
  ASSERT_EQ(ids.front(), 7);
  EXPECT_GE(ids[1], 1000);
  EXPECT_EQ(ids.back(), 1000 + sim.injected() - 1 + 0);  // none left yet: numbered in order
}

TEST(ActiveRegion, SpheresLeavingAreDeletedAndWeighed) {
  Model m = test::one_material(kRho, 1e7, 0.3);
  m.active_region = {true, {-1, -1, 0.0}, {1, 1, 1}};
  Particles p;
  double mass = 0.0;
  for (int k = 0; k < 10; ++k) {
    test::add_sphere(p, m, k + 1, 1e-3 * (1 + k % 3), {0.01 * k, 0.0, 0.05 + 0.01 * k});
    mass += p.mass(p.size() - 1);
  }
  test::add_sphere(p, m, 99, 1e-3, {0.5, 0.5, 0.5});  // held by a wall inside the region
  m.walls.push_back({{0, 0, 0.499}, {0, 0, 1}, 0.0, {99}});
  Simulation sim(m, p, kGravity, end_time());
  // All ten are below z = 0 after sqrt(2 * 0.15 / g) = 0.175 s.
  while (sim.time() < 0.25) ASSERT_EQ(sim.step(), Status::Ok);
  EXPECT_EQ(sim.removed(), 10);
  EXPECT_NEAR(sim.removed_mass(), mass, 1e-12 * mass);
  ASSERT_EQ(sim.size(), 1u);
  EXPECT_EQ(sim.particles().id[0], 99);
}

TEST(Injection, TheSameSeedGivesTheSameBitsAnotherSeedOthers) {
  auto run = [](uint64_t seed) {
    Simulation sim(source_model(seed), Particles{}, kGravity, end_time());
    for (int k = 0; k < 2000; ++k) EXPECT_EQ(sim.step(), Status::Ok);
    std::vector<std::pair<int64_t, Vec3>> state;
    for (size_t i = 0; i < sim.size(); ++i) state.emplace_back(sim.particles().id[i], sim.particles().x[i]);
    std::sort(state.begin(), state.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return state;
  };
  const auto a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 50u);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])), 0);
  bool differs = a.size() != c.size();
  for (size_t k = 0; k < std::min(a.size(), c.size()) && !differs; ++k)
    differs = a[k].second.x != c[k].second.x;
  EXPECT_TRUE(differs);
}

TEST(Injection, SpheresInjectedIntoACoupledPartAreCoupled) {
  // A coupling by part couples what the source puts into that part: the
  // spheres land on a fixed FE plate, none passes through, and the plate
  // carries their weight once they have settled.
  Model m = source_model();
  m.injections[0].centre.z = 0.01;
  m.injections[0].velocity = {};
  m.injections[0].mass_rate = 0.01;
  m.injections[0].t_end = 0.1;
  m.injections[0].length_x = m.injections[0].length_y = 0.02;
  m.active_region.active = false;
  m.de.ndamp = 0.5;
  coupling::CouplingDefinition def;
  def.sphere_parts = {0};
  def.damp = 0.5;
  def.frics = 0.5;
  test::CoupledRun run(m, Particles{}, test::fixed_rigid_plate(0.3, 6), def, 0.0,
                       coupling::BroadPhaseKind::FclTree, kGravity, {}, end_time());
  while (run.dem->time() < 0.6) ASSERT_EQ(run.step(), Status::Ok) << run.dem->last_error();
  const Simulation& sim = *run.dem;
  ASSERT_GT(sim.injected(), 20);
  EXPECT_EQ(static_cast<int64_t>(sim.size()), sim.injected());
  // A sphere may bounce off the plate's edge (x, y beyond 0.15 m); none
  // goes through it.
  double weight = 0.0;
  int64_t on_plate = 0;
  for (size_t i = 0; i < sim.size(); ++i) {
    const Vec3& x = sim.particles().x[i];
    const bool over = std::abs(x.x) < 0.15 && std::abs(x.y) < 0.15;
    if (over) {
      EXPECT_GT(x.z - sim.particles().radius[i], 0.0) << "node " << sim.particles().id[i];
    }
    if (over && x.z > 0.0) {
      weight += sim.particles().mass(i) * kG;
      ++on_plate;
    }
  }
  EXPECT_GT(on_plate, 20);
  EXPECT_GT(run.coupling->contacts(), 0);
  EXPECT_NEAR(-run.surface_force().z, weight, 0.02 * weight);
}

}  // namespace
}  // namespace demfem
