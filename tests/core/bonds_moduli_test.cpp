// Checks the moduli bonds of core/src/bonds.cpp (*DEFINE_DE_HBOND): the
// stiffness each bond gets from K and G (3D and plate), breakage at the
// critical energy FRGK / C in tension and FRGS / C in shear with the energy
// released, pre-cracks, PARALLEL contact, the time step bound and the
// errors. The packings' moduli are checked in tests/validation/hbond_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "demfem/base/status.hpp"
#include "demfem/core/bonds.hpp"
#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "support/oscillation.hpp"

namespace demfem {
namespace {

constexpr double kR = 1e-3, kRho = 2500.0, kE = 1e8, kNu = 0.2, kPack = 0.5;
constexpr double kK = kE / (3.0 * (1.0 - 2.0 * kNu)), kG = kE / (2.0 * (1.0 + kNu));

Model moduli_model(double frgk = 0.0, double frgs = 0.0) {
  Model m = test::one_material(kRho, kE, kNu);
  BondDefinition b;
  b.law = BondDefinition::Law::Moduli;
  b.parts = {0};
  b.pack = kPack;
  b.frgk = frgk;
  b.frgs = frgs;
  m.bonds.push_back(b);
  return m;
}

// One bond of length 2r between two spheres, each standing for V = 4/3 pi
// r^3 / PACK: S = (l^2 / 2) / V, C = (l / 2) / V / 2.
double volume() { return 4.0 / 3.0 * std::numbers::pi * kR * kR * kR / kPack; }
double s_pair() { return 0.5 * 4.0 * kR * kR / volume(); }
double c_pair() { return 0.5 * 0.5 * 2.0 * kR / volume(); }
double kn3() { return 9.0 * kK / s_pair(); }

TEST(ModuliBonds, ReachBondsEverySphereWithinBondr) {
  // A row at spacing 2.2 r: BONDR 1.05 bonds none, 1.15 the neighbours, 2.25 the next ones too.
  for (const auto& [bondr, expected] : {std::pair{1.05, 0u}, std::pair{1.15, 4u}, std::pair{2.25, 7u}}) {
    Model m = moduli_model();
    m.bonds[0].bondr = bondr;
    Particles p;
    for (int i = 0; i < 5; ++i) test::add_sphere(p, m, i + 1, kR, {2.2 * kR * i, 0, 0});
    Bonds b;
    b.form(m, p);
    EXPECT_EQ(b.size(), expected) << "BONDR " << bondr;
  }
}

TEST(ModuliBonds, AxialPeriodIsThatOfKnFromTheBulkModulus) {
  // kn = 9 K / S: T = 2 pi sqrt(m* / kn).
  Model m = moduli_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {-0.01, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0}, {0.01, 0, 0});
  Simulation sim(m, p, {}, test::fixed_step(1e-8));
  const double m_eff = 0.5 * test::sphere_mass(kR, kRho);
  const double expected = 2.0 * std::numbers::pi * std::sqrt(m_eff / kn3());
  const double t = test::period(
      sim, [](const Simulation& s) { return s.particles().v[1].x - s.particles().v[0].x; }, 200000);
  EXPECT_NEAR(t, expected, 1e-3 * expected);
  EXPECT_EQ(sim.contacts(), 0);
}

TEST(ModuliBonds, PlateBondsFollowPlaneStress) {
  // IDIM 2: V = pi r^2 t / PACK, lambda' = 2 G nu / (1 - nu), kn = 4 (lambda' + G) / S.
  Model m = moduli_model();
  m.bonds[0].dim = 2;
  m.bonds[0].thick = 5e-4;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {-0.01, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0}, {0.01, 0, 0});
  Simulation sim(m, p, {}, test::fixed_step(1e-8));
  const double v = std::numbers::pi * kR * kR * 5e-4 / kPack, sp = 0.5 * 4.0 * kR * kR / v;
  const double lambda = 2.0 * kG * kNu / (1.0 - kNu), kn = 4.0 * (lambda + kG) / sp;
  const double m_eff = 0.5 * test::sphere_mass(kR, kRho);
  const double expected = 2.0 * std::numbers::pi * std::sqrt(m_eff / kn);
  const double t = test::period(
      sim, [](const Simulation& s) { return s.particles().v[1].x - s.particles().v[0].x; }, 200000);
  EXPECT_NEAR(t, expected, 1e-3 * expected);
}

TEST(ModuliBonds, BreaksInTensionAtTheCriticalEnergy) {
  // kn dd^2 / 2 = FRGK / C at break; that energy is released.
  // (1e-3 of the stretch per step at 0.1 m/s.)
  const double frgk = 2e-3;
  Model m = moduli_model(frgk);
  const TimeControl step = test::fixed_step(1e-9);
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {-0.1, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0}, {0.1, 0, 0});
  Simulation sim(m, p, {}, step);
  while (sim.bonds().stats().broken == 0 && sim.time() < 1e-2) ASSERT_EQ(sim.step(), Status::Ok);
  ASSERT_EQ(sim.bonds().stats().broken, 1);
  const double energy = frgk / c_pair(), stretch = std::sqrt(2.0 * energy / kn3());
  const double gap = norm(sim.particles().x[1] - sim.particles().x[0]) - 2 * kR;
  EXPECT_NEAR(gap, stretch, 1e-2 * stretch);
  EXPECT_NEAR(sim.bonds().stats().released_energy, energy, 2e-2 * energy);
  EXPECT_GE(sim.bonds().stats().released_energy, energy);  // broken on reaching it, not before
}

