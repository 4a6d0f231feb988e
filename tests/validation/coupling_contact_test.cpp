// The contact bookkeeping of the DE-to-surface coupling: one contact per
// smooth patch (a shared edge, a vertex of 6 triangles), no force jump when a
// sphere rolls from one triangle to the next, momentum conserved to
// round-off through an impact on a free membrane, and no missed contact for a
// fast sphere hitting a thin moving shell.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/coupled_run.hpp"

namespace demfem {
namespace {

using coupling::CouplingDefinition;
using test::CoupledRun;
using test::kPlateHalfThickness;

constexpr double kG = 9.81;

Model sphere_model(double youngs = 1e7) {
  Model m = test::one_material(2500.0, youngs, 0.3);
  m.de.law = NormalLaw::Linear;
  return m;
}

TEST(CouplingContact, RollingAcrossASharedEdgeHasNoForceJump) {
  // Two coplanar triangles (a unit square split along its diagonal), a
  // sphere resting on it and rolling across the diagonal.
  Model m = sphere_model();
  Loading dem_loading;
  dem_loading.body_loads.push_back({2, -1, kG});
  const double r = 5e-3;
  Particles p;
  // Rolling without slip along +y (w_x = -v / r), 2 cm below the diagonal y = x.
  const double v = 0.3;
  test::add_sphere(p, m, 1, r, {0.1, 0.08, r + kPlateHalfThickness}, {0.0, v, 0.0}, {-v / r, 0.0, 0.0});
  CouplingDefinition def;
  def.frics = 0.5;
  def.damp = 0.5;
  CoupledRun run(std::move(m), std::move(p), test::fixed_rigid_plate(1.0, 1, 0.0, true), def, 5e-6,
                 coupling::BroadPhaseKind::FclTree, std::move(dem_loading));
  const double mg = run.dem->particles().mass(0) * kG;
  // Settle the normal contact first (1 ms), then watch the crossing.
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(run.step(), Status::Ok);
  Vec3 prev = run.surface_force();
  double worst_jump = 0.0;
  ASSERT_LT(run.dem->particles().x[0].y, run.dem->particles().x[0].x) << "starts on the first triangle";
  for (int k = 0; k < 40000; ++k) {
    ASSERT_EQ(run.step(), Status::Ok);
    ASSERT_EQ(run.coupling->contacts(), 1)
        << "one contact, also over the shared edge, t = " << run.dem->time();
    const Vec3 f = run.surface_force();
    worst_jump = std::max(worst_jump, norm(f - prev));
    prev = f;
  }
  // The diagonal of the square runs from (-0.5, -0.5) to (0.5, 0.5) in the
  // plate's centred frame: the sphere started below it and ended above.
  const Vec3 x = run.dem->particles().x[0];
  std::printf("shared edge: worst step-to-step change of the contact force %.3e of m g\n", worst_jump / mg);
  EXPECT_GT(x.y, x.x) << "ends on the second triangle";
  EXPECT_LT(worst_jump, 1e-3 * mg);
}

TEST(CouplingContact, SlidingOverAVertexOfSixTrianglesGivesOneContact) {
  // A hexagonal fan of 6 triangles around a centre node.
  fem::Model fm;
  fem::Material mat = test::rigid(1, 7850.0, 1e15, 0.3);
  mat.cmo = 1;
  mat.con1 = 7;
  mat.con2 = 7;
  const int32_t mi = fm.add_material(mat);
  const int32_t part = fm.add_part(test::part(1, mi, fem::Formulation::BelytschkoTsay));
  const int32_t c = fm.add_node(1, {0.0, 0.0, 0.0});
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    fm.add_node(k + 2, {0.1 * std::cos(a), 0.1 * std::sin(a), 0.0});
  }
  for (int k = 0; k < 6; ++k)
    fm.add_shell(k + 1, part,
                 {c, static_cast<int32_t>(1 + k), static_cast<int32_t>(1 + (k + 1) % 6),
                  static_cast<int32_t>(1 + (k + 1) % 6)},
                 1e-3);
  Model m = sphere_model();
  Loading dem_loading;
  dem_loading.body_loads.push_back({2, -1, kG});
  const double r = 5e-3;
  Particles p;
  test::add_sphere(p, m, 1, r, {-0.02, 0.0, r + 5e-4}, {0.8, 0.0, 0.0});  // the fan's shells are 1 mm
  CouplingDefinition def;  // frictionless: it slides straight over the centre vertex
  def.damp = 0.5;
  CoupledRun run(std::move(m), std::move(p), std::move(fm), def, 5e-6, coupling::BroadPhaseKind::FclTree,
                 std::move(dem_loading), {}, {});
  int most = 0;
  for (int k = 0; k < 20000; ++k) {
    ASSERT_EQ(run.step(), Status::Ok);
    most = std::max<int>(most, static_cast<int>(run.coupling->contacts()));
  }
  EXPECT_GT(run.dem->particles().x[0].x, 0.02) << "it went over the vertex";
  EXPECT_EQ(most, 1);
}

TEST(CouplingContact, MomentumIsConservedThroughAnImpactOnAFreeMembrane) {
  // A free membrane (no constraints, no gravity) hit by a sphere: the total
  // momentum of spheres and nodes is that of the sphere before, to round-off
  // (leapfrog: the half-step momenta change by dt times the sum of forces,
  // which are equal and opposite).
  fem::Model fm;
  const int32_t mi = fm.add_material(test::elastic(1, 1000.0, 1e6, 0.3));
  const int32_t part = fm.add_part(test::part(1, mi, fem::Formulation::Membrane));
  test::add_plate(fm, part, 0.1, 0.1, 8, 8, 1e-3);
  Model m = sphere_model();
  const double r = 5e-3;
  Particles p;
  test::add_sphere(p, m, 1, r, {0.052, 0.047, r + 1e-3}, {0.3, -0.1, -2.0}, {5.0, 3.0, -1.0});
  CouplingDefinition def;
  def.frics = 0.4;
  def.fricd = 0.1;
  def.damp = 0.2;
  CoupledRun run(std::move(m), std::move(p), std::move(fm), def, 2e-6);
  auto momentum = [&] {
    Vec3 total = run.dem->particles().mass(0) * run.dem->particles().v[0];
    for (size_t i = 0; i < run.fem->nodes(); ++i)
      total += run.fem->nodal_mass()[i] * run.fem->velocities()[i];
    return total;
  };
  ASSERT_EQ(run.step(), Status::Ok);  // v holds half steps from here on
  const Vec3 p0 = momentum();
  int touched = 0;
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    ASSERT_EQ(run.step(), Status::Ok);
    touched += run.coupling->contacts() > 0;
    worst = std::max(worst, norm(momentum() - p0) / norm(p0));
  }
  // The structure's own balance: the sphere's work on it is its external work.
  const fem::FemEnergies e = run.fem->energies();
  const double balance = std::abs(e.internal + e.kinetic + e.damping - e.external) / e.external;
  std::printf("membrane impact: %d contact steps, worst momentum change %.2e, FE energy balance %.2e\n",
              touched, worst, balance);
  EXPECT_GT(touched, 10);
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(balance, 0.01);
}

