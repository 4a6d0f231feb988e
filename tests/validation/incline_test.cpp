// A sphere on an inclined *RIGIDWALL_PLANAR under gravity: rolling or sliding.
//
// Rigid-body mechanics of a solid sphere (I = 2/5 m r^2) on a plane inclined at theta with
// Coulomb friction mu (e.g. Goldstein; Kleppner & Kolenkow, ch. 7): rolling without slip
// needs a friction force 2/7 m g sin(theta) <= mu m g cos(theta), i.e.
//   mu >= 2/7 tan(theta):  rolls,  a = 5/7 g sin(theta)
//   mu <  2/7 tan(theta):  slides, a = g (sin(theta) - mu cos(theta))
// (sliding: the slip speed grows at g (sin(theta) - 7/2 mu cos(theta)) > 0, so it never rolls).
// a is the acceleration of the centre along the steepest descent of the plane, measured here
// as the least-squares slope of the down-slope velocity over a window that starts after the
// contact has settled. Tolerance 2 %.
//
// Both laws: the linear law (NORMK > 0, NDAMP/TDAMP to settle the contact vibration) and
// Hertz (COR < 1 for the same reason). Gravity is *LOAD_BODY_Z (axis 2, constant), the
// wall's Coulomb coefficient is PlanarWall::fric; sphere-sphere FRIC stays 0, which must
// still switch the rotations on (the wall has friction).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "demfem/core/simulation.hpp"
#include "demfem/io/deck.hpp"
#include "support/builders.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

constexpr double kG = 9.81;
constexpr double kR = 0.01;
constexpr double kRho = 2500.0;
constexpr double kE = 1.0e8;
constexpr double kNu = 0.3;
constexpr double kTheta = 30.0 * std::numbers::pi / 180.0;

struct Case {
  NormalLaw law;
  double mu;
};

struct Result {
  double accel = 0.0;  // measured, along the slope
  double slip = 0.0;   // down-slope velocity of the contact point at the end
  double speed = 0.0;  // down-slope speed at the end
};

Result run(const Case& c) {
  Model m = test::one_material(kRho, kE, kNu);
  m.de.law = c.law;
  m.de.fric = 0.0;  // no sphere-sphere friction: the wall's is the one that matters
  if (c.law == NormalLaw::Linear) {
    m.de.normk = 0.01;
    m.de.ndamp = 0.3;
    m.de.tdamp = 0.3;
  } else {
    m.de.cor = 0.5;
  }
  BodyLoad g;
  g.axis = 2;
  g.curve = -1;
  g.scale = kG;
  Loading loading;
  loading.body_loads.push_back(g);
  // The plane through the origin tilted about y: normal (sin, 0, cos); the
  // steepest descent is s = (cos, 0, -sin), along which gravity pulls g sin(theta).
  const Vec3 n{std::sin(kTheta), 0.0, std::cos(kTheta)};
  const Vec3 s{std::cos(kTheta), 0.0, -std::sin(kTheta)};
  PlanarWall wall;
  wall.point = {0.0, 0.0, 0.0};
  wall.normal = n;
  wall.fric = c.mu;
  m.walls.push_back(wall);

  const double mass = test::sphere_mass(kR, kRho);
  // Start at the static overlap under the normal component of gravity so the
  // normal vibration is small from the start.
  const double fn = mass * kG * std::cos(kTheta);
  double d0 = 0.0;
  double t_contact = 0.0;
  if (c.law == NormalLaw::Linear) {
    const double kn = m.materials[0].bulk_modulus() * kR * m.de.normk;
    d0 = fn / kn;
    t_contact = std::numbers::pi * std::sqrt(mass / kn);
  } else {
    const double y = kE / (2.0 * (1.0 - kNu * kNu));
    d0 = std::pow(fn / (4.0 / 3.0 * y * std::sqrt(kR)), 2.0 / 3.0);
    const double kn = 2.0 * y * std::sqrt(kR * d0);  // tangent stiffness dF/dd
    t_contact = std::numbers::pi * std::sqrt(mass / kn);
  }
  TimeControl time;
  time.dtinit = t_contact / 50.0;
  Particles p;
  test::add_sphere(p, m, 1, kR, (kR - d0) * n);
  Simulation sim(m, p, loading, time);

  const double settle = 0.02, end = 0.12;  // s
  std::vector<double> ts, vs;
  while (sim.time() < end) {
    if (sim.step() != Status::Ok) {
      ADD_FAILURE() << sim.last_error();
      break;
    }
    if (sim.time() >= settle) {
      ts.push_back(sim.time());
      vs.push_back(dot(sim.particles().v[0], s));
    }
  }
  EXPECT_EQ(sim.wall_contact_count(), 1) << "the sphere left the plane";
  Result r;
  r.accel = validation::fit_slope(ts, vs);
  const Particles& q = sim.particles();
  // The contact point lies at the wall, a distance dot(x, n) = r - overlap below the centre.
  const Vec3 v_contact = q.v[0] + cross(q.w[0], (-dot(q.x[0], n)) * n);
  r.slip = dot(v_contact, s);
  r.speed = dot(q.v[0], s);
  return r;
}

