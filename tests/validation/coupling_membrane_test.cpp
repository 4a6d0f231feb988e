// A sphere resting on a pre-tensioned membrane through the DE-to-surface coupling: the
// supports carry exactly its weight and the sag converges as the mesh is refined; and two
// coupling problems a deformable surface shows: the contact dashpot on membrane nodes much
// lighter than the sphere, and a sphere in a shallow dimple or valley carried by one face at a
// time.
//
// The membrane: a square of side L (*MAT_ELASTIC, ELFORM 5, no gravity on it), its edge nodes
// held in z (*BOUNDARY_SPC) and moved outward in-plane by prescribed displacements (VAD 2)
// proportional to their distance from the centre, ramped to a uniform 1 % stretch and then
// held: an equibiaxial pre-tension T = S t0 per unit (current) length, S = E / (1 - nu) * E11,
// E11 = ((1 + eps)^2 - 1) / 2 (St. Venant-Kirchhoff). Then gravity on the sphere is ramped up;
// mass damping (*DAMPING_GLOBAL) relaxes the membrane, and with it the sphere, to rest.
//
// The support reactions are what holds the edge nodes: -(internal + external force) summed
// over them (the internal forces are the element forces as they act on the nodes). With the
// free nodes at rest and no other load, they sum to m g.
//
// Small-deflection theory for a point load F on a membrane under tension T: w(rho) =
// F / (2 pi T) ln(R / rho); a sphere of radius r wraps the membrane over a radius a where the
// slopes match, a / r = F / (2 pi T a), so the centre sags F / (2 pi T) ln(R / a) + a^2 / (2 r).
// For the square, R is its conformal radius 0.5902 L. Only a loose check: the meshes used
// (h = L/8 ... L/32 = 12.5 ... 3.1 mm) do not resolve the contact radius (a = 1.26 mm), and at
// the contact's edge the slope a / r = 0.25 adds a membrane strain (a/r)^2 / 2 = 3 % to the
// 1 % pre-stretch, which stiffens the membrane there. A 64 x 64 mesh (h = 1.56 mm, 7 s, not
// run here) continues the convergence of the centre node (next difference 1.5e-5 m after 9.0e-5
// and 3.0e-5) but not of the sphere's drop (3.0e-5 m after 6.9e-5 and 6.0e-6): the sphere
// sits on the faceted apex around the centre node, r theta^2 / 2 above it (theta the facets'
// slope), and the coupling seats it on two facets at 32 x 32 (their normals 16 degrees apart)
// but on one at a time at 64 x 64 (13 degrees apart; SphereInAShallowValleyIsCarriedByBothFaces).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "support/coupled_run.hpp"

