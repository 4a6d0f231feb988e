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

// The hammer: a rigid cap of triangles from a ring to a node on the axis,
// of mass M (*PART_INERTIA), moving down at v0; the pile at rest. Tied
// (cushion 0): the ring is the pile's top ring. Else the ring lies 50 mm
// above it, each of its nodes on the head node below through a
// compression-only spring (*MAT_SPRING_NONLINEAR_ELASTIC) of cushion / 24:
// the cushion, whose total stiffness is `cushion`.
Blow strike(double hammer_mass, double duration, double poisson, double cushion = 0.0) {
  fem::Model m;
  Loading loading;
  m.bulk_viscosity.shells = true;  // Q1 = 1.5, Q2 = 0.06
  const int32_t steel = m.add_material(test::elastic(1, kRho, kE, poisson));
  const int32_t pile = m.add_part(test::part(1, steel, Formulation::BelytschkoTsay, 2));
  const std::vector<std::vector<int32_t>> ring = test::add_pipe(m, pile, kR, kL, kAround, kAlong, kT);
  const int32_t hammer_mat = m.add_material(test::rigid(2, 7850.0));
  fem::Part cap = test::part(2, hammer_mat, Formulation::BelytschkoTsay);
  const double lift = cushion > 0.0 ? 0.05 : 0.0;
  cap.given_inertia = true;
  cap.mass = hammer_mass;
  cap.centre = {0.0, 0.0, kL + lift};
  const double i_axis = hammer_mass * kR * kR;
  cap.inertia = {Vec3{0.5 * i_axis, 0.0, 0.0}, Vec3{0.0, 0.5 * i_axis, 0.0}, Vec3{0.0, 0.0, i_axis}};
  const int32_t hammer = m.add_part(cap);
  const int32_t centre = m.add_node(static_cast<int64_t>(m.nodes()) + 1, {0.0, 0.0, kL + lift});
  const std::vector<int32_t>& top = ring.back();
  std::vector<int32_t> face = top;
  if (cushion > 0.0) {
    loading.curves.push_back(test::curve(1, {-1.0, 0.0, 1.0}, {-cushion / kAround, 0.0, 0.0}));
    fem::DiscreteMaterial spring;
    spring.id = 3;
    spring.kind = fem::DiscreteMaterial::Kind::SpringNonlinearElastic;
    spring.curve = 0;
    m.discrete_materials.push_back(spring);
    for (int a = 0; a < kAround; ++a) {
      const size_t q = static_cast<size_t>(a);
      face[q] = m.add_node(static_cast<int64_t>(m.nodes()) + 1,
                           m.x0[static_cast<size_t>(top[q])] + Vec3{0, 0, lift});
      fem::DiscreteElement e;
      e.id = 200000 + a;
      e.part_id = 3;
      e.material = 0;
      e.n1 = top[q];
      e.n2 = face[q];
      m.discretes.push_back(e);
    }
  }
  for (int a = 0; a < kAround; ++a) {
    const int32_t n1 = face[static_cast<size_t>(a)], n2 = face[static_cast<size_t>((a + 1) % kAround)];
    m.add_shell(100000 + a, hammer, {n1, n2, centre, centre}, kT);
  }
  for (int32_t i : face) m.v0[static_cast<size_t>(i)] = {0.0, 0.0, -kV0};
  m.v0[static_cast<size_t>(centre)] = {0.0, 0.0, -kV0};
  Structure s(std::move(m), loading);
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

// A tied blow on the pile of Poisson's ratio `poisson`, measured and reported.
Measured tied_blow(double poisson, const char* label) {
  const Rod r = rod();
  const double t_return = 2.0 * kL / r.c;  // 3.96 ms
  const Blow b = strike(kTau * r.z, 1.3 * t_return, poisson);
  EXPECT_GT(b.t.size(), 100u);
  const double f0 = r.z * kV0;
  Measured m = measure(b, f0, kTau, t_return);
  report(label, m, f0, kTau, t_return);
  m.peak /= f0;  // as fractions of the solution's
  m.tau_fit /= kTau;
  m.t_seen /= t_return;
  return m;
}

TEST(PileWave, HeadForceFollowsTheRodSolutionUntilTheToesReflectionReturns) {
  const Measured m = tied_blow(0.0, "nu = 0");
  // The tolerances: the peak and the decay time within 5 %, the
  // return within 2 %, the energy of the pile and the hammer within 1 %.
  EXPECT_NEAR(m.peak, 1.0, 0.05);
  EXPECT_NEAR(m.tau_fit, 1.0, 0.05);
  EXPECT_LT(m.worst, 0.05);
  EXPECT_NEAR(m.t_seen, 1.0, 0.02);
  EXPECT_LT(m.energy, 0.01);
}

TEST(PileWave, SteelsPoissonRatioKeepsTheDecayAndTheReturnTime) {
  const Measured m = tied_blow(0.3, "nu = 0.3");
  EXPECT_NEAR(m.tau_fit, 1.0, 0.05);
  EXPECT_NEAR(m.t_seen, 1.0, 0.02);
  EXPECT_LT(m.energy, 0.01);
  // The head's ring mode rides on the solution (see the top): within 10 %.
  EXPECT_LT(m.worst, 0.10);
}

// The cushion: the hammer on the head through a spring k, the pile a rod of
// impedance Z. With u the spring's shortening (F = k u), M x_h'' = -F and
// Z x_p' = F give u'' + (k / Z) u' + (k / M) u = 0, u(0) = 0, u'(0) = v0:
//   u = (v0 / wd) exp(-z w0 t) sin(wd t),  w0^2 = k / M,  z = k / (2 Z w0)
// (the mass-spring-rod solution, Smith's cushion without soil), the
// contact ending at pi / wd, when the compression-only spring lets go. Here
// M = 200 kg, k = 1e9 N/m: z = 0.60, contact 1.75 ms, well before the toe's
// reflection returns (3.96 ms). The pile is steel (nu = 0.3): the springs
// push the head ring down without holding it round, and the solution holds
// within 0.5 % (nu = 0 gives -0.13 % on the peak, +0.2 % on the contact).
TEST(PileWave, CushionedBlowFollowsTheMassSpringRodSolution) {
  const Rod r = rod();
  const double mass = 200.0, k = 1.0e9;
  const double w0 = std::sqrt(k / mass), z = k / (2.0 * r.z * w0), wd = w0 * std::sqrt(1.0 - z * z);
  ASSERT_LT(z, 1.0);
  const double duration = 3.14159265358979323846 / wd;
  const double t_peak = std::atan2(wd, z * w0) / wd;
  const double f_peak = k * kV0 / wd * std::exp(-z * w0 * t_peak) * std::sin(wd * t_peak);
  ASSERT_LT(duration, 2.0 * kL / r.c);
  const Blow b = strike(mass, 1.2 * duration, 0.3, k);  // steel: the springs leave the head free to breathe
  ASSERT_GT(b.t.size(), 100u);
  double peak = 0.0, t_at = 0.0, t_end = 0.0;
  for (size_t i = 0; i < b.t.size(); ++i) {
    if (b.force[i] > peak) {
      peak = b.force[i];
      t_at = b.t[i];
    }
    if (t_end == 0.0 && i > 0 && b.t[i] > t_at && peak > 0.0 && b.force[i] <= 0.0)
      t_end = b.t[i - 1] + (b.t[i] - b.t[i - 1]) * b.force[i - 1] / (b.force[i - 1] - b.force[i]);
  }
  std::printf(
      "cushioned blow: peak %.4g N at %.4g ms (solution %.4g N at %.4g ms, %+.2f %%), contact %.4g ms "
      "(solution %.4g ms, %+.2f %%), energy within %.3f %%\n",
      peak, 1e3 * t_at, f_peak, 1e3 * t_peak, 100.0 * (peak / f_peak - 1.0), 1e3 * t_end, 1e3 * duration,
      100.0 * (t_end / duration - 1.0), 100.0 * b.energy_error);
  // The 5 % on the peak force and the contact's duration.
  EXPECT_NEAR(peak / f_peak, 1.0, 0.05);
  EXPECT_NEAR(t_end / duration, 1.0, 0.05);
  EXPECT_LT(b.energy_error, 0.01);
}

}  // namespace
}  // namespace demfem