const char* law_name(NormalLaw l) { return l == NormalLaw::Linear ? "linear" : "Hertz"; }

class Incline : public ::testing::TestWithParam<NormalLaw> {};

TEST_P(Incline, RollsWhenFrictionSuffices) {
  const double mu = 0.3;  // > 2/7 tan(30 deg) = 0.165
  ASSERT_GT(mu, 2.0 / 7.0 * std::tan(kTheta));
  const Result r = run({GetParam(), mu});
  const double expected = 5.0 / 7.0 * kG * std::sin(kTheta);
  std::printf(
      "%s rolling (mu %.2f): a = %.6f m/s^2 (analytic %.6f, error %.3f %%), slip %.3g of speed %.3g m/s\n",
      law_name(GetParam()), mu, r.accel, expected, 100.0 * validation::relative_error(r.accel, expected),
      r.slip, r.speed);
  EXPECT_LT(validation::relative_error(r.accel, expected), 0.02)
      << "a = " << r.accel << ", analytic " << expected;
  // Rolling without slip: the contact point is (nearly) at rest.
  EXPECT_LT(std::fabs(r.slip), 1e-3 * r.speed);
}

TEST_P(Incline, SlidesWhenFrictionIsTooLow) {
  const double mu = 0.1;  // < 0.165
  ASSERT_LT(mu, 2.0 / 7.0 * std::tan(kTheta));
  const Result r = run({GetParam(), mu});
  const double expected = kG * (std::sin(kTheta) - mu * std::cos(kTheta));
  std::printf(
      "%s sliding (mu %.2f): a = %.6f m/s^2 (analytic %.6f, error %.3f %%), slip %.3g of speed %.3g m/s\n",
      law_name(GetParam()), mu, r.accel, expected, 100.0 * validation::relative_error(r.accel, expected),
      r.slip, r.speed);
  EXPECT_LT(validation::relative_error(r.accel, expected), 0.02)
      << "a = " << r.accel << ", analytic " << expected;
  // Sliding: the slip speed grows as g (sin - 7/2 mu cos) t.
  const double slip_rate = kG * (std::sin(kTheta) - 3.5 * mu * std::cos(kTheta));
  EXPECT_GT(r.slip, 0.5 * slip_rate * 0.1);
}

