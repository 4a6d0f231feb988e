// Conservation laws of the whole engine (neighbour lists with rebuilds and re-sorting,
// periodic images, contact history, the integrator).
//
// 1. Energy: a dense elastic gas (343 spheres at solid fraction 0.2 in a periodic box,
//    random velocities, Hertz with COR = 1, no friction, no walls, no gravity) is a
//    conservative system: kinetic + rotational + elastic (Hertz: 2/5 kn d^2, from
//    Simulation::energies() on a step(true)) stays constant. Velocity Verlet is symplectic:
//    its energy error is bounded, O(dt^2) inside a contact and a small jump at the instants
//    where a contact opens or closes between steps, with no secular drift. Tolerance 0.1 %
//    of the total over 10^4 steps of the engine's own automatic time step (Hertz; thousands
//    of collisions happen in that time: each sphere collides ~30 times).
// 2. Momentum: with Coulomb friction (and rolling and twisting resistance) in an open
//    domain, every pair force acts equal and opposite, and the torques about the origin
//    cancel pairwise (the tangential force F at the contact point gives (x_i - x_j) x F
//    = |x_i - x_j| n x F, cancelled by the spin torques -(l_i + l_j) n x F with
//    l_i + l_j = |x_i - x_j|; rolling and twisting torques are equal and opposite).
//    Velocity Verlet then conserves P = sum m v and L = sum (m x x v + I w) exactly in exact
//    arithmetic (each half-kick adds h sum(x x F + t) = 0; the drift adds dt m v x v = 0),
//    so both are kept to round-off: tolerance 1e-12 relative to the initial magnitudes
//    (|P0|, |L0|, made non-small by a drift velocity and an offset of the cloud).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

