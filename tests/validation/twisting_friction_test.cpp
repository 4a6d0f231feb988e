// Twisting resistance (FRICT): a sphere spinning about the vertical on a floor.
//
// The law (DESIGN.md; Marshall 2009 stiffness and damping as LAMMPS `twisting marshall`)
// limits the torque about the contact normal to M = FRICT a |Fn|, a = sqrt(R* d) the contact
// radius, R* = r against a wall. A sphere resting on the floor (|Fn| = m g, overlap d the
// static one) and spinning about the normal slides in twist once the spring saturates, so
// its spin decreases at the constant rate
//   dw/dt = -FRICT a m g / I,  I = 2/5 m r^2,
// with a from the static overlap: linear law d = m g / Kn (Kn = k r NORMK), Hertz
// m g = 4/3 E* sqrt(r) d^(3/2) with 1/E* = 2 (1 - nu^2) / E (the wall is a half-space of
// the sphere's material). Spinning about the normal gives no slip at the contact point, so
// the wall's Coulomb friction (on here, as on a real floor) must stay silent.
// Measured: least-squares slope of w_z over a window after the spring has saturated and
// before the spin stops. Tolerance 3 %.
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

const char* law_name(NormalLaw l) { return l == NormalLaw::Linear ? "linear" : "Hertz"; }

class TwistingFriction : public ::testing::TestWithParam<NormalLaw> {};

TEST_P(TwistingFriction, SpinDeceleratesAtFrictAmgOverI) {
  const NormalLaw law = GetParam();
  for (double frict : {0.1, 0.3}) {
    Model m = test::one_material(kRho, kE, kNu);
    m.de.law = law;
    m.de.frict = frict;
    m.de.fric = 0.0;
    double overlap = 0.0, period = 0.0;
    const double mass = test::sphere_mass(kR, kRho);
    if (law == NormalLaw::Linear) {
      m.de.normk = 0.01;
      m.de.ndamp = 0.3;
      m.de.tdamp = 0.3;
      const double kn = m.materials[0].bulk_modulus() * kR * m.de.normk;
      overlap = mass * kG / kn;
      period = std::numbers::pi * std::sqrt(mass / kn);
    } else {
      m.de.cor = 0.5;
      const double y = kE / (2.0 * (1.0 - kNu * kNu));
      overlap = std::pow(mass * kG / (4.0 / 3.0 * y * std::sqrt(kR)), 2.0 / 3.0);
      period = std::numbers::pi * std::sqrt(mass / (2.0 * y * std::sqrt(kR * overlap)));
    }
    TimeControl time;
    time.dtinit = period / 50.0;
    BodyLoad g;
    g.axis = 2;
    g.scale = kG;
    Loading loading;
    loading.body_loads.push_back(g);
    PlanarWall wall;
    wall.point = {0.0, 0.0, 0.0};
    wall.normal = {0.0, 0.0, 1.0};
    wall.fric = 0.5;
    m.walls.push_back(wall);

    const double w0 = 10.0;  // rad/s about +z
    Particles p;
    test::add_sphere(p, m, 1, kR, {0.0, 0.0, kR - overlap}, {}, {0.0, 0.0, w0});
    Simulation sim(m, p, loading, time);
    const double a = std::sqrt(kR * overlap);
    const double inertia = 0.4 * mass * kR * kR;
    const double expected = -frict * a * mass * kG / inertia;
    const double t_stop = w0 / -expected;
    std::vector<double> ts, ws;
    while (sim.time() < 0.8 * t_stop) {
      ASSERT_EQ(sim.step(), Status::Ok);
      if (sim.time() > 0.1 * t_stop) {
        ts.push_back(sim.time());
        ws.push_back(sim.particles().w[0].z);
      }
    }
    EXPECT_EQ(sim.wall_contact_count(), 1);
    const double rate = validation::fit_slope(ts, ws);
    const Particles& q = sim.particles();
    std::printf("%s FRICT = %.2f: dw/dt = %.6f rad/s^2 (analytic %.6f, a = %.4g m, error %.3f %%)\n",
                law_name(law), frict, rate, expected, a, 100.0 * validation::relative_error(rate, expected));
    EXPECT_LT(validation::relative_error(rate, expected), 0.03) << "FRICT " << frict << ": dw/dt = " << rate;
    // Pure spin about the normal: no translation, no tilt of the spin axis.
    EXPECT_LT(norm(q.v[0] - Vec3{0.0, 0.0, q.v[0].z}), 1e-9);
    EXPECT_LT(std::hypot(q.w[0].x, q.w[0].y), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Law, TwistingFriction, ::testing::Values(NormalLaw::Linear, NormalLaw::Hertz),
                         [](const ::testing::TestParamInfo<NormalLaw>& param_info) {
                           return std::string(law_name(param_info.param));
                         });

}  // namespace
}  // namespace demfem