namespace demfem {
namespace {

using coupling::CouplingDefinition;
using test::CoupledRun;

constexpr double kG = 9.81;
// The membrane: 0.1 m square, 0.5 mm thick, a soft rubber sheet pre-stretched by 1 %.
constexpr double kSide = 0.1;
constexpr double kThickness = 0.5e-3;
constexpr double kMembraneDensity = 1000.0;
constexpr double kMembraneE = 2.8e6;
constexpr double kMembraneNu = 0.3;
constexpr double kStretch = 0.01;
// The sphere: steel, r = 5 mm; E = 1e8 gives the penalty k r NORMK = 4.2e3 N/m (a static
// overlap of 9.6 um, 0.2 % of r), soft enough for the step the membrane sets.
constexpr double kRadius = 5e-3;
constexpr double kSphereDensity = 7800.0;
constexpr double kSphereE = 1e8;
// Loading: the pre-stretch over [0, 0.05] s, gravity on the sphere over [0.1, 0.15] s, at rest by 0.45 s.
constexpr double kStretchRamp = 0.05;
constexpr double kGravityStart = 0.1;
constexpr double kGravityRamp = 0.05;
constexpr double kEndTime = 0.45;
// Mass damping of the membrane: about twice critical for its first mode (281 rad/s), which damps
// the sphere's bouncing on it (94 rad/s) through the nodes that move with it.
constexpr double kMassDamping = 1200.0;

double pre_tension() {
  const double e11 = 0.5 * ((1.0 + kStretch) * (1.0 + kStretch) - 1.0);
  return kMembraneE / (1.0 - kMembraneNu) * e11 * kThickness;
}

struct Settled {
  bool ok = true;
  std::string error;
  double mg = 0.0;
  Vec3 reaction;              // sum of the support reactions at the end, / m g
  double edge_tension = 0.0;  // x reaction on the edge x = 0 before the sphere is loaded / (T L (1 + eps))
  double drop = 0.0;          // the sphere's height drop from touching the flat membrane
  double centre_w = 0.0;      // the membrane's deflection at its centre node
  double speed = 0.0;         // the sphere's synchronous speed at the end
  double mean_speed = 0.0;    // its displacement over the last 10 ms / 10 ms
  double dt = 0.0;
  double node_mass = 0.0;  // of the centre node
  int steps = 0;
};

// An n x n membrane with the sphere set down at its centre, stepped to kEndTime.
Settled settle(int n, double damp) {
  fem::Model fm;
  const int32_t mi = fm.add_material(test::elastic(1, kMembraneDensity, kMembraneE, kMembraneNu));
  const int32_t part = fm.add_part(test::part(1, mi, fem::Formulation::Membrane));
  const test::Grid g = test::add_plate(fm, part, kSide, kSide, n, n, kThickness);
  Loading fem_loading;
  fem_loading.curves.push_back(test::curve(1, {0.0, kStretchRamp, 1e9}, {0.0, 1.0, 1.0}));
  std::vector<int32_t> edge, left;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      if (i != 0 && j != 0 && i != n && j != n) continue;
      const int32_t a = g.at(i, j);
      edge.push_back(a);
      if (i == 0) left.push_back(a);
      fm.constraints.push_back({a, 4u});  // z
      for (int dof : {1, 2}) {            // x, y: displaced to (1 + eps) times their offset from the centre
        fem::PrescribedMotion pm;
        pm.node = a;
        pm.dof = dof;
        pm.vad = 2;
        pm.curve = 0;
        pm.scale = kStretch * (fm.x0[static_cast<size_t>(a)][dof - 1] - 0.5 * kSide);
        fm.motions.push_back(pm);
      }
    }
  fm.damping.value = kMassDamping;
  const size_t centre = static_cast<size_t>(g.at(n / 2, n / 2));

  Model m = test::one_material(kSphereDensity, kSphereE, 0.3);
  m.de.law = NormalLaw::Linear;
  m.de.normk = 0.01;
  Loading dem_loading;
  dem_loading.curves.push_back(
      test::curve(1, {0.0, kGravityStart, kGravityStart + kGravityRamp, 1e9}, {0.0, 0.0, 1.0, 1.0}));
  dem_loading.body_loads.push_back({2, 0, kG});
  Particles p;
  // Touching the membrane's surface, which lies t/2 above its mid-plane (SFT = 1).
  const double z0 = kRadius + 0.5 * kThickness;
  test::add_sphere(p, m, 1, kRadius, {0.5 * kSide, 0.5 * kSide, z0});

