// Checks fem/src/discrete.cpp (*ELEMENT_DISCRETE springs and dashpots) in a
// structure: two rigid masses on a linear spring oscillate at
// w = sqrt(K (1/m1 + 1/m2)) with their energy kept; a dashpot alone brings
// their relative speed down as exp(-DC (1/m1 + 1/m2) t); a compression-only
// curve (*MAT_SPRING_NONLINEAR_ELASTIC) gives a mass striking a held one a
// half-period contact and its speed back; OFFSET pre-tensions; the stable
// step; bad elements refused naming them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "demfem/base/status.hpp"
#include "demfem/fem/structure.hpp"
#include "support/fem_builders.hpp"

namespace demfem {
namespace {

using fem::DiscreteElement;
using fem::DiscreteMaterial;
using fem::Formulation;
using fem::Structure;

// A rigid triangle of mass `mass` (*PART_INERTIA) whose centre is its node
// `at`: a spring on that node pulls through the centre and turns nothing.
// Returns that node.
int32_t rigid_mass(fem::Model& m, int64_t id, double mass, Vec3 at, bool held, Vec3 v = {},
                   bool turns = true) {
  fem::Material material = held ? test::held_rigid(id, 7850.0) : test::rigid(id, 7850.0);
  if (!held && !turns) {  // CMO = 1, CON2 = 7: rotations held, translations free
    material.cmo = 1;
    material.con2 = 7;
  }
  const int32_t mat = m.add_material(material);
  fem::Part p = test::part(id, mat, Formulation::BelytschkoTsay);
  p.given_inertia = true;
  p.mass = mass;
  p.centre = at;
  const double i = mass * 0.01;
  p.inertia = {Vec3{i, 0, 0}, Vec3{0, i, 0}, Vec3{0, 0, i}};
  const int32_t part = m.add_part(p);
  const int64_t first = static_cast<int64_t>(m.nodes()) + 1;
  const int32_t a = m.add_node(first, at, v);
  const int32_t b = m.add_node(first + 1, at + Vec3{0.0, 0.1, 0.0}, v);
  const int32_t c = m.add_node(first + 2, at + Vec3{0.0, 0.0, 0.1}, v);
  m.add_shell(100 * id, part, {a, b, c, c}, 0.01);
  return a;
}

int32_t add_material(fem::Model& m, DiscreteMaterial::Kind kind, double value, int curve = -1) {
  DiscreteMaterial d;
  d.id = static_cast<int64_t>(m.discrete_materials.size()) + 50;
  d.kind = kind;
  d.k = value;
  d.dc = value;
  d.curve = curve;
  m.discrete_materials.push_back(d);
  return static_cast<int32_t>(m.discrete_materials.size()) - 1;
}

void add_element(fem::Model& m, int32_t material, int32_t n1, int32_t n2, double offset = 0.0) {
  DiscreteElement e;
  e.id = static_cast<int64_t>(m.discretes.size()) + 7;
  e.part_id = 9;
  e.material = material;
  e.n1 = n1;
  e.n2 = n2;
  e.offset = offset;
  m.discretes.push_back(e);
}

constexpr double kM1 = 3.0, kM2 = 5.0, kK = 2.0e4;

TEST(Discrete, TwoMassesOnASpringOscillateAtTheirFrequencyAndKeepTheirEnergy) {
  fem::Model m;
  const double v0 = 0.2;
  const int32_t a = rigid_mass(m, 1, kM1, {0, 0, 0}, false);
  const int32_t b = rigid_mass(m, 2, kM2, {0.5, 0, 0}, false, {v0, 0, 0});
  add_element(m, add_material(m, DiscreteMaterial::Kind::SpringElastic, kK), a, b);
  Structure s(std::move(m));
  const double im = 1.0 / kM1 + 1.0 / kM2, w = std::sqrt(kK * im);
  // The step: Gershgorin's 2 / sqrt(2 K / m1) (the lighter mass's row,
  // above the exact w = sqrt(K (1/m1 + 1/m2))), times TSSFAC.
  const double bound = std::sqrt(2.0 * kK / kM1);
  ASSERT_GT(bound, w);
  EXPECT_NEAR(s.stable_time_step(), 0.9 * 2.0 / bound, 1e-12 / w);
  s.set_time_step(0.02 / w);
  const double e0 = s.energies().kinetic;
  double worst = 0.0;
  // The stretch is (v0 / w) sin(w t): back to zero first at t = pi / w.
  double last = 0.0, crossing = 0.0;
  while (s.time() < 1.5 * std::numbers::pi / w) {
    ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
    double stretch = 0.0;
    s.discretes().force(0, s.positions().data(), s.velocities().data(), &stretch);
    if (last > 0.0 && stretch <= 0.0 && crossing == 0.0)
      crossing = s.time() - s.dt() * stretch / (stretch - last);
    last = stretch;
    const fem::FemEnergies e = s.energies();
    worst = std::max(worst, std::abs(e.internal + e.kinetic - e.external - e0) / e0);
  }
  EXPECT_NEAR(crossing * w / std::numbers::pi, 1.0, 1e-3) << "half period";
  EXPECT_LT(worst, 1e-3) << "energy of the masses and the spring";
}

TEST(Discrete, SpringsOnOneRigidBodyAddInItsStep) {
  // Four springs of K / 4 from a held body to three nodes of one free body
  // that does not turn (every node moves it as its centre does): the free
  // body sees K, and the step is that of one spring of K on one node.
  fem::Model one, four;
  for (fem::Model* m : {&one, &four}) {
    rigid_mass(*m, 1, kM1, {0, 0, 0}, true);
    rigid_mass(*m, 2, kM2, {0.5, 0, 0}, false, {}, false);
  }
  add_element(one, add_material(one, DiscreteMaterial::Kind::SpringElastic, kK), 0, 3);
  const int32_t quarter = add_material(four, DiscreteMaterial::Kind::SpringElastic, 0.25 * kK);
  for (int q = 0; q < 4; ++q) add_element(four, quarter, q % 3, 3 + q % 3);
  Structure s1(std::move(one)), s4(std::move(four));
  // One spring on a held body: the exact 2 / sqrt(K / m2).
  EXPECT_NEAR(s1.stable_time_step(), 0.9 * 2.0 / std::sqrt(kK / kM2), 1e-12);
  EXPECT_NEAR(s4.stable_time_step(), s1.stable_time_step(), 1e-12 * s1.stable_time_step());
}

TEST(Discrete, ADashpotBringsTheRelativeSpeedDownExponentially) {
  fem::Model m;
  const double v0 = 0.2, dc = 40.0;
  const int32_t a = rigid_mass(m, 1, kM1, {0, 0, 0}, false);
  const int32_t b = rigid_mass(m, 2, kM2, {0.5, 0, 0}, false, {v0, 0, 0});
  add_element(m, add_material(m, DiscreteMaterial::Kind::DamperViscous, dc), a, b);
  Structure s(std::move(m));
  const double im = 1.0 / kM1 + 1.0 / kM2;
  EXPECT_NEAR(s.stable_time_step(), 0.9 * kM1 / dc, 1e-12 / (dc * im));  // 2 / (2 C / m1), times TSSFAC
  s.set_time_step(0.002 / (dc * im));
  while (s.time() < 2.0 / (dc * im)) ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
  const double rel = s.rigid_bodies()[1].velocity().x - s.rigid_bodies()[0].velocity().x;
  EXPECT_NEAR(rel / (v0 * std::exp(-dc * im * s.time())), 1.0, 0.01);
  // Momentum is kept: the dashpot's forces are equal and opposite.
  EXPECT_NEAR(kM1 * s.rigid_bodies()[0].velocity().x + kM2 * s.rigid_bodies()[1].velocity().x, kM2 * v0,
              1e-12 * kM2 * v0);
}

TEST(Discrete, ACompressionOnlySpringGivesAHalfPeriodContactAndTheSpeedBack) {
  fem::Model m;
  const double v0 = 0.5, gap = 0.5;
  // Force against elongation: K d in compression, nothing in tension.
  Loading loading;
  loading.curves.push_back(test::curve(3, {-1.0, 0.0, 1.0}, {-kK, 0.0, 0.0}));
  const int32_t held = rigid_mass(m, 1, 100.0, {0, 0, 0}, true);
  const int32_t hammer = rigid_mass(m, 2, kM2, {gap, 0, 0}, false, {-v0, 0, 0});
  // The spring is the cushion: its other end on the hammer's node, so it
  // shortens as soon as the hammer moves.
  add_element(m, add_material(m, DiscreteMaterial::Kind::SpringNonlinearElastic, 0.0, 0), held, hammer);
  Structure s(std::move(m), loading);
  const double w = std::sqrt(kK / kM2);
  // A spring that only pushes takes a contact's step: pi / (20 w), times TSSFAC.
  EXPECT_NEAR(s.stable_time_step(), 0.9 * std::numbers::pi / (20.0 * w), 1e-12 / w);
  s.set_time_step(0.005 / w);
  double contact_end = 0.0;
  while (s.time() < 1.5 * std::numbers::pi / w) {
    ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
    const double v = s.rigid_bodies()[1].velocity().x;
    double stretch = 0.0;
    s.discretes().force(0, s.positions().data(), s.velocities().data(), &stretch);
    if (contact_end == 0.0 && stretch >= 0.0 && v > 0.0) contact_end = s.time();
  }
  // Contact for half a period of the hammer on the spring, then free flight
  // at the speed it came with (the spring stores and gives back).
  EXPECT_NEAR(contact_end * w / std::numbers::pi, 1.0, 0.01);
  EXPECT_NEAR(s.rigid_bodies()[1].velocity().x / v0, 1.0, 1e-3);
  EXPECT_EQ(s.discretes().force(0, s.positions().data(), s.velocities().data()), 0.0) << "no pull in tension";
}

TEST(Discrete, OffsetPretensionsTheSpring) {
  fem::Model m;
  const int32_t a = rigid_mass(m, 1, kM1, {0, 0, 0}, true);
  const int32_t b = rigid_mass(m, 2, kM2, {0.5, 0, 0}, false);
  add_element(m, add_material(m, DiscreteMaterial::Kind::SpringElastic, kK), a, b, 0.01);
  Structure s(std::move(m));
  EXPECT_NEAR(s.discretes().force(0, s.positions().data(), s.velocities().data()), kK * 0.01, 1e-9);
  // The pre-tension's strain energy is the run's from the start, and the
  // balance holds with it as the mass springs back.
  const double e0 = 0.5 * kK * 0.01 * 0.01;
  EXPECT_NEAR(s.energies().internal, e0, 1e-12 * e0);
  s.set_time_step(0.01 * s.stable_time_step());
  ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
  EXPECT_LT(s.rigid_bodies()[1].velocity().x, 0.0) << "pulled toward the held mass";
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
  const fem::FemEnergies e = s.energies();
  EXPECT_GT(e.kinetic, 0.1 * e0);
  EXPECT_NEAR(e.internal + e.kinetic - e.external, e0, 1e-3 * e0);
}

TEST(Discrete, InitialEnergyOfACurvesOffsetIsItsIntegral) {
  // A compression-only curve with a kink: slope 2 K from 0 to -0.5, K beyond.
  const std::vector<Curve> curves = {test::curve(1, {-1.0, -0.5, 0.0, 1.0}, {-1.5 * kK, -kK, 0.0, 0.0})};
  DiscreteMaterial m;
  m.kind = DiscreteMaterial::Kind::SpringNonlinearElastic;
  m.curve = 0;
  const std::vector<Vec3> x0 = {{0, 0, 0}, {1, 0, 0}};
  auto energy = [&](double offset) {
    DiscreteElement e;
    e.id = 7;
    e.material = 0;
    e.n1 = 0;
    e.n2 = 1;
    e.offset = offset;
    e.scale = 0.5;
    return fem::DiscreteSet({e}, {m}, curves, x0).initial_energy();
  };
  // S (0.5) times the area under the curve from 0 to OFFSET: the triangle
  // to -0.5 (K / 4), then trapezoids; nothing in tension.
  EXPECT_NEAR(energy(-0.75), 0.5 * (0.25 * kK + 0.25 * 0.5 * (kK + 1.25 * kK)), 1e-9 * kK);
  EXPECT_NEAR(energy(-0.2), 0.5 * (0.5 * 0.2 * 0.4 * kK), 1e-9 * kK);
  EXPECT_EQ(energy(0.3), 0.0);
  // Beyond the curve's first point its end slope (K) goes on: -2 K at -1.5.
  EXPECT_NEAR(energy(-1.5),
              0.5 * (0.25 * kK + 0.5 * 0.5 * (kK + 1.5 * kK) + 0.5 * 0.5 * (1.5 * kK + 2.0 * kK)), 1e-9 * kK);
}

void expect_refused(fem::Model m, const std::string& part, Loading loading = {}) {
  try {
    Structure s(std::move(m), std::move(loading));
    ADD_FAILURE() << "accepted; expected: " << part;
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::InvalidInput);
    EXPECT_NE(std::string(e.what()).find("discrete element 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Discrete, BadElementsAreRefusedNamingThem) {
  auto pair = [](double k, Vec3 second = {0.5, 0, 0}) {
    fem::Model m;
    const int32_t a = rigid_mass(m, 1, kM1, {0, 0, 0}, false);
    const int32_t b = rigid_mass(m, 2, kM2, second, false);
    add_element(m, add_material(m, DiscreteMaterial::Kind::SpringElastic, k), a, b);
    return m;
  };
  expect_refused(pair(-1.0), "field K must be >= 0");
  expect_refused(pair(std::nan("")), "field K must be >= 0");
  expect_refused(pair(kK, {0, 0, 0}), "its nodes coincide");
  fem::Model same = pair(kK);
  same.discretes[0].n2 = same.discretes[0].n1;
  expect_refused(same, "N1 and N2 are the same node");
  fem::Model scaled = pair(kK);
  scaled.discretes[0].scale = -2.0;
  expect_refused(scaled, "field S");
  // A node no element gives mass to.
  fem::Model lone = pair(kK);
  lone.discretes[0].n2 = lone.add_node(999, {1.0, 0.0, 0.0});
  expect_refused(lone, "has no mass");
  // A curve of one point.
  fem::Model curved = pair(kK);
  curved.discrete_materials[0].kind = DiscreteMaterial::Kind::SpringNonlinearElastic;
  curved.discrete_materials[0].curve = 0;
  Loading one;
  one.curves.push_back(test::curve(4, {0.0}, {0.0}));
  expect_refused(curved, "needs at least two points", one);
}

}  // namespace
}  // namespace demfem
