// Checks core/src/bonds.cpp: which pairs get bonds, the stiffness of one
// bond (axial and twisting periods of two spheres against 2 pi sqrt(m*/k)),
// breakage at the tensile strength with the energy it held, and the contact
// that takes over once the bond is gone.
#include "demfem/core/bonds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "demfem/base/status.hpp"
#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "support/oscillation.hpp"

namespace demfem {
namespace {

constexpr double kR = 1e-3, kRho = 2500.0, kEb = 1e8;

Model bonded_model(double strength = 0.0) {
  Model m = test::one_material(kRho, 1e8, 0.25);
  BondDefinition b;
  b.parts = {0};
  b.pbn = kEb;
  b.pbs = 0.5;
  b.pbn_s = strength;
  m.bonds.push_back(b);
  return m;
}

double bond_area() { return std::numbers::pi * kR * kR; }
double kn() { return kEb / (2.0 * kR); }

TEST(Bonds, FormsBetweenNeighboursWithinMaxgapOnly) {
  // A 4 x 3 x 2 simple cubic block: 3 * 4 * 3 * 2 - (3*2 + 4*2 + 4*3) bonds.
  Model m = bonded_model();
  Particles p;
  int64_t id = 1;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) test::add_sphere(p, m, id++, kR, {2 * kR * i, 2 * kR * j, 2 * kR * k});
  // One more just beyond MAXGAP (1e-4 r) of the block's corner, one within.
  test::add_sphere(p, m, 100, kR, {-2 * kR - 2e-4 * kR, 0, 0});
  test::add_sphere(p, m, 101, kR, {2 * kR * 4 + 0.5e-4 * kR, 0, 0});
  Bonds b;
  b.form(m, p);
  EXPECT_EQ(b.size(), 3u * 4 * 3 * 2 - (3 * 2 + 4 * 2 + 4 * 3) + 1);
  for (const auto& [a, c] : b.intact_pairs()) {
    EXPECT_LT(a, c);
    EXPECT_NE(a, 100);
  }
}

TEST(Bonds, AxialPeriodIsThatOfTheBondSpring) {
  // Two bonded spheres set moving apart: T = 2 pi sqrt(m* / (kn A)).
  Model m = bonded_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {-0.01, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0}, {0.01, 0, 0});
  Simulation sim(m, p, {}, test::fixed_step(1e-8));
  const double m_eff = 0.5 * test::sphere_mass(kR, kRho);
  const double expected = 2.0 * std::numbers::pi * std::sqrt(m_eff / (kn() * bond_area()));
  const double t = test::period(
      sim, [](const Simulation& s) { return s.particles().v[1].x - s.particles().v[0].x; }, 200000);
  EXPECT_NEAR(t, expected, 1e-3 * expected);
  EXPECT_EQ(sim.contacts(), 0);  // no contact while bonded, though they touch
}

TEST(Bonds, TwistingPeriodIsThatOfTheTorsionSpring) {
  // Opposite spins about the bond's axis: T = 2 pi sqrt(I* / (ks J)).
  Model m = bonded_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {}, {-1.0, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0}, {}, {1.0, 0, 0});
  Simulation sim(m, p, {}, test::fixed_step(1e-8));
  const double i_eff = 0.5 * 0.4 * test::sphere_mass(kR, kRho) * kR * kR;
  const double ks = 0.5 * kn(), polar = 0.5 * std::numbers::pi * std::pow(kR, 4);
  const double expected = 2.0 * std::numbers::pi * std::sqrt(i_eff / (ks * polar));
  const double t = test::period(
      sim, [](const Simulation& s) { return s.particles().w[1].x - s.particles().w[0].x; }, 400000);
  EXPECT_NEAR(t, expected, 1e-3 * expected);
}