// A rigid plate 0.1 m square, 0.1 mm thick, of 4 x 4 quads, driven up at
// `speed` (its other degrees of freedom held); the curve goes to `loading`.
fem::Model rising_plate(double speed, Loading& loading) {
  fem::Model fm;
  const int32_t mi = fm.add_material(test::rigid(1, 7850.0, 1e15, 0.3));
  const int32_t part = fm.add_part(test::part(1, mi, fem::Formulation::BelytschkoTsay));
  test::add_plate(fm, part, 0.1, 0.1, 4, 4, 1e-4);
  fem::PrescribedMotion up;
  up.rigid_part = part;
  up.dof = 3;
  up.vad = 0;
  loading.curves.push_back(test::curve(1, {0.0, 1.0}, {speed, speed}));
  up.curve = static_cast<int>(loading.curves.size()) - 1;
  fm.motions.push_back(up);
  for (int dof : {1, 2, 5, 6, 7}) {
    fem::PrescribedMotion hold = up;
    hold.dof = dof;
    hold.scale = 0.0;
    fm.motions.push_back(hold);
  }
  return fm;
}

TEST(CouplingContact, FastSphereNeverMissesAThinMovingShell) {
  // A rigid plate 0.1 mm thick moving up at 5 m/s, a sphere falling onto it
  // at 20 m/s: it must bounce, not tunnel, whatever BSORT says (the search
  // comes early when anything may have moved half the margin).
  for (coupling::BroadPhaseKind kind : {coupling::BroadPhaseKind::FclTree, coupling::BroadPhaseKind::Grid}) {
    Loading fem_loading;
    fem::Model fm = rising_plate(5.0, fem_loading);
    // Stiff enough that the contact stops it within a fraction of its radius
    // (kn = NORMK k r = 8e5 N/m: 0.1 mm at 25 m/s), with 15 steps per contact.
    Model m = sphere_model(1e11);
    const double r = 1e-3;
    Particles p;
    test::add_sphere(p, m, 1, r, {0.05, 0.05, 0.02}, {0.0, 0.0, -20.0});
    CouplingDefinition def;
    def.bsort = 100000;
    def.damp = 0.1;
    CoupledRun run(std::move(m), std::move(p), std::move(fm), def, 2e-7, kind, {}, std::move(fem_loading),
                   {});
    for (int k = 0; k < 6000; ++k) ASSERT_EQ(run.step(), Status::Ok);
    const double plate_z = run.fem->rigid_bodies()[0].centre().z;
    const Particles& q = run.dem->particles();
    EXPECT_GT(q.x[0].z, plate_z) << "the sphere tunnelled through the shell";
    EXPECT_GT(q.v[0].z, 5.0) << "it bounced off the rising plate";
    EXPECT_GT(run.coupling->searches(), 1);
  }
}

