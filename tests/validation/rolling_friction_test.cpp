// Rolling resistance (FRICR = mu_r): a sphere rolling on a horizontal *RIGIDWALL_PLANAR.
//
// The law (LIGGGHTS `rolling_friction epsd2`, Iwashita & Oda 1998; DESIGN.md) limits the
// rolling torque to M = mu_r R* |Fn|, with R* = r against a wall, and the elastic part of
// the torque spring saturates after a tiny rotation (d / (2.25 mu_r r)). A solid sphere
// (I = 2/5 m r^2) rolling without slip with M = mu_r r m g opposing its rotation obeys
//   m v' = F,  I w' = -r F - M,  v = r w   =>   v' = -M r / (I + m r^2) = -5/7 mu_r g
// (the wall's Coulomb friction supplies F = -5/7 mu_r m g, well below mu m g).
// Measured: least-squares slope of the velocity over a window after the start and before the
// sphere stops. Tolerance 3 %. The lever of the friction is r - d (d ~ 1e-3 r), an O(d/r)
// effect.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

constexpr double kG = 9.81;
constexpr double kR = 0.01;
constexpr double kRho = 2500.0;
constexpr double kE = 1.0e8;
constexpr double kNu = 0.3;

struct Floor {
  Model model;
  Loading loading;       // gravity
  TimeControl time;      // DTINIT
  double overlap = 0.0;  // static
  double period = 0.0;   // of the normal vibration
};

// A sphere material on a floor at z = 0 with gravity -z; the static overlap under m g.
Floor floor_model(NormalLaw law) {
  Floor f;
  Model& m = f.model;
  m = test::one_material(kRho, kE, kNu);
  m.de.law = law;
  if (law == NormalLaw::Linear) {
    m.de.normk = 0.01;
    m.de.ndamp = 0.3;
    m.de.tdamp = 0.3;
  } else {
    m.de.cor = 0.5;
  }
  BodyLoad g;
  g.axis = 2;
  g.scale = kG;
  f.loading.body_loads.push_back(g);
  PlanarWall wall;
  wall.point = {0.0, 0.0, 0.0};
  wall.normal = {0.0, 0.0, 1.0};
  wall.fric = 0.5;
  m.walls.push_back(wall);
  const double mass = test::sphere_mass(kR, kRho);
  if (law == NormalLaw::Linear) {
    const double kn = m.materials[0].bulk_modulus() * kR * m.de.normk;
    f.overlap = mass * kG / kn;
    f.period = std::numbers::pi * std::sqrt(mass / kn);
  } else {
    const double y = kE / (2.0 * (1.0 - kNu * kNu));
    f.overlap = std::pow(mass * kG / (4.0 / 3.0 * y * std::sqrt(kR)), 2.0 / 3.0);
    f.period = std::numbers::pi * std::sqrt(mass / (2.0 * y * std::sqrt(kR * f.overlap)));
  }
  f.time.dtinit = f.period / 50.0;
  return f;
}

const char* law_name(NormalLaw l) { return l == NormalLaw::Linear ? "linear" : "Hertz"; }

class RollingFriction : public ::testing::TestWithParam<NormalLaw> {};

TEST_P(RollingFriction, DeceleratesAtFiveSeventhsMuRG) {
  for (double mu_r : {0.05, 0.1}) {
    Floor f = floor_model(GetParam());
    f.model.de.fricr = mu_r;
    f.model.de.fric = 0.0;
    const double z0 = kR - f.overlap;
    const double v0 = 0.5;
    Particles p;
    // Rolling without slip from the start: w_y = v / (r - d).
    test::add_sphere(p, f.model, 1, kR, {0.0, 0.0, z0}, {v0, 0.0, 0.0}, {0.0, v0 / z0, 0.0});
    Simulation sim(f.model, p, f.loading, f.time);
    const double expected = -5.0 / 7.0 * mu_r * kG;
    const double t_stop = v0 / -expected;
    std::vector<double> ts, vs;
    while (sim.time() < 0.8 * t_stop) {
      ASSERT_EQ(sim.step(), Status::Ok);
      if (sim.time() > 0.05 * t_stop) {
        ts.push_back(sim.time());
        vs.push_back(sim.particles().v[0].x);
      }
    }
    EXPECT_EQ(sim.wall_contact_count(), 1);
    const double a = validation::fit_slope(ts, vs);
    const Particles& q = sim.particles();
    const double slip = q.v[0].x - q.w[0].y * q.x[0].z;
    std::printf("%s mu_r = %.2f: a = %.6f m/s^2 (analytic %.6f, error %.3f %%), slip %.3g m/s\n",
                law_name(GetParam()), mu_r, a, expected, 100.0 * validation::relative_error(a, expected),
                slip);
    EXPECT_LT(validation::relative_error(a, expected), 0.03) << "mu_r " << mu_r << ": a = " << a;
    EXPECT_LT(std::fabs(slip), 1e-3 * std::fabs(q.v[0].x));  // still rolling, not sliding
  }
}

INSTANTIATE_TEST_SUITE_P(Law, RollingFriction, ::testing::Values(NormalLaw::Linear, NormalLaw::Hertz),
                         [](const ::testing::TestParamInfo<NormalLaw>& param_info) {
                           return std::string(law_name(param_info.param));
                         });

}  // namespace
}  // namespace demfem
