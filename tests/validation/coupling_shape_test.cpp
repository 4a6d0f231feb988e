// Spheres against rigid convex shapes (*DEMFEM_RIGID_SHAPE: a box or a
// cylinder moving with a rigid part) through the DE-to-surface coupling: the
// static load, Chung & Ooi (2011) test 2 on a box face, and momentum through
// an impact on a free rigid body.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/coupled_run.hpp"

namespace demfem {
namespace {

using coupling::CouplingDefinition;
using test::CoupledRun;

constexpr double kG = 9.81;

// A rigid part: a closed box of shells (its mass and inertia) [-0.1, 0.1]^2 x
// [-0.2, 0], with a shape of the same box or a vertical cylinder (r 0.1,
// length 0.2) under z = 0. Fixed (CON1 = CON2 = 7) or free.
fem::Model rigid_part_with_shape(fem::RigidShape::Kind kind, bool fixed) {
  fem::Model m;
  const int32_t mi =
      m.add_material(fixed ? test::held_rigid(1, 7850.0, 1e15, 0.3) : test::rigid(1, 7850.0, 1e15, 0.3));
  const int32_t part = m.add_part(test::part(1, mi, fem::Formulation::BelytschkoTsay));
  test::add_box(m, part, 0.2, 2, 1e-3, {-0.1, -0.1, -0.2});
  fem::RigidShape sh;
  sh.part = part;
  sh.kind = kind;
  sh.centre = {0.0, 0.0, -0.1};
  sh.size = {0.2, 0.2, 0.2};
  sh.radius = 0.1;
  sh.length = 0.2;
  m.shapes.push_back(sh);
  return m;
}

Model sphere_model(NormalLaw law, double density, double youngs, double poisson) {
  Model m = test::one_material(density, youngs, poisson);
  m.de.law = law;
  m.de.cor = 1.0;
  return m;
}

TEST(CouplingShape, SphereOnABoxOrACylinderCarriesExactlyItsWeight) {
  for (auto kind : {fem::RigidShape::Kind::Box, fem::RigidShape::Kind::Cylinder}) {
    Model m = sphere_model(NormalLaw::Linear, 2500.0, 1e7, 0.3);
    Loading dem_loading;
    dem_loading.body_loads.push_back({2, -1, kG});
    Particles p;
    const double r = 5e-3;
    test::add_sphere(p, m, 1, r, {0.03, -0.02, r});
    const double mg = p.mass(0) * kG;
    CouplingDefinition def;
    def.damp = 0.5;
    def.frics = 0.3;
    CoupledRun run(std::move(m), std::move(p), rigid_part_with_shape(kind, true), def, 2e-6,
                   coupling::BroadPhaseKind::FclTree, std::move(dem_loading));
    for (int k = 0; k < 40000; ++k) ASSERT_EQ(run.step(), Status::Ok) << run.coupling->last_error();
    const Vec3 f = run.surface_force();
    std::printf("%s: force on the shape %.12e, m g %.12e, %lld contact(s)\n",
                kind == fem::RigidShape::Kind::Box ? "box" : "cylinder", -f.z, mg,
                static_cast<long long>(run.coupling->contacts()));
    EXPECT_NEAR(-f.z, mg, 1e-9 * mg);
    EXPECT_EQ(run.coupling->contacts(), 1) << "the shape, not its shells, is the surface";
  }
}

// Chung & Ooi (2011) test 2 against the top face of a fixed box shape
// (aluminium sphere, R = 0.1 m, 0.2 m/s, Hertz with E* = E / (1 - nu^2)).
TEST(CouplingShape, ChungOoiTest2OnABoxFace) {
  const double r = 0.1, E = 70e9, nu = 0.33, rho = 2700.0, v0 = 0.2;
  Model m = sphere_model(NormalLaw::Hertz, rho, E, nu);
  Particles p;
  test::add_sphere(p, m, 1, r, {0.0, 0.0, r + 1e-6}, {0.0, 0.0, -v0});
  const double mass = p.mass(0);
  const double e_star = E / (1.0 - nu * nu);
  const double t_c = 2.87 * std::pow(mass * mass / (r * e_star * e_star * v0), 0.2);
  const double d_max = std::pow(15.0 * mass * v0 * v0 / (16.0 * e_star * std::sqrt(r)), 0.4);
  CoupledRun run(std::move(m), std::move(p), rigid_part_with_shape(fem::RigidShape::Kind::Box, true), {},
                 t_c / 2000.0);
  double t_in = -1.0, t_out = -1.0, peak = 0.0;
  for (int k = 0; k < 10000 && t_out < 0.0; ++k) {
    ASSERT_EQ(run.step(), Status::Ok);
    const double overlap = r - run.dem->particles().x[0].z;
    if (overlap > 0.0 && t_in < 0.0) t_in = run.dem->time();
    if (overlap <= 0.0 && t_in >= 0.0) t_out = run.dem->time();
    peak = std::max(peak, overlap);
  }
  ASSERT_GT(t_out, 0.0);
  std::printf("box face: contact time %.3f %%, peak overlap %.3f %% from Hertz\n",
              100.0 * ((t_out - t_in) / t_c - 1.0), 100.0 * (peak / d_max - 1.0));
  EXPECT_NEAR((t_out - t_in) / t_c, 1.0, 0.02);
  EXPECT_NEAR(peak / d_max, 1.0, 0.02);
}

TEST(CouplingShape, MomentumIsConservedThroughAnImpactOnAFreeRigidBody) {
  for (auto kind : {fem::RigidShape::Kind::Box, fem::RigidShape::Kind::Cylinder}) {
    Model m = sphere_model(NormalLaw::Linear, 7850.0, 2e9, 0.3);
    const double r = 0.02;
    Particles p;
    // Off-centre and oblique, with spin and friction, so the body turns too.
    test::add_sphere(p, m, 1, r, {0.07, 0.03, r + 1e-3}, {-0.5, 0.2, -3.0}, {10.0, -5.0, 3.0});
    CouplingDefinition def;
    def.frics = 0.4;
    def.fricd = 0.05;
    def.damp = 0.2;
    CoupledRun run(std::move(m), std::move(p), rigid_part_with_shape(kind, false), def, 5e-6);
    auto momentum = [&] {
      const fem::RigidBody& b = run.fem->rigid_bodies()[0];
      return run.dem->particles().mass(0) * run.dem->particles().v[0] + b.mass() * b.velocity();
    };
    ASSERT_EQ(run.step(), Status::Ok);
    const Vec3 p0 = momentum();
    int touched = 0;
    double worst = 0.0;
    for (int k = 0; k < 4000; ++k) {
      ASSERT_EQ(run.step(), Status::Ok);
      touched += run.coupling->contacts() > 0;
      worst = std::max(worst, norm(momentum() - p0) / norm(p0));
    }
    const double spin = norm(run.fem->rigid_bodies()[0].angular_velocity());
    std::printf("%s: %d contact steps, worst momentum change %.2e, body spin after %.3e rad/s\n",
                kind == fem::RigidShape::Kind::Box ? "box" : "cylinder", touched, worst, spin);
    EXPECT_GT(touched, 10);
    EXPECT_LT(worst, 1e-13);
    EXPECT_GT(spin, 0.0) << "the off-centre, frictional hit turns the body";
  }
}

}  // namespace
}  // namespace demfem
