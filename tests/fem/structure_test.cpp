// Checks fem/src/structure.cpp and fem/src/model.cpp: loads, constraints,
// the energy bookkeeping of the step, and the errors that name what is wrong.
#include "demfem/fem/structure.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/fem_builders.hpp"

namespace demfem {
namespace {

using fem::Formulation;
using fem::Structure;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A flat membrane square of n x n quads, side 1, in part 0.
fem::Model membrane_square(int n = 2) {
  fem::Model m;
  const int32_t mat = m.add_material(test::elastic(1, 1000.0, 1e6, 0.3));
  const int32_t part = m.add_part(test::part(1, mat, Formulation::Membrane));
  test::add_plate(m, part, 1.0, 1.0, n, n, 1e-3);
  return m;
}

TEST(Structure, LumpedMassIsTheElementMass) {
  Structure s(membrane_square(3));
  double total = 0.0;
  for (double m : s.nodal_mass()) total += m;
  EXPECT_NEAR(total, 1000.0 * 1e-3 * 1.0, 1e-12);
}

TEST(Structure, SegmentPressureActsAgainstTheNormalOnTheDeformedArea) {
  fem::Model m = membrane_square(1);
  fem::SegmentPressure sp;
  sp.node = m.blocks[0].node[0];  // normal +z
  sp.scale = 50.0;
  m.pressures.push_back(sp);
  Structure s(std::move(m));
  Vec3 total;
  for (const Vec3& f : s.external_force()) total += f;
  // p A along -n (LS-DYNA: a positive pressure pushes against the normal).
  EXPECT_NEAR(total.z, -50.0, 1e-12);
  EXPECT_NEAR(total.x, 0.0, 1e-12);
}

TEST(Structure, SegmentPressureStartsItsCurveAtTheArrivalTime) {
  fem::Model m = membrane_square(1);
  for (int32_t i = 0; i < 4; ++i) m.constraints.push_back({i, 7u});  // the area stays 1
  Loading loading;
  loading.curves.push_back(test::curve(1, {0.0, 1.0}, {0.0, 1.0}));  // a ramp
  fem::SegmentPressure sp;
  sp.node = m.blocks[0].node[0];
  sp.curve = 0;
  sp.scale = 50.0;
  sp.arrival = 0.5;
  m.pressures.push_back(sp);
  Structure s(std::move(m), loading, 0.9);
  s.set_time_step(0.01);
  auto total_z = [&] {
    double z = 0.0;
    for (const Vec3& f : s.external_force()) z += f.z;
    return z;
  };
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(total_z(), 0.0) << "before the arrival, t = " << s.time();
    ASSERT_EQ(s.step(), Status::Ok);
  }
  for (int k = 0; k < 30; ++k) ASSERT_EQ(s.step(), Status::Ok);
  EXPECT_NEAR(total_z(), -50.0 * (s.time() - 0.5), 1e-9);
}

TEST(Structure, PointLoadAndConstraintsAndEnergyBalance) {
  fem::Model m = membrane_square(2);
  // Fix the edge x = 0, pull the edge x = 1 along x with a force ramped up
  // over 1 s (about 70 steps; a sudden load excites the highest mode, which
  // the leapfrog carries with an energy error of order (omega dt)^2 ~ 1).
  test::Grid g{2, 2, 0};
  Loading loading;
  loading.curves.push_back(test::curve(1, {0.0, 1.0, 100.0}, {0.0, 1.0, 1.0}));
  for (int j = 0; j <= 2; ++j) {
    m.constraints.push_back({g.at(0, j), 7u});
    fem::PointLoad l;
    l.node = g.at(2, j);
    l.dof = 1;
    l.scale = j == 1 ? 10.0 : 5.0;
    l.curve = 0;
    m.point_loads.push_back(l);
  }
  Structure s(std::move(m), loading, 0.9);
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
  for (int j = 0; j <= 2; ++j) {
    const size_t i = static_cast<size_t>(g.at(0, j));
    EXPECT_EQ(s.positions()[i].x, s.model().x0[i].x);
  }
  const fem::FemEnergies e = s.energies();
  EXPECT_GT(e.external, 0.0);
  // Undamped, no hourglass: the trapezoidal work balances to O(dt^2)
  // (measured 6e-5).
  EXPECT_LT(std::abs(e.internal + e.kinetic - e.external) / e.external, 1e-3);
}

TEST(Structure, StableStepIsTssfacTimesTheElementStep) {
  fem::Model m = membrane_square(4);
  const double tssfac = 0.5;
  Structure s(std::move(m), {}, tssfac);
  // Square quads of side 1/4: L = A / longest side = 0.25.
  const double c = std::sqrt(1e6 / (1000.0 * (1.0 - 0.09)));
  EXPECT_NEAR(s.stable_time_step(), 0.5 * 0.25 / c, 1e-12);
  EXPECT_NEAR(s.dt(), s.stable_time_step(), 0.0);
}

TEST(Structure, GlobalDampingDissipatesAndIsAccounted) {
  fem::Model m = membrane_square(2);
  for (Vec3& v : m.v0) v = {0.0, 0.0, 1.0};
  m.damping.value = 50.0;
  Structure s(std::move(m));
  const double ke0 = s.energies().kinetic;
  for (int k = 0; k < 200; ++k) ASSERT_EQ(s.step(), Status::Ok);
  const fem::FemEnergies e = s.energies();
  // A rigid translation decays as exp(-D t) (the implicit form: per step
  // (1 - D dt / 2) / (1 + D dt / 2)).
  const double r = (1.0 - 25.0 * s.dt()) / (1.0 + 25.0 * s.dt());
  EXPECT_NEAR(s.velocities()[0].z,
              std::pow(r, 199.0) * (1.0 - 25.0 * 0.5 * s.dt()) / (1.0 + 25.0 * 0.5 * s.dt()), 1e-9);
  EXPECT_NEAR(e.kinetic + e.damping, ke0, 1e-3 * ke0);
}

TEST(Structure, InvertedElementStopsTheStepNamingIt) {
  fem::Model m = membrane_square(1);
  m.v0[0] = {1e4, 1e4, 0.0};  // drives node 1 through the opposite corner
  Structure s(std::move(m));
  Status st = Status::Ok;
  for (int k = 0; k < 10000 && st == Status::Ok; ++k) st = s.step();
  EXPECT_EQ(st, Status::InvertedElement);
  EXPECT_TRUE(contains(s.last_error(), "element 1")) << s.last_error();
  EXPECT_FALSE(s.locked());
}

TEST(Structure, BadModelsThrowNamingWhatIsWrong) {
  auto message = [](fem::Model m) {
    try {
      Structure s(std::move(m));
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::InvalidInput);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  {
    fem::Model m = membrane_square();
    m.add_node(3, {5.0, 5.0, 0.0});
    EXPECT_TRUE(contains(message(std::move(m)), "node 3 is defined twice"));
  }
  {
    fem::Model m = membrane_square();
    m.materials[0].youngs = -1.0;
    EXPECT_TRUE(contains(message(std::move(m)), "material 1"));
  }
  {
    fem::Model m = membrane_square();
    m.blocks[0].thickness[2] = 0.0;
    EXPECT_TRUE(contains(message(std::move(m)), "element 3"));
  }
  {
    fem::Model m = membrane_square();
    fem::PointLoad l;
    l.node = 0;
    l.dof = 4;
    m.point_loads.push_back(l);
    EXPECT_TRUE(contains(message(std::move(m)), "DOF"));
  }
  {
    fem::Model m = membrane_square();
    m.x0[4].z = std::nan("");
    EXPECT_TRUE(contains(message(std::move(m)), "node 5"));
  }
  {
    // A constraint on a node of a rigid part.
    fem::Model m;
    const int32_t mat = m.add_material(test::rigid(1, 7850.0));
    const int32_t part = m.add_part(test::part(1, mat, Formulation::BelytschkoTsay));
    test::add_plate(m, part, 1.0, 1.0, 1, 1, 1e-3);
    m.constraints.push_back({0, 7u});
    EXPECT_TRUE(contains(message(std::move(m)), "rigid part"));
  }
}

// A rigid part held in all six components (CMO = 1, CON1 = CON2 = 7: a
// hopper's wall) never moves and does no work, whatever pushes on it, and
// its resultant still reports the push; the same part with a prescribed
// motion on top moves.
TEST(Structure, AnAnchoredRigidPartStaysPutAndReportsItsLoad) {
  for (const bool driven : {false, true}) {
    fem::Model m;
    fem::Material mat = test::rigid(1, 7850.0);
    mat.cmo = 1;
    mat.con1 = 7;
    mat.con2 = 7;
    const int32_t mi = m.add_material(mat);
    const int32_t part = m.add_part(test::part(1, mi, Formulation::BelytschkoTsay));
    test::add_plate(m, part, 1.0, 1.0, 3, 3, 1e-3);
    m.point_loads.push_back({0, 3, -1, -25.0});  // a push on one corner
    Loading loading;
    if (driven) {
      loading.curves.push_back(test::curve(1, {0.0, 1.0}, {2.0, 2.0}));
      fem::PrescribedMotion up;
      up.rigid_part = part;
      up.dof = 3;
      up.vad = 0;
      up.curve = 0;
      m.motions.push_back(up);
    }
    Structure s(std::move(m), loading, 0.9);
    s.set_time_step(1e-4);  // rigid only: no stable step of its own
    const std::vector<Vec3> x0 = s.positions();
    for (int k = 0; k < 50; ++k) ASSERT_EQ(s.step(), Status::Ok);
    const double rise = s.positions()[5].z - x0[5].z;
    if (driven) {
      EXPECT_NEAR(rise, 2.0 * s.time(), 1e-9 + 1e-9 * s.time());
      continue;
    }
    for (size_t i = 0; i < x0.size(); ++i) {
      EXPECT_EQ(norm2(s.positions()[i] - x0[i]), 0.0) << "node " << i;
      EXPECT_EQ(norm2(s.velocities()[i]), 0.0) << "node " << i;
    }
    const fem::FemEnergies e = s.energies();
    EXPECT_EQ(e.kinetic, 0.0);
    EXPECT_EQ(e.external, 0.0);
    const std::vector<fem::RigidResultant> r = s.rigid_resultants();
    ASSERT_EQ(r.size(), 1u);
    EXPECT_DOUBLE_EQ(r[0].force.z, -25.0);
  }
}

}  // namespace
}  // namespace demfem
