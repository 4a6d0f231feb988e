// Checks the servo (world/servo.hpp, world/src/servo.cpp): a rigid platen
// driven onto a sphere that rests on a floor, to a target contact force.
// With the linear law at NORMK < 0 every contact has the stiffness K, the
// platen feels the two contacts in series (K / 2), and the loop
//   v = GAIN (F - F_T),  dF/dt = -(K / 2) v
// closes as F = F_T (1 - exp(-t / tau)), tau = 2 / (GAIN K), from contact:
// the documented rule for choosing GAIN. Measured against it: F at one tau
// after contact, the force and the platen's height after ten (where both
// springs hold F_T / K), the travel at VMAX before contact, a target that
// follows a curve, and the refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "demfem/world/world.hpp"
#include "support/builders.hpp"
#include "support/fem_builders.hpp"
#include "support/thrown.hpp"

namespace demfem::world {
namespace {

constexpr double kR = 5e-3, kRho = 2500.0, kK = 1e4, kGap = 1e-4, kForce = 1.0;
constexpr double kTau = 0.02;  // 1 / (GAIN K / 2)
constexpr double kGain = 2.0 / (kK * kTau);

// The sphere on the floor z = 0; a rigid 4 x 4 cm plate of zero thickness
// kGap above it, free along z only; the servo on z with target +kForce
// (the sphere pushes the plate up).
WorldModel platen_on_sphere(double vmax) {
  WorldModel m;
  m.dem = test::one_material(kRho, 1e7, 0.3);
  m.dem.de.normk = -kK;
  m.dem.de.ndamp = 0.5;
  PlanarWall floor;
  floor.normal = {0, 0, 1};
  m.dem.walls.push_back(floor);
  test::add_sphere(m.spheres, m.dem, 1, kR, {0, 0, kR});
  fem::Material mat = test::rigid(1, 7850.0);
  mat.cmo = 1;
  mat.con1 = 4;  // x and y fixed
  mat.con2 = 7;  // no rotation
  const int32_t mi = m.fem.add_material(mat);
  const int32_t part = m.fem.add_part(test::part(100, mi, fem::Formulation::BelytschkoTsay));
  test::add_plate(m.fem, part, 0.04, 0.04, 2, 2, 1e-3, 1001);
  for (Vec3& x : m.fem.x0) x = {x.x - 0.02, x.y - 0.02, 2 * kR + kGap};
  coupling::CouplingDefinition c;
  c.damp = 0.5;
  c.sft = 0.0;  // the plate's contact face is its mid-plane
  c.spheres = {1};
  c.surface_parts = {part};
  m.couplings.push_back(c);
  ServoDefinition s;
  s.part = part;
  s.part_id = 100;
  s.dof = 3;
  s.scale = kForce;
  s.gain = kGain;
  s.vmax = vmax;
  m.servos.push_back(s);
  m.time.end_time = 1.0;
  return m;
}

double plate_z(const World& w) { return w.fem()->positions()[0].z; }

TEST(Servo, ClosesOnTheTargetForceAsTheFirstOrderLoop) {
  World w(platen_on_sphere(1.0));  // VMAX above GAIN F_T: never the limit here
  const double dt = w.dt();
  // To contact: GAIN F_T toward the sphere.
  while (w.servo_force(0) == 0.0) ASSERT_EQ(w.step(), Status::Ok);
  const double t_contact = w.time();
  EXPECT_NEAR(t_contact, kGap / (kGain * kForce), 2 * dt);
  while (w.time() < t_contact + kTau) ASSERT_EQ(w.step(), Status::Ok);
  EXPECT_NEAR(w.servo_force(0) / kForce, 1.0 - std::exp(-1.0), 0.01);
  while (w.time() < t_contact + 10 * kTau) ASSERT_EQ(w.step(), Status::Ok);
  EXPECT_NEAR(w.servo_force(0) / kForce, 1.0, 1e-3);
  // Both springs hold F_T: the plate sits 2 F_T / K below the sphere's top.
  EXPECT_NEAR((2 * kR - plate_z(w)) / (2 * kForce / kK), 1.0, 2e-3);
  EXPECT_NEAR(w.servo_velocity(0), 0.0, 1e-3 * kGain * kForce);
  // The servo's work is the prescribed motion's: the springs hold
  // F_T^2 / K of it, the dashpots took the rest, none came from nowhere.
  // (The springs' energy is that of the last energy step, at most
  // kEnergyCheckSteps old: here the force was already F_T within 1e-4.)
  const EnergyBalance b = w.energy_balance();
  EXPECT_GT(b.external, kForce * kForce / kK);
  EXPECT_NEAR(b.elastic, kForce * kForce / kK, 2e-3 * kForce * kForce / kK);
  EXPECT_GT(b.dissipated(), -1e-3 * b.external);
}

TEST(Servo, TravelsAtVmaxUntilTheForceComes) {
  const double vmax = 2e-3;  // below GAIN F_T = 0.01
  World w(platen_on_sphere(vmax));
  for (int k = 0; k < 200; ++k) ASSERT_EQ(w.step(), Status::Ok);
  ASSERT_EQ(w.servo_force(0), 0.0);
  EXPECT_NEAR(plate_z(w), 2 * kR + kGap - vmax * w.time(), 1e-12);
  EXPECT_DOUBLE_EQ(w.servo_velocity(0), -vmax);
}

TEST(Servo, FollowsATargetCurve) {
  WorldModel m = platen_on_sphere(1.0);
  // F_T 1 N to t = 0.1 s, then 3 N.
  m.loading.curves.push_back(test::curve(7, {0.0, 0.1, 0.1 + 1e-9, 10.0}, {1.0, 1.0, 3.0, 3.0}));
  m.servos[0].curve = 0;
  World w(std::move(m));
  while (w.time() < 0.1 + 10 * kTau) ASSERT_EQ(w.step(), Status::Ok);
  EXPECT_NEAR(w.servo_force(0) / (3 * kForce), 1.0, 1e-3);
  EXPECT_NEAR((2 * kR - plate_z(w)) / (2 * 3 * kForce / kK), 1.0, 2e-3);
}

TEST(Servo, BadDefinitionsAreRefusedNamingThePart) {
  auto refused = [](WorldModel m) { return test::thrown_message([&] { World w(std::move(m)); }); };
  auto has = [](const std::string& msg, const std::string& part) {
    const bool found = msg.find(part) != std::string::npos;
    if (!found) ADD_FAILURE() << msg;
    return found;
  };
  WorldModel m = platen_on_sphere(1.0);
  m.servos[0].gain = 0.0;
  EXPECT_TRUE(has(refused(m), "*DEMFEM_SERVO of part 100: field GAIN must be positive"));
  m = platen_on_sphere(1.0);
  m.servos[0].vmax = -1.0;
  EXPECT_TRUE(has(refused(m), "field VMAX must be positive"));
  m = platen_on_sphere(1.0);
  m.servos[0].dof = 5;
  EXPECT_TRUE(has(refused(m), "field DOF must be 1, 2 or 3"));
  m = platen_on_sphere(1.0);
  m.couplings.clear();
  EXPECT_TRUE(has(refused(m), "the part is the surface of no *DEFINE_DE_TO_SURFACE_COUPLING"));
  m = platen_on_sphere(1.0);
  fem::PrescribedMotion pm;
  pm.rigid_part = 0;
  pm.dof = 3;
  m.fem.motions.push_back(pm);
  EXPECT_TRUE(has(refused(m), "also a *BOUNDARY_PRESCRIBED_MOTION_RIGID"));
  m = platen_on_sphere(1.0);
  m.fem.materials[0] = test::elastic(1, 7850.0, 2e11, 0.3);
  EXPECT_TRUE(has(refused(m), "the part is not a *MAT_RIGID part"));
}

}  // namespace
}  // namespace demfem::world
