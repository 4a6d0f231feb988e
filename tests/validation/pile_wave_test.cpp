// The driving wave in a pile (issue "Pile driving", FE only): a rigid mass M
// at speed v0 strikes the head of a free steel pipe pile of Belytschko-Tsay
// shells. Before the wave reflected at the toe returns, the head carries the
// rod solution of a mass on a semi-infinite rod (Smith's wave equation
// without soil):
//   F(t) = Z v0 exp(-Z t / M),  Z = E A / c,  c = sqrt(E / rho)
// and the reflection of the free toe (a tension wave) returns at 2 L / c.
// The hammer is tied to the head (a rigid cap that shares the top ring of
// nodes), so the mass and the pile's head move as one, as the rod solution
// assumes until the force would turn to tension.
//
// The rod solution is one-dimensional: no lateral inertia, no Poisson
// coupling. The check against it takes nu = 0, where a thin tube is such a
// rod (its plate and bar speeds agree). Steel's nu = 0.3 with a hammer that
// holds the head ring round rings in the head's breathing mode (about 2 kHz,
// 6 to 8 % of Z v0) and sends the front a little faster than sqrt(E / rho): its
// decay time and the reflection's return are still checked, its peak (11 %
// above Z v0) is reported. Both with LS-DYNA's default bulk viscosity on the
// shells (*CONTROL_BULK_VISCOSITY TYPE = -2): without it the lumped mesh
// rings by 6.6 % at the front whatever the element size (240 to 320 shells
// along give 6.6 to 8.1 %), a lattice's Gibbs overshoot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "demfem/fem/structure.hpp"
#include "support/fem_builders.hpp"

