// PEBBLE static friction benchmark (Cogliati & Ougouag, PHYSOR 2010) with the floor an FE
// part: pebble_test.cpp's pyramid, its *RIGIDWALL_PLANAR replaced by a fixed *MAT_RIGID plate
// (test::fixed_rigid_plate) that the spheres touch through the DE-to-surface coupling, whose
// FRICS is the sphere-floor friction.
//
// Four equal spheres touch in a square on the floor, a fifth rests on them; the critical
// coefficients are mu_ss = tan(22.5 deg) = sqrt(2) - 1 between the spheres (the DEM's FRIC)
// and mu_sw = tan(22.5 deg) / 5 = 1 / (5 (1 + sqrt 2)) against the floor (the coupling's
// FRICS); pebble_test.cpp derives them. The pyramid stands with each + 0.001 and falls at
// 0.9 x either.
//
// Criteria (pebble_test.cpp's): stable when the top sphere's drop, after the transient, stays
// below 1 % of r and it has come to rest; collapsed when it has dropped by more than 10 % of r.
// Same contact model as the wall: the linear law against an infinitely stiff surface is
// k r NORMK, with the wall's NDAMP = TDAMP = 0.5 given as the coupling's DAMP (normal and
// tangential), so the pyramid settles by the same overlaps; gravity (on the spheres only: the
// plate is fixed) ramped up over 0.1 s.
#include <gtest/gtest.h>

#include <algorithm>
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
constexpr double kR = 0.01;
constexpr double kRho = 2500.0;
constexpr double kE = 1.0e9;
constexpr double kNu = 0.3;
constexpr double kRamp = 0.1;  // s
const double kMuSS = std::numbers::sqrt2 - 1.0;
const double kMuSW = 1.0 / (5.0 * (1.0 + std::numbers::sqrt2));

struct Outcome {
  double max_drop_after_transient = 0.0;  // of the top sphere, from its start
  double final_drop = 0.0;
  double final_speed = 0.0;
  int floor_contacts = 0;         // at the end
  double collapse_time = -1.0;    // when the drop first exceeded 10 % of r
  std::vector<double> drop_path;  // the drop every 100 steps
};

// The floor: an FE plate whose mesh has the bottom spheres touch the insides of quads, or stand
// exactly on nodes shared by 6 triangles (where 6 segments see the same contact point: one
// contact each); or, for reference, pebble_test.cpp's *RIGIDWALL_PLANAR (the plate then lies
// 1 m below, out of reach).
enum class Floor { QuadFaces, TriangleVertices, PlanarWall };

fem::Model floor_plate(Floor floor) {
  // 0.2 m of 4 x 4 quads: nodes at 0, +-0.05, +-0.1, the spheres at +-r inside the central quads;
  // 0.04 m of 4 x 4 quads split into triangles: nodes at 0, +-0.01, +-0.02, the spheres on nodes.
  if (floor == Floor::TriangleVertices) return test::fixed_rigid_plate(4.0 * kR, 4, 0.0, /*triangles=*/true);
  fem::Model plate = test::fixed_rigid_plate(0.2, 4);
  if (floor == Floor::PlanarWall)
    for (Vec3& x : plate.x0) x.z -= 1.0;
  return plate;
}

Outcome run_pyramid(double mu_ss, double mu_sw, double end_time, Floor floor = Floor::QuadFaces) {
  Model m = test::one_material(kRho, kE, kNu);
  m.de.law = NormalLaw::Linear;
  m.de.normk = 0.01;
  m.de.ndamp = 0.5;
  m.de.tdamp = 0.5;
  m.de.fric = mu_ss;
  Loading dem_loading;
  dem_loading.curves.push_back(test::curve(1, {0.0, kRamp}, {0.0, 1.0}));
  dem_loading.body_loads.push_back({2, 0, kG});
  // Fixed step: 1/40 of the stiffest (floor) contact's period, as pebble_test.cpp.
  const double mass = test::sphere_mass(kR, kRho);
  const double kn_floor = m.materials[0].bulk_modulus() * kR * m.de.normk;
  const double dt = std::numbers::pi * std::sqrt(mass / kn_floor) / 40.0;
  TimeControl time;
  time.dtinit = dt;

  // The floor's contact surface lies half the plate's thickness above its mid-plane z = 0.
  const double z0 = kPlateHalfThickness;
  if (floor == Floor::PlanarWall) {
    PlanarWall wall;
    wall.point = {0.0, 0.0, z0};
    wall.normal = {0.0, 0.0, 1.0};
    wall.fric = mu_sw;
    m.walls.push_back(wall);
  }
  Particles p;
  int64_t id = 1;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) test::add_sphere(p, m, id++, kR, {sx * kR, sy * kR, z0 + kR});
  const double z_top = z0 + kR * (1.0 + std::numbers::sqrt2);
  test::add_sphere(p, m, 5, kR, {0.0, 0.0, z_top});

  CouplingDefinition def;
  def.frics = mu_sw;
  def.damp = 0.5;
  CoupledRun run(std::move(m), std::move(p), floor_plate(floor), def, dt, coupling::BroadPhaseKind::FclTree,
                 std::move(dem_loading), {}, time);

  auto top = [&]() -> size_t {
    const Particles& q = run.dem->particles();
    for (size_t i = 0; i < q.size(); ++i)
      if (q.id[i] == 5) return i;
    return 0;
  };
  const double transient = kRamp + 0.1;  // s
  Outcome o;
  while (run.dem->time() < end_time) {
    if (run.step() != Status::Ok) {
      ADD_FAILURE() << run.dem->last_error() << run.fem->last_error() << run.coupling->last_error();
      break;
    }
    const double drop = z_top - run.dem->particles().x[top()].z;
    if (run.dem->steps() % 100 == 0) o.drop_path.push_back(drop);
    if (o.collapse_time < 0.0 && drop > 0.1 * kR) o.collapse_time = run.dem->time();
    if (run.dem->time() > transient) o.max_drop_after_transient = std::max(o.max_drop_after_transient, drop);
    if (drop > 0.5 * kR) break;  // collapsed: no need to follow it to the floor
  }
  o.final_drop = z_top - run.dem->particles().x[top()].z;
  o.final_speed = norm(run.dem->particles().v[top()]);
  o.floor_contacts =
      static_cast<int>(floor == Floor::PlanarWall ? run.dem->wall_contact_count() : run.coupling->contacts());
  return o;
}

