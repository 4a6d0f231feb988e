// Rigid parts in the FE step loop: free tumbling keeps angular momentum and
// kinetic energy, a falling box follows free fall exactly, prescribed motion
// follows its curve exactly, and the energy balance closes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demfem/fem/structure.hpp"
#include "support/fem_builders.hpp"

namespace demfem {
namespace {

using fem::Formulation;
using fem::Structure;

// A closed steel box, side 0.2 m, 1 mm walls, as one rigid part.
fem::Model rigid_box(int n = 4) {
  fem::Model m;
  const int32_t mat = m.add_material(test::rigid(1, 7850.0));
  const int32_t part = m.add_part(test::part(1, mat, Formulation::BelytschkoTsay));
  test::add_box(m, part, 0.2, n, 1e-3);
  return m;
}

double relative_balance(const fem::FemEnergies& e, double initial_kinetic) {
  const double scale = std::max({std::abs(e.external), initial_kinetic, e.kinetic});
  return std::abs(e.internal + e.kinetic + e.damping - e.external - initial_kinetic) / scale;
}

TEST(FemRigid, FreeTumblingConservesAngularMomentumAndEnergy) {
  fem::Model m = rigid_box();
  // An oblong box so that the three principal moments differ: stretch it.
  for (Vec3& x : m.x0) {
    x.y *= 1.5;
    x.z *= 0.6;
  }
  // Walls 0.2 x 0.3 x 0.12: the moments order I_y < I_x < I_z, so a spin
  // about x is about the intermediate axis: the unstable tumble.
  for (Vec3& w : m.w0) w = {20.0, 0.05, 0.05};
  Structure s(std::move(m));
  s.set_time_step(2e-4);  // 1/1500 of the spin period: the step only rigid bodies allow
  ASSERT_EQ(s.rigid_bodies().size(), 1u);
  const Vec3 l0 = s.rigid_bodies()[0].angular_momentum();
  const double ke0 = s.energies().kinetic;
  ASSERT_GT(ke0, 0.0);
  double worst_l = 0.0, worst_ke = 0.0;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
    const Vec3 l = s.rigid_bodies()[0].angular_momentum();
    worst_l = std::max(worst_l, norm(l - l0) / norm(l0));
    worst_ke = std::max(worst_ke, std::abs(s.energies().kinetic - ke0) / ke0);
  }
  // Issue: within 0.1 % over 1e4 steps; the splitting keeps L to round-off.
  EXPECT_LT(worst_l, 1e-12);
  EXPECT_LT(worst_ke, 1e-3);
  std::printf("tumbling box: max |dL|/|L| %.2e, max |dKE|/KE %.2e\n", worst_l, worst_ke);
}

TEST(FemRigid, FallingBoxFollowsFreeFallExactly) {
  fem::Model m = rigid_box();
  Loading loading;
  loading.body_loads.push_back({2, -1, 9.81});
  Structure s(std::move(m), loading);
  s.set_time_step(1e-4);
  const Vec3 c0 = s.rigid_bodies()[0].centre();
  const double e_scale = s.rigid_bodies()[0].mass() * 9.81 * 0.5 * 9.81 * 0.01;  // m g h at t = 0.1
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(s.step(), Status::Ok);
  const double t = s.time();
  // Leapfrog is exact for a constant force.
  EXPECT_NEAR(s.rigid_bodies()[0].centre().z, c0.z - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(s.rigid_bodies()[0].centre().x, c0.x, 1e-15);
  // Every node fell with it.
  for (size_t i = 0; i < s.nodes(); ++i)
    EXPECT_NEAR(s.positions()[i].z, s.model().x0[i].z - 0.5 * 9.81 * t * t, 1e-12);
  const fem::FemEnergies e = s.energies();
  EXPECT_NEAR(e.external, e_scale, 1e-6 * e_scale);
  EXPECT_LT(relative_balance(e, 0.0), 1e-9);
}

TEST(FemRigid, PrescribedDisplacementAndSpinFollowTheirCurves) {
  fem::Model m;
  const int32_t mat = m.add_material(test::rigid(1, 7850.0));
  const int32_t part = m.add_part(test::part(1, mat, Formulation::BelytschkoTsay));
  test::add_plate(m, part, 0.4, 0.2, 4, 2, 2e-3);
  // x displacement: up 5 mm in 0.01 s, hold, back; spin about z at 2 rad/s.
  Loading loading;
  loading.curves.push_back(test::curve(1, {0.0, 0.01, 0.02, 0.03}, {0.0, 5e-3, 5e-3, -1e-3}));
  loading.curves.push_back(test::curve(2, {0.0, 1.0}, {2.0, 2.0}));
  fem::PrescribedMotion dx;
  dx.rigid_part = part;
  dx.dof = 1;
  dx.vad = 2;
  dx.curve = 0;
  m.motions.push_back(dx);
  fem::PrescribedMotion wz = dx;
  wz.dof = 7;
  wz.vad = 0;
  wz.curve = 1;
  m.motions.push_back(wz);
  Structure s(std::move(m), loading);
  s.set_time_step(1e-5);
  const Curve& c = s.loading().curves[0];
  const Vec3 c0 = s.rigid_bodies()[0].centre();
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
    worst = std::max(worst, std::abs(s.rigid_bodies()[0].centre().x - c0.x - c.eval(s.time())));
  }
  // Displacement control: the centre is on the curve at every step.
  EXPECT_LT(worst, 1e-15 + 1e-12 * 5e-3);
  // Spin: the plate's long axis turned by 2 rad/s * t.
  const Vec3 e1 = s.rigid_bodies()[0].point({1.0, 0.0, 0.0}) - s.rigid_bodies()[0].centre();
  EXPECT_NEAR(std::atan2(e1.y, e1.x), 2.0 * s.time(), 1e-9);
}

TEST(FemRigid, CentreOfMassConstraintHoldsTranslation) {
  fem::Model m = rigid_box();
  m.materials[0].cmo = 1;
  m.materials[0].con1 = 7;  // no translation
  m.materials[0].con2 = 4;  // rotation about z only (x and y fixed)
  Loading loading;
  loading.body_loads.push_back({2, -1, 9.81});
  for (Vec3& v : m.v0) v = {1.0, 0.0, 0.0};
  Structure s(std::move(m), loading);
  s.set_time_step(1e-4);
  const Vec3 c0 = s.rigid_bodies()[0].centre();
  for (int k = 0; k < 100; ++k) ASSERT_EQ(s.step(), Status::Ok);
  EXPECT_EQ(norm(s.rigid_bodies()[0].centre() - c0), 0.0);
  EXPECT_EQ(norm(s.rigid_bodies()[0].velocity()), 0.0);
}

}  // namespace
}  // namespace demfem