namespace demfem {
namespace {

using fem::Formulation;
using fem::Structure;

// A steel pipe pile 10 m long, 0.3 m across (mid-surface), 10 mm wall; 24
// shells around (39 mm) and 320 along (31 mm). Measured with nu = 0 and bulk
// viscosity, the front's overshoot is +4.3, +4.7, +4.0, +3.8, +3.3 % at 200,
// 250, 280, 320, 400 shells along, and the exponential behind it within
// 0.2 % on all of them.
constexpr double kE = 2.0e11, kRho = 7850.0;
constexpr double kR = 0.15, kT = 0.01, kL = 10.0;
constexpr int kAround = 24, kAlong = 320;
constexpr double kV0 = 2.0;  // the hammer's speed, down

struct Rod {
  double area, c, z;
};

Rod rod() {
  Rod r;
  r.area = 2.0 * 3.14159265358979323846 * kR * kT;
  r.c = std::sqrt(kE / kRho);
  r.z = kE * r.area / r.c;
  return r;
}

struct Blow {
  std::vector<double> t, force;  // the head force on the hammer (> 0 pushing it up)
  double energy_error = 0.0;     // the largest |E(t) - E(0)| / E(0)
};

// The hammer: a rigid cap of triangles from the top ring to a node on the
// axis, of mass M (*PART_INERTIA), moving down at v0; the pile at rest.
Blow strike(double hammer_mass, double duration, double poisson) {
  fem::Model m;
  m.bulk_viscosity.shells = true;  // Q1 = 1.5, Q2 = 0.06
  const int32_t steel = m.add_material(test::elastic(1, kRho, kE, poisson));
  const int32_t pile = m.add_part(test::part(1, steel, Formulation::BelytschkoTsay, 2));
  const std::vector<std::vector<int32_t>> ring = test::add_pipe(m, pile, kR, kL, kAround, kAlong, kT);
  const int32_t hammer_mat = m.add_material(test::rigid(2, 7850.0));
  fem::Part cap = test::part(2, hammer_mat, Formulation::BelytschkoTsay);
  cap.given_inertia = true;
  cap.mass = hammer_mass;
  cap.centre = {0.0, 0.0, kL};
  const double i_axis = hammer_mass * kR * kR;
  cap.inertia = {Vec3{0.5 * i_axis, 0.0, 0.0}, Vec3{0.0, 0.5 * i_axis, 0.0}, Vec3{0.0, 0.0, i_axis}};
  const int32_t hammer = m.add_part(cap);
  const int32_t centre = m.add_node(static_cast<int64_t>(m.nodes()) + 1, {0.0, 0.0, kL});
  const std::vector<int32_t>& top = ring.back();
  for (int a = 0; a < kAround; ++a) {
    const int32_t n1 = top[static_cast<size_t>(a)], n2 = top[static_cast<size_t>((a + 1) % kAround)];
    m.add_shell(100000 + a, hammer, {n1, n2, centre, centre}, kT);
  }
  for (int32_t i : top) m.v0[static_cast<size_t>(i)] = {0.0, 0.0, -kV0};
  m.v0[static_cast<size_t>(centre)] = {0.0, 0.0, -kV0};
  Structure s(std::move(m));
  EXPECT_EQ(s.rigid_bodies().size(), 1u);
  const double e0 = 0.5 * hammer_mass * kV0 * kV0;
  EXPECT_NEAR(s.energies().kinetic, e0, 1e-9 * e0) << "the hammer alone moves at the start";
  Blow b;
  while (s.time() < duration) {
    const Status st = s.step();
    EXPECT_EQ(st, Status::Ok) << s.last_error();
    if (st != Status::Ok) break;
    b.t.push_back(s.time());
    b.force.push_back(s.rigid_resultants()[0].force.z);
    const fem::FemEnergies e = s.energies();
    b.energy_error = std::max(b.energy_error, std::abs(e.internal + e.kinetic - e.external - e0) / e0);
  }
  return b;
}

struct Measured {
  double peak, tau_fit, worst, t_seen, energy;
};

// The blow against the rod solution: the peak before the reflection, the
// decay time by least squares on ln F between 0.1 and 0.9 of the return
// time (past the front), the largest departure from the solution there,
// and the reflection's return: the first time after 1.5 L / c that the
// force falls a quarter of Z v0 below the solution (a free toe sends back
// tension).
Measured measure(const Blow& b, double f0, double tau, double t_return) {
  Measured m{0.0, 0.0, 0.0, 0.0, b.energy_error};
  double sw = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (size_t k = 0; k < b.t.size(); ++k) {
    const double t = b.t[k], f = b.force[k];
    if (t < 0.9 * t_return) m.peak = std::max(m.peak, f);
    if (t > 0.75 * t_return && m.t_seen == 0.0 && f < f0 * std::exp(-t / tau) - 0.25 * f0) m.t_seen = t;
    if (t < 0.1 * t_return || t > 0.9 * t_return) continue;
    EXPECT_GT(f, 0.0) << "at " << t << " s";
    const double y = std::log(std::max(f, 1e-30));
    sw += 1;
    st += t;
    sy += y;
    stt += t * t;
    sty += t * y;
    m.worst = std::max(m.worst, std::abs(f - f0 * std::exp(-t / tau)) / f0);
  }
  m.tau_fit = -(sw * stt - st * st) / (sw * sty - st * sy);
  return m;
}

void report(const char* what, const Measured& m, double f0, double tau, double t_return) {
  std::printf(
      "pile wave, %s: peak %.4g N (Z v0 %.4g N, %+.2f %%), decay %.4g ms (M / Z %.4g ms, %+.2f %%), largest "
      "departure %.2f %% of Z v0, reflection at %.4g ms (2 L / c %.4g ms, %+.2f %%), energy within %.3f %%\n",
      what, m.peak, f0, 100.0 * (m.peak / f0 - 1.0), 1e3 * m.tau_fit, 1e3 * tau,
      100.0 * (m.tau_fit / tau - 1.0), 100.0 * m.worst, 1e3 * m.t_seen, 1e3 * t_return,
      100.0 * (m.t_seen / t_return - 1.0), 100.0 * m.energy);
}

constexpr double kTau = 2e-3;  // M / Z: the decay time of the head force

TEST(PileWave, HeadForceFollowsTheRodSolutionUntilTheToesReflectionReturns) {
  const Rod r = rod();
  const double t_return = 2.0 * kL / r.c;  // 3.96 ms
  const Blow b = strike(kTau * r.z, 1.3 * t_return, 0.0);
  ASSERT_GT(b.t.size(), 100u);
  const double f0 = r.z * kV0;
  const Measured m = measure(b, f0, kTau, t_return);
  report("nu = 0", m, f0, kTau, t_return);
  // The tolerances: the peak and the decay time within 5 %, the
  // return within 2 %, the energy of the pile and the hammer within 1 %.
  EXPECT_NEAR(m.peak / f0, 1.0, 0.05);
  EXPECT_NEAR(m.tau_fit / kTau, 1.0, 0.05);
  EXPECT_LT(m.worst, 0.05);
  EXPECT_NEAR(m.t_seen / t_return, 1.0, 0.02);
  EXPECT_LT(m.energy, 0.01);
}

TEST(PileWave, SteelsPoissonRatioKeepsTheDecayAndTheReturnTime) {
  const Rod r = rod();
  const double t_return = 2.0 * kL / r.c;
  const Blow b = strike(kTau * r.z, 1.3 * t_return, 0.3);
  ASSERT_GT(b.t.size(), 100u);
  const double f0 = r.z * kV0;
  const Measured m = measure(b, f0, kTau, t_return);
  report("nu = 0.3", m, f0, kTau, t_return);
  EXPECT_NEAR(m.tau_fit / kTau, 1.0, 0.05);
  EXPECT_NEAR(m.t_seen / t_return, 1.0, 0.02);
  EXPECT_LT(m.energy, 0.01);
  // The head's ring mode rides on the solution (see the top): within 10 %.
  EXPECT_LT(m.worst, 0.10);
}

}  // namespace
}  // namespace demfem