// A small deterministic generator (splitmix64), the same numbers on every platform.
struct Random {
  uint64_t state;
  double uniform(double lo, double hi) {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

double total(const Energies& e) { return e.kinetic + e.rotational + e.elastic; }

// 343 spheres on a lattice at 20 % solids in a periodic box, random
// velocities in [-1, 1] m/s, no damping, no friction.
Simulation elastic_gas(NormalLaw law, uint64_t seed, double tssfac) {
  constexpr double r = 1.0e-3;
  constexpr int side = 7;
  const double n = side * side * side;
  const double box = std::cbrt(n * 4.0 / 3.0 * std::numbers::pi * r * r * r / 0.2);
  Model m = test::one_material(2500.0, 1.0e8, 0.3);
  m.de.law = law;
  m.de.cor = 1.0;
  m.de.ndamp = 0.0;
  m.de.fric = 0.0;
  TimeControl time;
  time.tssfac = tssfac;
  m.domain.bounded = true;
  m.domain.lo = {0.0, 0.0, 0.0};
  m.domain.hi = {box, box, box};
  m.domain.periodic = {true, true, true};
  Particles p;
  Random rng{seed};
  const double a = box / side;
  int64_t id = 1;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k) {
        const Vec3 x{(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a};
        const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        test::add_sphere(p, m, id++, r, x, v);
      }
  return Simulation(m, p, {}, time);
}

struct EnergyRun {
  double worst = 0.0;  // max |E - E0| / E0, sampled every 10 steps
  int64_t contact_steps = 0, max_contacts = 0;
};

EnergyRun run_and_track_energy(Simulation& sim, int steps) {
  EnergyRun run;
  const double e0 = total(sim.energies());
  for (int s = 1; s <= steps; ++s) {
    const bool measure = s % 10 == 0;
    EXPECT_EQ(sim.step(measure), Status::Ok) << sim.last_error();
    run.contact_steps += sim.contacts();
    run.max_contacts = std::max(run.max_contacts, sim.contacts());
    if (measure) run.worst = std::max(run.worst, std::fabs(total(sim.energies()) - e0) / e0);
  }
  return run;
}

TEST(EnergyConservation, ElasticHertzGasInPeriodicBox) {
  Simulation sim = elastic_gas(NormalLaw::Hertz, 12345, 0.9);
  const size_t n = sim.size();
  const EnergyRun run = run_and_track_energy(sim, 10000);
  std::printf(
      "gas: %zu spheres, dt %.3g s, %lld rebuilds, %.0f contact-steps (max %lld at once), "
      "max |E - E0| / E0 = %.3g\n",
      sim.size(), sim.dt(), static_cast<long long>(sim.rebuilds()), static_cast<double>(run.contact_steps),
      static_cast<long long>(run.max_contacts), run.worst);
  EXPECT_EQ(sim.size(), n);
  EXPECT_GT(run.contact_steps, 10000);  // a gas that collides, not a free flight
  EXPECT_LT(run.worst, 1e-3);
}

// The same with the linear law and NDAMP = 0 (LS-DYNA's default NORMK). Its contacts are
// long (soft springs: ~65 at once; 10^4 default steps span 0.16 s against 0.03 s for Hertz) and
// the errors of the contacts' openings and closings add up as a random walk that is second
// order in dt: max |E - E0| / E0 over 10^4 steps measured 1.0e-3, 2.8e-4, 6.7e-5 at
// TSSFAC = 0.9, 0.45, 0.225. So this one runs at TSSFAC = 0.45 (40 steps per contact).
TEST(EnergyConservation, ElasticLinearGasInPeriodicBox) {
  Simulation sim = elastic_gas(NormalLaw::Linear, 777, 0.45);
  const EnergyRun run = run_and_track_energy(sim, 10000);
  std::printf("linear gas: dt %.3g s, %.0f contact-steps, max |E - E0| / E0 = %.3g\n", sim.dt(),
              static_cast<double>(run.contact_steps), run.worst);
  EXPECT_GT(run.contact_steps, 10000);
  EXPECT_LT(run.worst, 1e-3);
}

// A converging cloud in open space with friction: many frictional collisions.
void check_momentum(bool rolling_and_twisting) {
  constexpr double r = 1.0e-3;
  Model m = test::one_material(2500.0, 1.0e8, 0.3);
  m.de.law = NormalLaw::Hertz;
  m.de.cor = 0.6;
  m.de.fric = 0.5;
  if (rolling_and_twisting) {
    m.de.fricr = 0.05;
    m.de.frict = 0.3;
  }
  Particles p;
  Random rng{2024};
  const Vec3 centre{0.03, -0.02, 0.01};  // off the origin: a large orbital L
  const Vec3 drift{0.4, -0.3, 0.2};
  constexpr int side = 6;  // 216 spheres
  const double a = 2.3 * r;
  int64_t id = 1;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k) {
        const Vec3 rel{(i - 2.5) * a, (j - 2.5) * a, (k - 2.5) * a};
        const Vec3 v =
            drift - 40.0 * rel + Vec3{rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)};
        const Vec3 w{rng.uniform(-300, 300), rng.uniform(-300, 300), rng.uniform(-300, 300)};
        test::add_sphere(p, m, id++, r, centre + rel, v, w);
      }
  Simulation sim(m, p);
  auto spin = [&]() {
    Vec3 s;
    for (size_t i = 0; i < sim.particles().size(); ++i)
      s += sim.particles().inertia(i) * sim.particles().w[i];
    return s;
  };
  const Vec3 p0 = sim.linear_momentum();
  const Vec3 l0 = sim.angular_momentum();
  const Vec3 spin0 = spin();
  double worst_p = 0.0, worst_l = 0.0;
  int64_t contact_steps = 0;
  for (int s = 1; s <= 5000; ++s) {
    ASSERT_EQ(sim.step(), Status::Ok) << sim.last_error();
    contact_steps += sim.contacts();
    if (s % 10 == 0) {
      worst_p = std::max(worst_p, norm(sim.linear_momentum() - p0) / norm(p0));
      worst_l = std::max(worst_l, norm(sim.angular_momentum() - l0) / norm(l0));
    }
  }
  // The friction did move angular momentum between spins and orbits.
  const double exchanged = norm(spin() - spin0) / norm(l0);
  std::printf(
      "momentum%s: %.0f contact-steps, spin exchanged %.3g |L0|, max |P - P0| / |P0| = %.3g, "
      "max |L - L0| / |L0| = %.3g\n",
      rolling_and_twisting ? " (rolling, twisting)" : "", static_cast<double>(contact_steps), exchanged,
      worst_p, worst_l);
  EXPECT_GT(contact_steps, 10000);
  EXPECT_GT(exchanged, 1e-4);
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_l, 1e-12);
}

TEST(MomentumConservation, FrictionalCollisionsInOpenSpace) { check_momentum(false); }
TEST(MomentumConservation, WithRollingAndTwistingResistance) { check_momentum(true); }

}  // namespace
}  // namespace demfem