TEST(Bonds, BreaksAtTheTensileStrengthAndReleasesItsEnergy) {
  // Pulled apart at 0.5 m/s: breaks when kn (d - d0) reaches PBN_S, with
  // the energy kn A dd^2 / 2; then nothing holds the spheres.
  const double strength = 2e5;
  Model m = bonded_model(strength);
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {-0.5, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0}, {0.5, 0, 0});
  Simulation sim(m, p, {}, test::fixed_step(1e-8));
  while (sim.bonds().stats().broken == 0 && sim.time() < 1e-3) ASSERT_EQ(sim.step(), Status::Ok);
  ASSERT_EQ(sim.bonds().stats().broken, 1);
  EXPECT_EQ(sim.bonds().stats().intact, 0);
  const double stretch = strength / kn();
  const double energy = 0.5 * kn() * bond_area() * stretch * stretch;
  // Within the stretch of one step (1 m/s x 1e-8 s = 0.25 % of it).
  EXPECT_NEAR(sim.bonds().sigma()[0], strength, 5e-3 * strength);
  EXPECT_NEAR(sim.bonds().stats().released_energy, energy, 1e-2 * energy);
  const double gap = norm(sim.particles().x[1] - sim.particles().x[0]) - 2 * kR;
  EXPECT_NEAR(gap, stretch, 5e-3 * stretch);
  // The breaking step's force still acts on the next kick; then free flight.
  ASSERT_EQ(sim.step(), Status::Ok);
  const double v_after = sim.particles().v[1].x - sim.particles().v[0].x;
  for (int k = 0; k < 100; ++k) ASSERT_EQ(sim.step(), Status::Ok);
  EXPECT_EQ(sim.particles().v[1].x - sim.particles().v[0].x, v_after);  // free flight
}

TEST(Bonds, TheContactTakesOverOnceTheBondIsGone) {
  // A bond of 1 Pa shear strength breaks at the first sliding step; the
  // spheres, closing in, then touch as loose spheres do.
  Model m = bonded_model();
  m.bonds[0].pbs_s = 1.0;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0}, {0.01, 0.001, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR + 1e-8, 0, 0}, {-0.01, -0.001, 0});
  Simulation sim(m, p, {}, test::fixed_step(1e-8));
  for (int k = 0; k < 1000 && sim.contacts() == 0; ++k) ASSERT_EQ(sim.step(), Status::Ok);
  EXPECT_EQ(sim.bonds().stats().intact, 0);
  EXPECT_EQ(sim.contacts(), 1);
}

TEST(Bonds, APeriodicDomainIsRefused) {
  Model m = bonded_model();
  m.domain.bounded = true;
  m.domain.lo = {-1, -1, -1};
  m.domain.hi = {1, 1, 1};
  m.domain.periodic = {true, false, false};
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  Bonds b;
  EXPECT_THROW(b.form(m, p), Error);
}

TEST(Bonds, BadValuesNameTheDefinition) {
  Model m = bonded_model();
  m.bonds[0].pbs = 0.0;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  try {
    Bonds b;
    b.form(m, p);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("*DEFINE_DE_BOND 1: PBS"), std::string::npos) << e.what();
  }
}

// SFA = 1e-308 passed the check; the bond's area underflowed to 0 and its
// energy was 0/0 (issue 12).
TEST(Bonds, ARadiusFactorWhoseAreaUnderflowsIsRefused) {
  Model m = bonded_model();
  m.bonds[0].sfa = 1e-308;
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0});
  try {
    Bonds b;
    b.form(m, p);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the bond of nodes 1 and 2: its radius SFA x r"), std::string::npos)
        << e.what();
  }
}

// A sphere far out (y = 1e13, and 1e300) made the cell hash overflow (a
// signed overflow, undefined) and the cell index a double beyond int64.
TEST(Bonds, FarSpheresFormNoBondAndNoUndefinedBehaviour) {
  Model m = bonded_model();
  Particles p;
  test::add_sphere(p, m, 1, kR, {0, 0, 0});
  test::add_sphere(p, m, 2, kR, {2 * kR, 0, 0});
  test::add_sphere(p, m, 3, kR, {0, 1e13, 0});
  test::add_sphere(p, m, 4, kR, {0, 1e300, 0});
  test::add_sphere(p, m, 5, kR, {0, 1e300, 2 * kR});
  Bonds b;
  b.form(m, p);
  EXPECT_EQ(b.size(), 2u);  // 1-2 and, out there, 4-5
}

}  // namespace
}  // namespace demfem