// Just either side of mu = 2/7 tan(theta) = 0.1650: the accelerations differ by ~1 % only,
// so tell rolling from sliding by the slip of the contact point.
TEST_P(Incline, ThresholdIsTwoSeventhsTanTheta) {
  const double mu_c = 2.0 / 7.0 * std::tan(kTheta);
  const Result above = run({GetParam(), 1.06 * mu_c});
  const Result below = run({GetParam(), 0.94 * mu_c});
  const double slip_rate = kG * (std::sin(kTheta) - 3.5 * 0.94 * mu_c * std::cos(kTheta));
  std::printf("%s mu = 1.06 mu_c: slip %.3g m/s; mu = 0.94 mu_c: slip %.3g m/s (analytic %.3g)\n",
              law_name(GetParam()), above.slip, below.slip, slip_rate * 0.12);
  EXPECT_LT(std::fabs(above.slip), 1e-3 * above.speed);
  EXPECT_GT(below.slip, 0.5 * slip_rate * 0.12);
}

INSTANTIATE_TEST_SUITE_P(Law, Incline, ::testing::Values(NormalLaw::Linear, NormalLaw::Hertz),
                         [](const ::testing::TestParamInfo<NormalLaw>& param_info) {
                           return std::string(law_name(param_info.param));
                         });

// The same rolling case as a user writes it: a keyword deck (free format) through
// io::parse_deck, the wall given by tail and head points, gravity by *LOAD_BODY_Z with
// LCID 0 (constant), the mass from the density (MASS = 0).
TEST(InclineDeck, RollsAtFiveSeventhsGSinTheta) {
  const double mass = test::sphere_mass(kR, kRho);
  const double kn = kE / (3.0 * (1.0 - 2.0 * kNu)) * kR * 0.01;
  const double d0 = mass * kG * std::cos(kTheta) / kn;
  const double dt = std::numbers::pi * std::sqrt(mass / kn) / 50.0;
  const Vec3 n{std::sin(kTheta), 0.0, std::cos(kTheta)};
  const Vec3 x0 = (kR - d0) * n;
  char deck[2048];
  std::snprintf(deck, sizeof deck,
                "*KEYWORD\n*TITLE\nsphere rolling down a 30 degree plane\n"
                "*CONTROL_TERMINATION\n0.12\n"
                "*CONTROL_TIMESTEP\n%.17g, 0.9\n"
                "*CONTROL_DISCRETE_ELEMENT\n$ NDAMP, TDAMP, FRIC, FRICR, NORMK, SHEARK\n0.3, 0.3, 0.0, 0.0, "
                "0.01, 0.2857142857142857\n"
                "*PART\nball\n1, 1, 1\n*SECTION_SOLID\n1, 1\n"
                "*MAT_ELASTIC\n1, %.17g, %.17g, %.17g\n"
                "*LOAD_BODY_Z\n0, %.17g\n"
                "*RIGIDWALL_PLANAR\n0\n0.0, 0.0, 0.0, %.17g, 0.0, %.17g, 0.3\n"
                "*NODE\n1, %.17g, 0.0, %.17g\n"
                "*ELEMENT_DISCRETE_SPHERE\n1, 1, 0.0, 0.0, %.17g\n*END\n",
                dt, kRho, kE, kNu, kG, n.x, n.z, x0.x, x0.z, kR);
  world::WorldModel d = io::parse_deck(deck, "incline.k");
  ASSERT_EQ(d.spheres.size(), 1u);
  ASSERT_EQ(d.dem.walls.size(), 1u);
  Simulation sim(d.dem, d.spheres, d.loading, d.time);
  const Vec3 s{std::cos(kTheta), 0.0, -std::sin(kTheta)};
  std::vector<double> ts, vs;
  while (sim.time() < d.time.end_time) {
    ASSERT_EQ(sim.step(), Status::Ok);
    if (sim.time() >= 0.02) {
      ts.push_back(sim.time());
      vs.push_back(dot(sim.particles().v[0], s));
    }
  }
  const double a = validation::fit_slope(ts, vs);
  const double expected = 5.0 / 7.0 * kG * std::sin(kTheta);
  std::printf("deck rolling: a = %.6f m/s^2 (analytic %.6f, error %.3f %%)\n", a, expected,
              100.0 * validation::relative_error(a, expected));
  EXPECT_LT(validation::relative_error(a, expected), 0.02);
}

}  // namespace
}  // namespace demfem