TEST(CouplingContact, AMovingSurfaceIsSearchedAgainEveryBsortSteps) {
  // A plate creeping up at 1 mm/s, far too slowly to reach half the margin in
  // 1000 steps of 1e-6 s: its bound is reset by a search every BSORT = 100
  // steps all the same (a still plate is not: the test above).
  for (coupling::BroadPhaseKind kind : {coupling::BroadPhaseKind::FclTree, coupling::BroadPhaseKind::Grid}) {
    Loading fem_loading;
    fem::Model fm = rising_plate(1e-3, fem_loading);
    Model m = sphere_model(1e9);
    Particles p;
    test::add_sphere(p, m, 1, 1e-3, {0.05, 0.05, 1.2e-3});
    CouplingDefinition def;
    def.bsort = 100;
    CoupledRun run(std::move(m), std::move(p), std::move(fm), def, 1e-6, kind, {}, std::move(fem_loading),
                   {});
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(run.step(), Status::Ok);
    EXPECT_GE(run.coupling->searches(), 10);
    EXPECT_LE(run.coupling->searches(), 12);
  }
}

TEST(CouplingContact, AFastSphereIsLookedUpAloneAndStillBounces) {
  // A sphere resting on a fixed plate of 20 x 20 quads and another falling
  // onto it from 2 cm at 5 m/s (a hopper's outflow beside its bulk): the fast
  // one outruns half the margin every few steps and is looked up again on
  // its own; the slow one keeps its candidates and its contact, and the plate
  // is never searched again for every sphere: it stays still, so BSORT's
  // periodic search (100 steps, 200 times over) has nothing to refresh.
  for (coupling::BroadPhaseKind kind : {coupling::BroadPhaseKind::FclTree, coupling::BroadPhaseKind::Grid}) {
    Model m = sphere_model(1e9);
    Loading dem_loading;
    dem_loading.body_loads.push_back({2, -1, kG});
    const double r = 1e-3;
    Particles p;
    test::add_sphere(p, m, 1, r, {-0.2, 0.0, r + kPlateHalfThickness});
    test::add_sphere(p, m, 2, r, {0.2, 0.0, 0.02}, {0.0, 0.0, -5.0});
    CouplingDefinition def;
    def.bsort = 100;
    def.damp = 0.2;
    CoupledRun run(std::move(m), std::move(p), test::fixed_rigid_plate(1.0, 20), def, 1e-6, kind,
                   std::move(dem_loading));
    const double mg = run.dem->particles().mass(0) * kG;
    double lowest = 1.0, up = 0.0;
    for (int k = 0; k < 20000; ++k) {
      ASSERT_EQ(run.step(), Status::Ok);
      const Particles& q = run.dem->particles();
      const size_t fast = q.id[0] == 2 ? 0 : 1;
      lowest = std::min(lowest, q.x[fast].z);
      up = std::max(up, q.v[fast].z);
    }
    EXPECT_GT(lowest, kPlateHalfThickness) << "the fast sphere went through the plate";
    EXPECT_GT(up, 1.0) << "it bounced";
    EXPECT_EQ(run.coupling->searches(), 1) << "the slow sphere's candidates were searched again";
    // 5 m/s for 20 mm and back in 1e-6 s steps, a margin of 0.4 r: about a
    // hundred lookups of the fast sphere.
    EXPECT_GT(run.coupling->requeries(), 50);
    EXPECT_LT(run.coupling->requeries(), 1000);
    // The resting sphere carries its weight (the bouncing one, its own).
    run.step();
    EXPECT_EQ(run.coupling->contacts(), 1);
    EXPECT_NEAR(norm(run.surface_force()), mg, 1e-3 * mg);
  }
}

