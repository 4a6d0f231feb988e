// Hertz normal impact (NormalLaw::Hertz): Chung & Ooi 2011, test 1.
//
// Chung, Y.C. and Ooi, J.Y., "Benchmark tests for verifying discrete element modelling
// codes at particle impact level", Granular Matter 13 (2011) 643-656, test 1: normal
// impact of two identical spheres, glass (E = 4.8e10 Pa, nu = 0.20, rho = 2800 kg/m^3)
// and limestone (E = 2.0e10 Pa, nu = 0.25, rho = 2500 kg/m^3), R = 0.010 m, at a relative
// speed v = 10 m/s. For an elastic Hertz contact F = 4/3 E* sqrt(R*) d^(3/2) (Hertz 1882;
// Johnson, Contact Mechanics, 1985, sec. 11.4) the contact lasts
//   t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5)
// and the largest overlap is
//   d_max = (15 m* v^2 / (16 sqrt(R*) E*))^(2/5),
// with m* = m/2, R* = R/2, 1/E* = 2 (1 - nu^2) / E. (2.87 is the rounded 2.868 of the exact
// integral; the difference, 0.07 %, is inside the tolerance.) Tolerance 2 % on both.
// The same against a *RIGIDWALL_PLANAR, for which the engine takes the half-space of the
// sphere's own material (m* = m, R* = R, 1/E* = 2 (1 - nu^2) / E), v = 10 m/s.
//
// With COR = e < 1 the law adds the damping of LIGGGHTS's `model hertz`,
//   Fd = -2 sqrt(5/6) beta sqrt(Sn m*) vn,  Sn = 2 E* sqrt(R* d),  beta = ln e / sqrt(ln^2 e + pi^2).
// That damping is sqrt(5) |beta| sqrt(m* kH) d^(1/4) d' with kH = 4/3 E* sqrt(R*), for which
// Antypov & Elliott (EPL 94 (2011) 50004) showed the restitution of the continuous problem to
// be exactly e, independent of the impact speed (the relation between a d^(1/4) dashpot and
// e that Tsuji et al. 1992 had only tabulated; re-derived for all power laws by Feng,
// arXiv:2603.27764). We integrated that ODE with RK4 at 2e5 steps per contact as a check:
// e = 0.3 ... 0.95 come back to 1e-7. So the only error left is the time discretisation
// (the dashpot sees the half-step velocity, first order in dt, as for the linear law), and the
// tolerance is 1 % at t_c / 2000 rather than the 5 % one would allow for an approximate law.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

struct Sample {
  const char* name;
  double youngs, poisson, density;
};

constexpr Sample kGlass{"glass", 4.8e10, 0.20, 2800.0};
constexpr Sample kLimestone{"limestone", 2.0e10, 0.25, 2500.0};
constexpr double kR = 0.010;  // m
constexpr double kV = 10.0;   // relative impact speed, m/s
constexpr double kStepsPerContact = 2000.0;

double hertz_time(double m_eff, double r_eff, double e_eff, double v) {
  return 2.87 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
}

double hertz_overlap(double m_eff, double r_eff, double e_eff, double v) {
  return std::pow(15.0 * m_eff * v * v / (16.0 * std::sqrt(r_eff) * e_eff), 0.4);
}

struct Measured {
  double duration = 0.0;
  double max_overlap = 0.0;
  double restitution = 0.0;
};