  Settled res;
  res.mg = p.mass(0) * kG;
  CouplingDefinition def;
  def.damp = damp;
  // The step run_case would take: the smallest of the DEM's, the membrane's
  // and the coupling's (which the light membrane nodes limit).
  CoupledRun run(std::move(m), std::move(p), std::move(fm), def, 0.0, coupling::BroadPhaseKind::FclTree,
                 std::move(dem_loading), std::move(fem_loading), {});
  res.dt = run.dem->dt();
  res.node_mass = run.fem->nodal_mass()[centre];
  auto reaction = [&](const std::vector<int32_t>& nodes) {
    Vec3 sum;
    for (int32_t a : nodes)
      sum -= run.fem->internal_force()[static_cast<size_t>(a)] +
             run.fem->external_force()[static_cast<size_t>(a)];
    return sum;
  };
  res.steps = static_cast<int>(std::ceil(kEndTime / res.dt));
  const int stretched = static_cast<int>(kGravityStart / res.dt);  // relaxed, not loaded yet
  const int mean_from = res.steps - static_cast<int>(std::ceil(0.01 / res.dt));
  Vec3 x_then;
  for (int k = 1; k <= res.steps; ++k) {
    if (run.step() != Status::Ok) {
      res.ok = false;
      res.error = run.fem->last_error() + run.dem->last_error() + run.coupling->last_error();
      res.error += " (at t = " + std::to_string(run.fem->time()) + " s)";
      break;
    }
    if (k == stretched)
      res.edge_tension = reaction(left).x / (-pre_tension() * kSide * (1.0 + kStretch));  // pulled inward
    if (k == mean_from) x_then = run.dem->particles().x[0];
  }
  const Vec3 x = run.dem->particles().x[0];
  res.reaction = (1.0 / res.mg) * reaction(edge);
  res.drop = z0 - x.z;
  res.centre_w = -run.fem->positions()[centre].z;
  std::vector<Vec3> v, w;
  run.dem->synchronous_velocities(v, w);
  res.speed = norm(v[0]);
  res.mean_speed = norm(x - x_then) / (run.dem->time() - (mean_from * res.dt));
  return res;
}

TEST(CouplingMembrane, RestingSphereIsCarriedByTheSupportsAndItsSagConverges) {
  // DAMP = 0: the sphere's contact is not damped (a dashpot of the sphere's critical damping
  // is unstable on these light nodes, see ContactDampingIsStableOnLightMembraneNodes); the mass
  // damping of the membrane brings both to rest.
  const double T = pre_tension();
  std::vector<double> drop, centre_w;
  double mg = 0.0;
  for (int n : {8, 16, 32}) {
    const Settled s = settle(n, 0.0);
    ASSERT_TRUE(s.ok) << n << " x " << n << ": " << s.error;
    mg = s.mg;
    std::printf(
        "membrane %2d x %-2d (dt %.3e, %5d steps): edge tension %.7f T; reactions %.7f m g (lateral %.1e); "
        "sag: sphere %.6e m, centre node %.6e m; sphere speed %.1e m/s (mean over 10 ms %.1e)\n",
        n, n, s.dt, s.steps, s.edge_tension, s.reaction.z, std::hypot(s.reaction.x, s.reaction.y), s.drop,
        s.centre_w, s.speed, s.mean_speed);
    EXPECT_NEAR(s.edge_tension, 1.0, 1e-4) << n << " x " << n << ": the pre-tension T";
    // Issue: the support reactions sum to m g within 0.5 %.
    EXPECT_NEAR(s.reaction.z, 1.0, 0.005) << n << " x " << n;
    // Laterally within 1 %: the sphere sits on the faces around the centre node, which the
    // coupling takes one at a time (SphereInAShallowValleyIsCarriedByBothFaces), so the
    // instantaneous reaction swings by m g times their slope's share on the edge nodes.
    EXPECT_LT(std::hypot(s.reaction.x, s.reaction.y), 0.01) << n << " x " << n;
    // At rest: the speed is below 1e-3 of the sphere's speed falling through its sag, sqrt(2 g s) = 0.15 m/s.
    EXPECT_LT(s.speed, 1e-4) << n << " x " << n;
    EXPECT_LT(s.mean_speed, 1e-4) << n << " x " << n;
    drop.push_back(s.drop);
    centre_w.push_back(s.centre_w);
  }
  const double a = std::sqrt(mg * kRadius / (2.0 * std::numbers::pi * T));
  const double analytic =
      mg / (2.0 * std::numbers::pi * T) * std::log(0.5902 * kSide / a) + a * a / (2.0 * kRadius);
  std::printf(
      "membrane sag: T = %.3f N/m, m g = %.5f N, contact radius %.3e m; centre differences %.3e, %.3e m "
      "(order %.2f); sphere differences %.3e, %.3e m (order %.2f); small-deflection theory %.4e m "
      "(finest centre node %+.1f %%)\n",
      T, mg, a, centre_w[1] - centre_w[0], centre_w[2] - centre_w[1],
      std::log2(std::abs((centre_w[1] - centre_w[0]) / (centre_w[2] - centre_w[1]))), drop[1] - drop[0],
      drop[2] - drop[1], std::log2(std::abs((drop[1] - drop[0]) / (drop[2] - drop[1]))), analytic,
      100.0 * (centre_w[2] / analytic - 1.0));
  // Issue: the sag converges as the mesh is refined.
  EXPECT_GT(std::abs(centre_w[1] - centre_w[0]), std::abs(centre_w[2] - centre_w[1]));
  EXPECT_GT(std::abs(drop[1] - drop[0]), std::abs(drop[2] - drop[1]));
  // Loose: the square, the unresolved contact and the stiffening near it (header).
  EXPECT_NEAR(centre_w[2] / analytic, 1.0, 0.3);
}

// The coupling's DAMP is a fraction of the critical damping of the contact spring on the
// reduced mass of the sphere and the surface at the point, and the coupling limits the shared
// step to half the explicit limit of that damped spring on the lightest free surface node,
// 2 (sqrt(1 + z^2) - z) / omega with omega^2 = k (1/m_sphere + 1/m_node), z = DAMP. Sized by
// the sphere's mass alone (as first written), a sphere 200 times heavier than the membrane node
// it stands on (16 x 16: 4.1e-3 vs 2.0e-5 kg) made the node's damping ratio 7 at DAMP = 0.5 and
// the membrane collapsed; at the membrane's own step the undamped spring is at omega dt = 1.5,
// near the limit 2. Expected now: the same rest as without damping.
TEST(CouplingMembrane, ContactDampingIsStableOnLightMembraneNodes) {
  const double damp = 0.5;  // the value the other coupling tests use
  const Settled s = settle(16, damp);
  const double m_sphere = s.mg / kG;
  const double k = kSphereE / (3.0 * (1.0 - 2.0 * 0.3)) * kRadius * 0.01;
  const double omega = std::sqrt(k * (1.0 / m_sphere + 1.0 / s.node_mass));
  const double limit = 2.0 * (std::sqrt(1.0 + damp * damp) - damp);
  std::printf(
      "DAMP %.2f on a 16 x 16 membrane: %s; sphere %.3e kg, centre node %.3e kg, omega dt %.3f (explicit "
      "limit %.3f); reactions %.7f m g, sphere speed %.2e m/s\n",
      damp, s.ok ? "ran" : s.error.c_str(), m_sphere, s.node_mass, omega * s.dt, limit, s.reaction.z,
      s.speed);
  EXPECT_TRUE(s.ok) << s.error;
  EXPECT_LT(omega * s.dt, limit) << "the coupling's stable step";
  if (s.ok) {
    EXPECT_NEAR(s.reaction.z, 1.0, 0.005);
    EXPECT_LT(s.speed, 1e-4);
  }
}

// One contact per smooth patch must not merge the faces of a concave patch that the sphere
// touches at separate points. A sphere resting in a shallow valley (two faces of a fixed rigid
// part, each tilted by theta about the valley's axis) touches both; statics: each face carries
// m g / (2 cos theta), the lateral forces cancel. When same_patch merged any two contacts whose
// normals were within 15 degrees, at theta = 5 degrees only the deeper face was kept and the
// whole load alternated between the faces every step with a lateral component m g tan(theta)
// (and a sphere pressing a resolved dimple into a membrane shook its nodes the same way). Two
// face points are now always two contacts.
TEST(CouplingMembrane, SphereInAShallowValleyIsCarriedByBothFaces) {
  for (double degrees : {10.0, 5.0}) {
    const double theta = degrees * std::numbers::pi / 180.0, half = 0.05, r = 5e-3, thickness = 1e-3;
    fem::Model fm;
    fem::Material mat = test::rigid(1, 7850.0, 1e15, 0.3);
    mat.cmo = 1;
    mat.con1 = 7;
    mat.con2 = 7;
    const int32_t mi = fm.add_material(mat);
    const int32_t part = fm.add_part(test::part(1, mi, fem::Formulation::BelytschkoTsay));
    // The valley's axis is the y axis; its faces rise to z = half tan(theta) at x = +-half.
    const double zh = half * std::tan(theta);
    const int32_t a0 = fm.add_node(1, {-half, -half, zh}), a1 = fm.add_node(2, {0.0, -half, 0.0}),
                  a2 = fm.add_node(3, {half, -half, zh});
    const int32_t b0 = fm.add_node(4, {-half, half, zh}), b1 = fm.add_node(5, {0.0, half, 0.0}),
                  b2 = fm.add_node(6, {half, half, zh});
    fm.add_shell(1, part, {a0, a1, b1, b0}, thickness);
    fm.add_shell(2, part, {a1, a2, b2, b1}, thickness);
    Model m = test::one_material(2500.0, 1e7, 0.3);
    m.de.law = NormalLaw::Linear;
    Loading dem_loading;
    dem_loading.body_loads.push_back({2, -1, kG});
    Particles p;
    // Touching both faces' surfaces (half the thickness above their mid-planes).
    test::add_sphere(p, m, 1, r, {0.0, 0.0, (r + 0.5 * thickness) / std::cos(theta)});
    const double mg = p.mass(0) * kG;
    CouplingDefinition def;
    def.damp = 0.5;
    CoupledRun run(std::move(m), std::move(p), std::move(fm), def, 5e-6, coupling::BroadPhaseKind::FclTree,
                   std::move(dem_loading), {}, {});
    for (int k = 0; k < 20000; ++k) ASSERT_EQ(run.step(), Status::Ok);  // 0.1 s: settled
    double worst_lateral = 0.0, worst_vertical = 0.0;
    int fewest = 2, flips = 0;
    double last = 0.0;
    for (int k = 0; k < 1000; ++k) {
      ASSERT_EQ(run.step(), Status::Ok);
      const Vec3 f = run.surface_force();
      worst_lateral = std::max(worst_lateral, std::abs(f.x) / mg);
      worst_vertical = std::max(worst_vertical, std::abs(-f.z / mg - 1.0));
      fewest = std::min<int>(fewest, static_cast<int>(run.coupling->contacts()));
      flips += f.x * last < 0.0;
      last = f.x;
    }
    std::printf(
        "valley of 2 x %.0f deg: fewest contacts %d; worst lateral force %.4f m g (tan theta %.4f), "
        "sign changes in 1000 steps %d; worst vertical error %.1e m g; sphere off the axis by %.1e m\n",
        degrees, fewest, worst_lateral, std::tan(theta), flips, worst_vertical, run.dem->particles().x[0].x);
    const std::string why =
        " at " + std::to_string(degrees) +
        " degrees: the coupling merges contacts whose normals lie within 15 degrees into one (coupling.cpp, "
        "kSamePatchCos / same_patch), also on a concave patch touched at two points, so the load jumps "
        "between the faces every step";
    EXPECT_EQ(fewest, 2) << "the sphere touches both faces" << why;
    EXPECT_LT(worst_lateral, 1e-3) << "the lateral forces of the two faces cancel" << why;
    EXPECT_LT(worst_vertical, 1e-3);
  }
}

}  // namespace
}  // namespace demfem