// A rigid plate of 4 x 4 quads, 1 mm thick, held still either by its
// constraints (CMO = 1, CON1 = CON2 = 7: anchored, the step and the coupling
// skip it) or by prescribed motions of speed 0 in all six components (not
// anchored: its reactions are kept and their work counted, all zero).
bool same_bits(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

fem::Model held_plate(bool anchored, Loading& loading) {
  fem::Model fm;
  const fem::Material mat =
      anchored ? test::held_rigid(1, 7850.0, 1e15, 0.3) : test::rigid(1, 7850.0, 1e15, 0.3);
  const int32_t part = fm.add_part(test::part(1, fm.add_material(mat), fem::Formulation::BelytschkoTsay));
  test::add_plate(fm, part, 0.1, 0.1, 4, 4, 2.0 * kPlateHalfThickness);
  if (!anchored) {
    loading.curves.push_back(test::curve(1, {0.0, 1.0}, {0.0, 0.0}));
    for (int dof : {1, 2, 3, 5, 6, 7}) {
      fem::PrescribedMotion hold;
      hold.rigid_part = part;
      hold.dof = dof;
      hold.vad = 0;
      hold.curve = 0;
      fm.motions.push_back(hold);
    }
  }
  return fm;
}

TEST(CouplingContact, AnAnchoredSurfaceGivesTheBitsOfOneHeldByPrescribedMotion) {
  // A sphere thrown onto the plate (it bounces, then slides and rolls with
  // friction) across a shared edge: on the anchored plate the coupling keeps
  // no reactions and skips the surface's velocity, inverse mass and power;
  // on the held one it computes them (all zero). The spheres' states and the
  // forces on the plate must be the same bits step by step.
  auto run_on = [](bool anchored) {
    Loading fem_loading;
    fem::Model fm = held_plate(anchored, fem_loading);
    Model m = sphere_model(1e9);
    Loading dem_loading;
    dem_loading.body_loads.push_back({2, -1, kG});
    Particles p;
    test::add_sphere(p, m, 1, 1e-3, {0.04, 0.055, 1.6e-3}, {0.4, 0.05, -0.05});
    CouplingDefinition def;
    def.frics = 0.4;
    def.damp = 0.2;
    return CoupledRun(std::move(m), std::move(p), std::move(fm), def, 1e-6, coupling::BroadPhaseKind::FclTree,
                      std::move(dem_loading), std::move(fem_loading));
  };
  CoupledRun anchored = run_on(true), held = run_on(false);
  int touching = 0;
  for (int k = 0; k < 40000; ++k) {
    ASSERT_EQ(anchored.step(), Status::Ok);
    ASSERT_EQ(held.step(), Status::Ok);
    const Particles &a = anchored.dem->particles(), &b = held.dem->particles();
    ASSERT_TRUE(same_bits(a.x[0], b.x[0]) && same_bits(a.v[0], b.v[0]) && same_bits(a.w[0], b.w[0]))
        << "step " << k;
    ASSERT_TRUE(same_bits(anchored.surface_force(), held.surface_force())) << "step " << k;
    touching += anchored.coupling->contacts() > 0;
  }
  EXPECT_GT(touching, 20000) << "the sphere rests and slides on the plate most of the run";
  EXPECT_GT(anchored.dem->particles().x[0].x, 0.05) << "it crossed the plate's middle (a shared edge)";
  EXPECT_EQ(anchored.coupling->work_on_surface(), 0.0);
  EXPECT_EQ(held.coupling->work_on_surface(), 0.0);
}

}  // namespace
}  // namespace demfem
