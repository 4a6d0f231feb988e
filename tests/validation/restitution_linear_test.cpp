// Restitution of LS-DYNA's linear spring-dashpot (NormalLaw::Linear, NORMK > 0).
//
// Law (seed 000, Karajan et al. 2012, *CONTROL_DISCRETE_ELEMENT):
//   Fn = Kn d + Dn d',  Kn = k1 r1 k2 r2 / (k1 r1 + k2 r2) NORMK,  Dn = NDAMP 2 sqrt(m* Kn),
// k the bulk modulus E / (3 (1 - 2 nu)); against a rigid wall Kn = k r NORMK and m* = m.
// The overlap then obeys m* d'' + Dn d' + Kn d = 0, a damped oscillator of damping ratio
// z = NDAMP and natural frequency w0 = sqrt(Kn / m*). The force is not clamped at zero,
// so the contact ends when d returns to zero, after half a damped period
//   T = pi / (w0 sqrt(1 - z^2)),
// with the rebound velocity d'_out = -d'_in exp(-z w0 T), i.e. the restitution
//   e = v_out / v_in = exp(-pi z / sqrt(1 - z^2))
// (the classical result for the linear spring-dashpot; see e.g. Schaefer, Dippel & Wolf,
// J. Phys. I France 6 (1996) 5).
//
// Tolerance: 1 % on e (and on T). The fixed step is T / 2000, so that the contact
// time is resolved to 0.05 %; restitution_default_step_test.cpp checks e at the
// automatic step (about T / 22).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

using namespace validation::impact;
constexpr double kStepsPerContact = 2000.0;

double contact_duration(double kn, double m_eff, double z) {
  return std::numbers::pi / (std::sqrt(kn / m_eff) * std::sqrt(1.0 - z * z));
}

Model linear_model(double z) {
  Model m = test::one_material(kRho, kE, kNu);
  m.de.law = NormalLaw::Linear;
  m.de.normk = kNormk;
  m.de.ndamp = z;
  m.de.fric = 0.0;
  return m;
}

struct Outcome {
  double restitution = 0.0;
  double duration = 0.0;
};

// Steps until the contact has opened again; `rel_vn` gives the normal relative
// velocity (positive = separating) of the current state.
template <class RelVn>
Outcome run_impact(Simulation& sim, RelVn rel_vn) {
  const double v_in = rel_vn(sim);
  bool touched = false;
  int64_t contact_steps = 0;
  const int64_t max_steps = static_cast<int64_t>(5.0 * kStepsPerContact) + 100000;
  for (int64_t k = 0; k < max_steps; ++k) {
    if (sim.step() != Status::Ok) {
      ADD_FAILURE() << sim.last_error();
      break;
    }
    const bool in_contact = sim.contacts() + sim.wall_contact_count() > 0;
    if (in_contact) {
      touched = true;
      ++contact_steps;
    } else if (touched) {
      break;
    }
  }
  EXPECT_TRUE(touched);
  Outcome o;
  o.restitution = -rel_vn(sim) / v_in;
  o.duration = static_cast<double>(contact_steps) * sim.dt();
  return o;
}

class LinearRestitution : public ::testing::TestWithParam<double> {};

TEST_P(LinearRestitution, SphereSphere) {
  const double z = GetParam();
  Model m = linear_model(z);
  const double k = m.materials[0].bulk_modulus();
  const double kn = (k * kR) * (k * kR) / (2.0 * k * kR) * kNormk;
  const double mass = test::sphere_mass(kR, kRho);
  const double m_eff = 0.5 * mass;
  const double t_c = contact_duration(kn, m_eff, z);
  TimeControl time;
  time.dtinit = t_c / kStepsPerContact;

  Particles p;
  const double gap = 1e-3 * kR;
  test::add_sphere(p, m, 1, kR, {0.0, 0.0, 0.0}, {0.5 * kV, 0.0, 0.0});
  test::add_sphere(p, m, 2, kR, {2.0 * kR + gap, 0.0, 0.0}, {-0.5 * kV, 0.0, 0.0});
  Simulation sim(m, p, {}, time);
  // Separating velocity along the line of centres (the x axis); sphere order
  // may change (spatial sorting), so find them by id.
  auto rel_vn = [](const Simulation& s) {
    const Particles& q = s.particles();
    const size_t a = q.id[0] == 1 ? 0 : 1, b = 1 - a;
    return q.v[b].x - q.v[a].x;
  };
  const Outcome o = run_impact(sim, rel_vn);
  const double e = linear_restitution(z);
  std::printf(
      "sphere-sphere z=%.2f: e = %.6f (analytic %.6f, error %.3f %%), T = %.6g s (analytic %.6g, error %.3f "
      "%%)\n",
      z, o.restitution, e, 100.0 * validation::relative_error(o.restitution, e), o.duration, t_c,
      100.0 * validation::relative_error(o.duration, t_c));
  EXPECT_LT(validation::relative_error(o.restitution, e), 0.01)
      << "e = " << o.restitution << ", analytic " << e;
  EXPECT_LT(validation::relative_error(o.duration, t_c), 0.01)
      << "T = " << o.duration << ", analytic " << t_c;
  // Normal impact without friction: the spheres must not spin up or leave the axis.
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(sim.particles().v[i].y, 0.0);
    EXPECT_EQ(sim.particles().v[i].z, 0.0);
  }
}

TEST_P(LinearRestitution, SphereWall) {
  const double z = GetParam();
  Model m = linear_model(z);
  PlanarWall wall;
  wall.point = {0.0, 0.0, 0.0};
  wall.normal = {0.0, 0.0, 1.0};
  wall.fric = 0.0;
  m.walls.push_back(wall);
  const double k = m.materials[0].bulk_modulus();
  const double kn = k * kR * kNormk;  // rigid partner: the sphere's own k r NORMK
  const double mass = test::sphere_mass(kR, kRho);
  const double t_c = contact_duration(kn, mass, z);
  TimeControl time;
  time.dtinit = t_c / kStepsPerContact;

  Particles p;
  test::add_sphere(p, m, 1, kR, {0.0, 0.0, kR * 1.001}, {0.0, 0.0, -kV});
  Simulation sim(m, p, {}, time);
  auto rel_vn = [](const Simulation& s) { return s.particles().v[0].z; };
  const Outcome o = run_impact(sim, rel_vn);
  const double e = linear_restitution(z);
  std::printf(
      "sphere-wall   z=%.2f: e = %.6f (analytic %.6f, error %.3f %%), T = %.6g s (analytic %.6g, error %.3f "
      "%%)\n",
      z, o.restitution, e, 100.0 * validation::relative_error(o.restitution, e), o.duration, t_c,
      100.0 * validation::relative_error(o.duration, t_c));
  EXPECT_LT(validation::relative_error(o.restitution, e), 0.01)
      << "e = " << o.restitution << ", analytic " << e;
  EXPECT_LT(validation::relative_error(o.duration, t_c), 0.01)
      << "T = " << o.duration << ", analytic " << t_c;
}

INSTANTIATE_TEST_SUITE_P(Ndamp, LinearRestitution, ::testing::Values(0.05, 0.2, 0.5));

}  // namespace
}  // namespace demfem
