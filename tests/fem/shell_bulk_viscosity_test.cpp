// Checks the shells' bulk viscosity (fem/src/shell_bt.cpp, *CONTROL_BULK_VISCOSITY
// TYPE = -2): the pressure q = rho l (Q1 l ev^2 - Q2 c ev) while an element
// shrinks, none while it grows, and the stable step's factor. (Its use, the
// ringing behind a hammer's front: tests/validation/pile_wave_test.cpp.)
#include "demfem/fem/shell_bt.hpp"
#include "fem/shell_support.hpp"

namespace demfem::fem {
namespace {

// One unit square in the plane z = 0 (l = sqrt(A) = 1), its nodes moving
// radially at `rate` (v = rate (x - centre)): the in-plane trace of the
// strain rate is 2 rate.
ShellBlock square_block(BulkViscosity bv, const Nodes& n) {
  return ShellBlock(block({{0, 1, 2, 3}}), elastic(), section(), hourglass(4, 0.0), n.x0.data(), bv);
}

Nodes moving(double rate, double dt) {
  Nodes n({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  for (size_t i = 0; i < 4; ++i) {
    n.v[i] = rate * (n.x0[i] - Vec3{0.5, 0.5, 0.0});
    n.x[i] = n.x0[i] + dt * n.v[i];
  }
  return n;
}

BulkViscosity on(double q1 = 1.5, double q2 = 0.06) {
  BulkViscosity bv;
  bv.shells = true;
  bv.q1 = q1;
  bv.q2 = q2;
  return bv;
}

TEST(ShellBulkViscosity, PressureWhileTheElementShrinks) {
  const double rate = -50.0, dt = 1e-7;  // 1/s: a steep front's rate
  Nodes a = moving(rate, dt), b = moving(rate, dt);
  ShellBlock plain = square_block({}, a), viscous = square_block(on(), b);
  ForceTotals ta, tb;
  ASSERT_TRUE(forces(plain, a, dt, ta));
  ASSERT_TRUE(forces(viscous, b, dt, tb));
  // q on the in-plane resultants: nx, ny lowered by q t, the nodes pushed
  // out along A b (node 1 at the origin: -(1/2, 1/2)).
  const double c = std::sqrt(kE / (kRho * (1.0 - kNu * kNu)));
  // The square at x, where the forces are: its side (l) has shrunk by
  // rate dt, and the same nodal velocities are a rate of 2 rate / side.
  const double side = 1.0 + rate * dt;
  const double ev = (1.0 - 2.0 * kNu) / (1.0 - kNu) * 2.0 * rate / side;
  const double q = kRho * side * (1.5 * side * ev * ev - 0.06 * c * ev);
  ASSERT_GT(q, 0.0);
  const double h = 0.5 * side;
  const double expect[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(b.f[i].x - a.f[i].x, expect[i][0] * q * kT, 1e-9 * q * kT) << i;
    EXPECT_NEAR(b.f[i].y - a.f[i].y, expect[i][1] * q * kT, 1e-9 * q * kT) << i;
    EXPECT_EQ(b.f[i].z, a.f[i].z) << i;
  }
  // Dissipative: its power q t A (2 rate) is taken from the motion.
  const double power = q * kT * side * side * (2.0 * rate / side);  // q t A (trace)
  EXPECT_NEAR(tb.internal_power - ta.internal_power, power, -1e-9 * power);
}

TEST(ShellBulkViscosity, NoneWhileTheElementGrows) {
  const double rate = 50.0, dt = 1e-7;
  Nodes a = moving(rate, dt), b = moving(rate, dt);
  ShellBlock plain = square_block({}, a), viscous = square_block(on(), b);
  ForceTotals ta, tb;
  ASSERT_TRUE(forces(plain, a, dt, ta));
  ASSERT_TRUE(forces(viscous, b, dt, tb));
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(b.f[i].x, a.f[i].x) << i;
    EXPECT_EQ(b.f[i].y, a.f[i].y) << i;
  }
  EXPECT_EQ(tb.internal_power, ta.internal_power);
}

TEST(ShellBulkViscosity, StableStepTakesTheLinearTermsDamping) {
  const Nodes n = moving(0.0, 0.0);
  const ShellBlock plain = square_block({}, n), viscous = square_block(on(1.5, 0.06), n),
                   strong = square_block(on(0.0, 0.5), n);
  const double dt = plain.stable_time_step(n.x.data());
  EXPECT_NEAR(viscous.stable_time_step(n.x.data()), dt / (0.06 + std::sqrt(1.0 + 0.06 * 0.06)), 1e-15 * dt);
  EXPECT_NEAR(strong.stable_time_step(n.x.data()), dt / (0.5 + std::sqrt(1.25)), 1e-15 * dt);
}

TEST(ShellBulkViscosity, BadCoefficientsAreRefusedNamingTheElement) {
  const Nodes n = moving(0.0, 0.0);
  for (double bad : {-0.1, std::nan("")}) {
    try {
      square_block(on(bad, 0.06), n);
      ADD_FAILURE() << "Q1 = " << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("element 11"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("Q1"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace demfem::fem