// Two identical spheres approaching along x at relative speed kV (or one
// sphere against a floor at z = 0 when `wall`).
Measured impact(const Sample& mat, double cor, bool wall) {
  Model m = test::one_material(mat.density, mat.youngs, mat.poisson);
  m.de.law = NormalLaw::Hertz;
  m.de.cor = cor;
  m.de.fric = 0.0;
  const double mass = test::sphere_mass(kR, mat.density);
  const double e_eff = mat.youngs / (2.0 * (1.0 - mat.poisson * mat.poisson));
  const double m_eff = wall ? mass : 0.5 * mass;
  const double r_eff = wall ? kR : 0.5 * kR;
  TimeControl time;
  time.dtinit = hertz_time(m_eff, r_eff, e_eff, kV) / kStepsPerContact;

  Particles p;
  const double gap = 1e-4 * kR;
  if (wall) {
    PlanarWall w;
    w.point = {0.0, 0.0, 0.0};
    w.normal = {0.0, 0.0, 1.0};
    m.walls.push_back(w);
    test::add_sphere(p, m, 1, kR, {0.0, 0.0, kR + gap}, {0.0, 0.0, -kV});
  } else {
    test::add_sphere(p, m, 1, kR, {0.0, 0.0, 0.0}, {0.5 * kV, 0.0, 0.0});
    test::add_sphere(p, m, 2, kR, {2.0 * kR + gap, 0.0, 0.0}, {-0.5 * kV, 0.0, 0.0});
  }
  Simulation sim(m, p, {}, time);
  // Overlap and separating speed along the line of centres; find spheres by id.
  auto state = [&](double& overlap, double& vsep) {
    const Particles& q = sim.particles();
    if (wall) {
      overlap = kR - q.x[0].z;
      vsep = q.v[0].z;
      return;
    }
    const size_t a = q.id[0] == 1 ? 0 : 1, b = 1 - a;
    overlap = 2.0 * kR - norm(q.x[b] - q.x[a]);
    vsep = q.v[b].x - q.v[a].x;
  };
  double overlap = 0.0, v_in = 0.0;
  state(overlap, v_in);
  Measured out;
  bool touched = false;
  int64_t contact_steps = 0;
  for (int64_t k = 0; k < 100000; ++k) {
    if (sim.step() != Status::Ok) {
      ADD_FAILURE() << sim.last_error();
      break;
    }
    const bool in_contact = sim.contacts() + sim.wall_contact_count() > 0;
    double vsep = 0.0;
    state(overlap, vsep);
    out.max_overlap = std::max(out.max_overlap, overlap);
    if (in_contact) {
      touched = true;
      ++contact_steps;
    } else if (touched) {
      out.restitution = -vsep / v_in;
      break;
    }
  }
  EXPECT_TRUE(touched);
  out.duration = static_cast<double>(contact_steps) * sim.dt();
  return out;
}

void check_elastic(const Sample& mat, bool wall) {
  const double mass = test::sphere_mass(kR, mat.density);
  const double e_eff = mat.youngs / (2.0 * (1.0 - mat.poisson * mat.poisson));
  const double m_eff = wall ? mass : 0.5 * mass;
  const double r_eff = wall ? kR : 0.5 * kR;
  const double t_c = hertz_time(m_eff, r_eff, e_eff, kV);
  const double d_max = hertz_overlap(m_eff, r_eff, e_eff, kV);
  const Measured got = impact(mat, 1.0, wall);
  std::printf(
      "%s %s: t_c = %.6g s (analytic %.6g, error %.3f %%), d_max = %.6g m (analytic %.6g, error %.3f %%), e "
      "= %.6f\n",
      mat.name, wall ? "sphere-wall" : "sphere-sphere", got.duration, t_c,
      100.0 * validation::relative_error(got.duration, t_c), got.max_overlap, d_max,
      100.0 * validation::relative_error(got.max_overlap, d_max), got.restitution);
  EXPECT_LT(validation::relative_error(got.duration, t_c), 0.02) << got.duration << " vs " << t_c;
  EXPECT_LT(validation::relative_error(got.max_overlap, d_max), 0.02) << got.max_overlap << " vs " << d_max;
  // Elastic: the rebound speed equals the approach speed (Verlet is symmetric).
  EXPECT_NEAR(got.restitution, 1.0, 1e-3);
}

TEST(HertzImpact, ChungOoiTest1Glass) { check_elastic(kGlass, false); }
TEST(HertzImpact, ChungOoiTest1Limestone) { check_elastic(kLimestone, false); }
TEST(HertzImpact, GlassAgainstWall) { check_elastic(kGlass, true); }
TEST(HertzImpact, LimestoneAgainstWall) { check_elastic(kLimestone, true); }

class HertzRestitution : public ::testing::TestWithParam<double> {};

TEST_P(HertzRestitution, ReboundMatchesCor) {
  const double e = GetParam();
  for (const Sample* mat : {&kGlass, &kLimestone})
    for (bool wall : {false, true}) {
      const Measured got = impact(*mat, e, wall);
      std::printf("%s %s COR %.2f: e = %.6f (error %.3f %%)\n", mat->name,
                  wall ? "sphere-wall" : "sphere-sphere", e, got.restitution,
                  100.0 * validation::relative_error(got.restitution, e));
      EXPECT_LT(validation::relative_error(got.restitution, e), 0.01)
          << mat->name << (wall ? " wall" : " pair") << ": e = " << got.restitution << ", COR " << e;
    }
}

INSTANTIATE_TEST_SUITE_P(Cor, HertzRestitution, ::testing::Values(0.9, 0.7, 0.5, 0.3));

}  // namespace
}  // namespace demfem