TEST(ModuliBonds, BreaksInShearAtTheCriticalEnergy) {
  // Sliding sideways: |Fs|^2 / (2 ks) = FRGS / C at break; FRGK alone would never break it.
  const double frgs = 1e-3;
  Model m = moduli_model(1e9, frgs);
  const TimeControl step = test::fixed_step(1e-9);
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {0, -0.1, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0}, {0, 0.1, 0});
  Simulation sim(m, p, {}, step);
  while (sim.bonds().stats().broken == 0 && sim.time() < 1e-2) ASSERT_EQ(sim.step(), Status::Ok);
  ASSERT_EQ(sim.bonds().stats().broken, 1);
  const double energy = frgs / c_pair();
  EXPECT_NEAR(sim.bonds().stats().released_energy, energy, 2e-2 * energy);
  EXPECT_LT(sim.bonds().sigma()[0], 1e-3 * sim.bonds().tau()[0]);  // it broke in shear
}

TEST(ModuliBonds, NoBondAcrossAPrecrack) {
  // A row of four; a triangle standing between the 2nd and 3rd spheres.
  Model m = moduli_model();
  m.bonds[0].precrack.push_back({Vec3{3 * kR, -kR, -kR}, Vec3{3 * kR, kR, -kR}, Vec3{3 * kR, 0, 2 * kR}});
  Particles p;
  for (int i = 0; i < 4; ++i) test::add_sphere(p, m, i + 1, kR, {2 * kR * i, 0, 0});
  Bonds b;
  b.form(m, p);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.id_a()[0], 1);
  EXPECT_EQ(b.id_a()[1], 3);
  // Moved aside, the triangle no longer cuts the bond.
  m.bonds[0].precrack[0] = {Vec3{3 * kR, 2 * kR, -kR}, Vec3{3 * kR, 4 * kR, -kR},
                            Vec3{3 * kR, 3 * kR, 2 * kR}};
  Bonds c;
  c.form(m, p);
  EXPECT_EQ(c.size(), 3u);
}

TEST(ModuliBonds, ParallelLetsTheContactActAlongside) {
  // Two overlapping spheres bonded where they are: the bond holds no force;
  // with PARALLEL the contact pushes them apart, without it nothing moves.
  for (const bool parallel : {false, true}) {
    Model m = moduli_model();
    m.bonds[0].parallel = parallel;
    Particles p;
    test::add_sphere(p, m, 1, kR, {0, 0, 0});
    test::add_sphere(p, m, 2, kR, {1.98 * kR, 0, 0});
    Simulation sim(m, p, {}, test::fixed_step(1e-8));
    EXPECT_EQ(sim.bonds().intact_pairs().empty(), parallel);
    for (int k = 0; k < 10; ++k) ASSERT_EQ(sim.step(), Status::Ok);
    const double dv = sim.particles().v[1].x - sim.particles().v[0].x;
    if (parallel)
      EXPECT_GT(dv, 0.0);
    else
      EXPECT_EQ(dv, 0.0);
    EXPECT_EQ(sim.contacts(), parallel ? 1 : 0);
  }
}

TEST(ModuliBonds, TimeStepBoundIsBelowTheTwoBodyLimit) {
  // The axial mode of a pair, omega^2 = 2 kn / m, must be resolved.
  Model m = moduli_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0});
  Bonds b;
  b.form(m, p);
  const double limit = 2.0 / std::sqrt(2.0 * kn3() / test::sphere_mass(kR, kRho));
  EXPECT_LT(b.stable_time_step(p), limit);
  EXPECT_GT(b.stable_time_step(p), 0.1 * limit);
}

void expect_error(const Model& m, const Particles& p, const std::string& what) {
  try {
    Bonds b;
    b.form(m, p);
    ADD_FAILURE() << "no error for " << what;
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::InvalidInput);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ModuliBonds, ValuesPairBondsCannotGiveAreRefused) {
  Particles p;
  Model m = moduli_model();
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0});
  m.materials[0].poisson = 0.3;  // above 1/4 in 3D
  expect_error(m, p, "*DEFINE_DE_HBOND 1: Poisson's ratio 0.3");
  m.bonds[0].dim = 2;
  m.bonds[0].thick = 1e-3;
  Bonds plate;  // below 1/3 in a plate: fine
  EXPECT_NO_THROW(plate.form(m, p));
  m = moduli_model();
  m.bonds[0].bondr = 0.9;
  expect_error(m, p, "BONDR");
  m = moduli_model();
  m.bonds[0].dim = 2;
  expect_error(m, p, "THICK");
  m = moduli_model();
  m.bonds[0].pack = 1.2;
  expect_error(m, p, "PACK");
  m = moduli_model();
  m.bonds[0].frgk = -1.0;
  expect_error(m, p, "FRGK");
  // A plate's spheres must share one plane.
  m = moduli_model();
  m.bonds[0].dim = 2;
  m.bonds[0].thick = 1e-3;
  Particles off = p;
  test::add_sphere(off, m, 3, kR, {4 * kR, 0, 0.5 * kR});
  expect_error(m, off, "node 3 is off the plane");
}

}  // namespace
}  // namespace demfem