const char* name(Floor floor) {
  return floor == Floor::QuadFaces          ? "quad faces"
         : floor == Floor::TriangleVertices ? "triangle vertices"
                                            : "wall";
}

// The largest difference of two drop histories (over the shorter).
double path_difference(const Outcome& a, const Outcome& b) {
  double worst = 0.0;
  for (size_t k = 0; k < std::min(a.drop_path.size(), b.drop_path.size()); ++k)
    worst = std::max(worst, std::abs(a.drop_path[k] - b.drop_path[k]));
  return worst;
}

TEST(CouplingPebble, StableJustAboveCriticalFriction) {
  const Outcome wall = run_pyramid(kMuSS + 0.001, kMuSW + 0.001, 0.6, Floor::PlanarWall);
  for (Floor floor : {Floor::QuadFaces, Floor::TriangleVertices, Floor::PlanarWall}) {
    const Outcome o =
        floor == Floor::PlanarWall ? wall : run_pyramid(kMuSS + 0.001, kMuSW + 0.001, 0.6, floor);
    const double diff = path_difference(o, wall);
    std::printf(
        "floor %s, mu_ss + 0.001, mu_sw + 0.001: max drop after transient %.4g r, final %.4g r, "
        "speed %.3g m/s, %d floor contacts; top sphere's path differs from the wall's by %.2e r\n",
        name(floor), o.max_drop_after_transient / kR, o.final_drop / kR, o.final_speed, o.floor_contacts,
        diff / kR);
    EXPECT_LT(o.max_drop_after_transient, 0.01 * kR) << name(floor);
    EXPECT_LT(o.final_speed, 1e-4) << name(floor);
    EXPECT_EQ(o.floor_contacts, 4) << name(floor) << ": one contact per bottom sphere";
    // The same contact law as the wall: the same settlement, to well within its 2.7e-4 r.
    EXPECT_LT(diff, 1e-6 * kR) << name(floor);
  }
}

TEST(CouplingPebble, CollapsesWithLowSphereSphereFriction) {
  for (Floor floor : {Floor::QuadFaces, Floor::TriangleVertices, Floor::PlanarWall}) {
    const Outcome o = run_pyramid(0.9 * kMuSS, kMuSW + 0.001, 1.0, floor);
    std::printf("floor %s, 0.9 mu_ss, mu_sw + 0.001: final drop %.4g r, 0.1 r passed at %.4f s\n",
                name(floor), o.final_drop / kR, o.collapse_time);
    EXPECT_GT(o.final_drop, 0.1 * kR) << name(floor);
  }
}

TEST(CouplingPebble, CollapsesWithLowSphereFloorFriction) {
  for (Floor floor : {Floor::QuadFaces, Floor::TriangleVertices, Floor::PlanarWall}) {
    const Outcome o = run_pyramid(kMuSS + 0.001, 0.9 * kMuSW, 1.0, floor);
    std::printf("floor %s, mu_ss + 0.001, 0.9 mu_sw: final drop %.4g r, 0.1 r passed at %.4f s\n",
                name(floor), o.final_drop / kR, o.collapse_time);
    EXPECT_GT(o.final_drop, 0.1 * kR) << name(floor);
  }
}

// As pebble_test.cpp's sharper check: the threshold lies within [-0.0005, +0.0002] of each
// analytic value, as it does with the planar wall.
TEST(CouplingPebble, ThresholdBracketsTheAnalyticValues) {
  const Outcome ss_up = run_pyramid(kMuSS + 0.0002, kMuSW + 0.001, 0.6);
  const Outcome sw_up = run_pyramid(kMuSS + 0.001, kMuSW + 0.0002, 0.6);
  const Outcome ss_down = run_pyramid(kMuSS - 0.0005, kMuSW + 0.001, 1.0);
  const Outcome sw_down = run_pyramid(kMuSS + 0.001, kMuSW - 0.0005, 1.0);
  std::printf(
      "FE floor: mu_ss + 0.0002: drop %.4g r; mu_sw + 0.0002: drop %.4g r; mu_ss - 0.0005: drop %.4g r; "
      "mu_sw - 0.0005: drop %.4g r\n",
      ss_up.final_drop / kR, sw_up.final_drop / kR, ss_down.final_drop / kR, sw_down.final_drop / kR);
  EXPECT_LT(ss_up.max_drop_after_transient, 0.01 * kR);
  EXPECT_LT(sw_up.max_drop_after_transient, 0.01 * kR);
  EXPECT_GT(ss_down.final_drop, 0.1 * kR);
  EXPECT_GT(sw_down.final_drop, 0.1 * kR);
}

}  // namespace
}  // namespace demfem
