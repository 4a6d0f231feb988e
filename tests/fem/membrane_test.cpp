// Checks fem/src/membrane.cpp: patch tests, objectivity, the uniaxial
// reaction and strain energy, viscoelastic relaxation, mass and time step,
// and the input checks, against closed-form values.
#include "demfem/fem/membrane.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "support/fem_builders.hpp"

namespace demfem::fem {

// Per-integration-point values (the friend of MembraneBlock).
struct MembraneBlockTestAccess {
  static void point(const MembraneBlock& b, size_t k, int g, const Vec3* x, double stress[6],
                    double strain[6], double pk2[6]) {
    b.point_output(k, g, x, stress, strain, pk2);
  }
};

namespace {

constexpr double kRho = 1200.0, kE = 2.0e8, kNu = 0.3, kT = 0.002;

Material elastic(double youngs = kE, double poisson = kNu) { return test::elastic(3, kRho, youngs, poisson); }

constexpr double kK = 3.0e6, kG0 = 1.2e6, kGI = 0.3e6, kBeta = 40.0;

Material viscoelastic() {
  Material m;
  m.id = 4;
  m.kind = MaterialKind::Viscoelastic;
  m.density = kRho;
  m.bulk = kK;
  m.g0 = kG0;
  m.gi = kGI;
  m.beta = kBeta;
  m.youngs = 1.0;  // deliberately not the short-time value: the kernel must not use it
  m.poisson = 0.0;
  return m;
}

ElementBlock block(const std::vector<std::array<int32_t, 4>>& nodes, int64_t first_id = 11,
                   double thickness = kT) {
  ElementBlock b;
  b.part = 0;
  for (size_t k = 0; k < nodes.size(); ++k) {
    b.id.push_back(first_id + static_cast<int64_t>(k));
    b.node.push_back(nodes[k]);
    b.thickness.push_back(thickness);
  }
  return b;
}

// A 3 x 3 matrix as rows; tensors in Voigt order xx, yy, zz, xy, yz, zx.
using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 rotation(Vec3 axis, double angle) {  // Rodrigues
  axis = (1.0 / norm(axis)) * axis;
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = (1.0 - c) * axis[i] * axis[j] + (i == j ? c : 0.0);
  }
  r[0][1] -= s * axis.z;
  r[0][2] += s * axis.y;
  r[1][0] += s * axis.z;
  r[1][2] -= s * axis.x;
  r[2][0] -= s * axis.y;
  r[2][1] += s * axis.x;
  return r;
}
Vec3 rot(const Mat3& r, const Vec3& a) {
  return {r[0][0] * a.x + r[0][1] * a.y + r[0][2] * a.z, r[1][0] * a.x + r[1][1] * a.y + r[1][2] * a.z,
          r[2][0] * a.x + r[2][1] * a.y + r[2][2] * a.z};
}
// R T R^T of a Voigt tensor.
std::array<double, 6> rotate(const Mat3& r, const double t[6]) {
  const double m[3][3] = {{t[0], t[3], t[5]}, {t[3], t[1], t[4]}, {t[5], t[4], t[2]}};
  double o[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) o[i][j] += r[i][k] * m[k][l] * r[j][l];
  return {o[0][0], o[1][1], o[2][2], o[0][1], o[1][2], o[2][0]};
}
// sum_ab T_ab u_a (x) u_b + t33 n (x) n, the 2 x 2 tensor {11, 22, 12} on the orthonormal axes u1, u2.
std::array<double, 6> push(const double t[3], const Vec3& u1, const Vec3& u2, double t33 = 0.0) {
  const Vec3 n = cross(u1, u2);
  auto c = [&](int i, int j) {
    return t[0] * u1[i] * u1[j] + t[1] * u2[i] * u2[j] + t[2] * (u1[i] * u2[j] + u2[i] * u1[j]) +
           t33 * n[i] * n[j];
  };
  return {c(0, 0), c(1, 1), c(2, 2), c(0, 1), c(1, 2), c(2, 0)};
}

// The tilted plane of the patch tests: orthonormal a, b, origin o.
const Vec3 kA{1.0 / 3, 2.0 / 3, 2.0 / 3}, kB{2.0 / 3, 1.0 / 3, -2.0 / 3}, kO{0.3, -0.2, 1.0};
Vec3 in_plane(double u, double v) { return kO + u * kA + v * kB; }

// A 3 x 3 patch of nodes, interior node 4, distorted; (u, v) coordinates.
const double kPatchUV[9][2] = {{0, 0},    {1.1, 0}, {2, 0},    {0, 0.9}, {1.2, 1.1},
                               {2, 1.05}, {0, 2},   {0.95, 2}, {2, 2}};
const std::vector<std::array<int32_t, 4>> kPatchQuads = {
    {0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
const std::vector<std::array<int32_t, 4>> kPatchTris = {{0, 1, 4, 4}, {0, 4, 3, 3}, {1, 2, 5, 5},
                                                        {1, 5, 4, 4}, {3, 4, 7, 7}, {3, 7, 6, 6},
                                                        {4, 5, 8, 8}, {4, 8, 7, 7}};

void patch_test(const std::vector<std::array<int32_t, 4>>& elements) {
  const double scale = 0.5;
  std::vector<Vec3> x0(9), x(9);
  // A uniform in-plane deformation (5 % stretch, some shear) and a translation.
  const double f2[2][2] = {{1.05, 0.03}, {0.02, 0.96}};
  for (int i = 0; i < 9; ++i) {
    const double u = scale * kPatchUV[i][0], v = scale * kPatchUV[i][1];
    x0[i] = in_plane(u, v);
    x[i] = in_plane(f2[0][0] * u + f2[0][1] * v, f2[1][0] * u + f2[1][1] * v) + Vec3{0.01, -0.02, 0.005};
  }
  MembraneBlock b(block(elements), elastic(), x0.data());
  // Exact E = (F^T F - I) / 2 on the axes a, b; the law's S and E33; Cauchy F S F^T / J.
  const double c11 = f2[0][0] * f2[0][0] + f2[1][0] * f2[1][0],
               c22 = f2[0][1] * f2[0][1] + f2[1][1] * f2[1][1];
  const double c12 = f2[0][0] * f2[0][1] + f2[1][0] * f2[1][1];
  const double e2[3] = {0.5 * (c11 - 1.0), 0.5 * (c22 - 1.0), 0.5 * c12};
  const ElasticPlaneStress law(kE, kNu);
  double s2[3];
  law.stress(e2, s2);
  const double e33 = law.thickness_strain(e2);
  const auto e_exact = push(e2, kA, kB, e33);
  const auto s_exact = push(s2, kA, kB);
  const double fs[2][2] = {{f2[0][0] * s2[0] + f2[0][1] * s2[2], f2[0][0] * s2[2] + f2[0][1] * s2[1]},
                           {f2[1][0] * s2[0] + f2[1][1] * s2[2], f2[1][0] * s2[2] + f2[1][1] * s2[1]}};
  const double jac = (f2[0][0] * f2[1][1] - f2[0][1] * f2[1][0]) * std::sqrt(1.0 + 2.0 * e33);
  const double sig2[3] = {(fs[0][0] * f2[0][0] + fs[0][1] * f2[0][1]) / jac,
                          (fs[1][0] * f2[1][0] + fs[1][1] * f2[1][1]) / jac,
                          (fs[0][0] * f2[1][0] + fs[0][1] * f2[1][1]) / jac};
  const auto sig_exact = push(sig2, kA, kB);
  const double smax = std::max(std::abs(s2[0]), std::abs(s2[1]));
  for (size_t k = 0; k < b.size(); ++k) {
    const int np = b.elements().triangle(k) ? 1 : 4;
    for (int g = 0; g < np; ++g) {
      double sig[6], e[6], s[6];
      MembraneBlockTestAccess::point(b, k, g, x.data(), sig, e, s);
      for (int c = 0; c < 6; ++c) {
        EXPECT_NEAR(e[c], e_exact[c], 1e-12) << "element " << k << " point " << g << " component " << c;
        EXPECT_NEAR(s[c], s_exact[c], 1e-12 * smax) << k << " " << g << " " << c;
        EXPECT_NEAR(sig[c], sig_exact[c], 1e-12 * smax) << k << " " << g << " " << c;
      }
    }
    double sig[6], e[6];
    b.element_output(k, x.data(), sig, e);
    for (int c = 0; c < 6; ++c) {
      EXPECT_NEAR(e[c], e_exact[c], 1e-12);
      EXPECT_NEAR(sig[c], sig_exact[c], 1e-12 * smax);
    }
  }
  // The interior node is in equilibrium: zero to 1e-10 of the largest nodal force.
  std::vector<Vec3> f(9), v(9);
  for (int i = 0; i < 9; ++i) v[i] = {0.1 * i, 1.0 - 0.3 * i, 0.05 * i * i};
  ForceTotals totals;
  ElementFailure failure;
  ASSERT_TRUE(b.add_forces(x.data(), v.data(), 1e-6, f.data(), totals, failure)) << failure.message;
  double fmax = 0.0;
  for (const Vec3& fi : f) fmax = std::max(fmax, norm(fi));
  ASSERT_GT(fmax, 0.0);
  EXPECT_LT(norm(f[4]), 1e-10 * fmax);
  // And the patch as a whole: zero net force (1e-10 of the largest).
  Vec3 sum;
  for (const Vec3& fi : f) sum += fi;
  EXPECT_LT(norm(sum), 1e-10 * fmax);
  // The nodal forces lie in the (deformed) plane of the patch.
  for (const Vec3& fi : f) EXPECT_LT(std::abs(dot(fi, cross(kA, kB))), 1e-10 * fmax);
  // The power is that of the forces added, sum f . v (1e-13 of the largest term).
  double p = 0.0, pmax = 0.0;
  for (int i = 0; i < 9; ++i) {
    p += dot(f[i], v[i]);
    pmax = std::max(pmax, norm(f[i]) * norm(v[i]));
  }
  EXPECT_NEAR(totals.internal_power, p, 1e-13 * pmax);
  EXPECT_EQ(totals.hourglass_power, 0.0);
}

TEST(MembranePatch, DistortedQuadsInATiltedPlane) { patch_test(kPatchQuads); }
TEST(MembranePatch, TrianglesInATiltedPlane) { patch_test(kPatchTris); }

TEST(MembranePatch, WarpedReferenceQuadStartsStrainFree) {
  // A warped quad (hyperbolic-paraboloid reference surface): each Gauss point
  // uses the tangent plane of the reference surface, so at x = x0 and after a
  // rigid motion the strain and forces vanish (1e-14 strain, 1e-6 N of forces of order
  // E t L 1e-2 = 4e3 N).
  const std::vector<Vec3> x0 = {{0, 0, 0}, {1, 0, 0.15}, {1, 1, 0}, {0, 1, 0.15}};
  MembraneBlock b(block({{0, 1, 2, 3}}), elastic(), x0.data());
  const Mat3 r = rotation({0.3, -1.0, 0.4}, 1.1);
  std::vector<Vec3> x(4);
  for (int i = 0; i < 4; ++i) x[i] = rot(r, x0[i]) + Vec3{1, 2, 3};
  std::vector<Vec3> f(4), v(4);
  ForceTotals totals;
  ElementFailure failure;
  ASSERT_TRUE(b.add_forces(x.data(), v.data(), 1e-6, f.data(), totals, failure));
  for (const Vec3& fi : f) EXPECT_LT(norm(fi), 1e-6);
  for (int g = 0; g < 4; ++g) {
    double sig[6], e[6], s[6];
    MembraneBlockTestAccess::point(b, 0, g, x.data(), sig, e, s);
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(e[c], 0.0, 1e-14);
  }
}

TEST(MembranePatch, HourglassModeHasTheFullIntegrationStiffness) {
  // A square [-1, 1]^2 in the hourglass mode u_x = d X Y (nodal d (1, -1, 1, -1)):
  // E11 = d Y, E12 = d X / 2, so W = t c d^2 (4 / 3) (1 + (1 - nu) / 2) / 2,
  // which the 2 x 2 Gauss rule integrates exactly (one point would give 0).
  // For small d the forces are linear: f . u = -2 W, within 1e-5 relative
  // (d = 1e-6: nonlinear terms ~1e-6, rounding ~1e-10).
  const std::vector<Vec3> x0 = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  MembraneBlock b(block({{0, 1, 2, 3}}), elastic(), x0.data());
  const double d = 1e-6;
  std::vector<Vec3> u(4), x(4), f(4), v(4);
  for (int i = 0; i < 4; ++i) {
    u[i] = {d * x0[i].x * x0[i].y, 0.0, 0.0};
    x[i] = x0[i] + u[i];
  }
  ForceTotals totals;
  ElementFailure failure;
  ASSERT_TRUE(b.add_forces(x.data(), v.data(), 1e-6, f.data(), totals, failure));
  double fu = 0.0;
  for (int i = 0; i < 4; ++i) fu += dot(f[i], u[i]);
  const double c = kE / (1.0 - kNu * kNu);
  const double energy = 0.5 * kT * c * d * d * (4.0 / 3.0) * (1.0 + 0.5 * (1.0 - kNu));
  EXPECT_NEAR(fu, -2.0 * energy, 1e-5 * 2.0 * energy);
}

// Objectivity: a pre-stretched quad and triangle, then rotated rigidly.
void rotation_test(const Vec3& axis, double angle) {
  const std::vector<Vec3> x0 = {in_plane(0, 0), in_plane(1.0, 0.1), in_plane(1.2, 0.9), in_plane(-0.1, 1.0),
                                in_plane(2.0, 0.3)};
  std::vector<Vec3> x1(5), x2(5);
  const Mat3 r = rotation(axis, angle);
  for (int i = 0; i < 5; ++i) {
    const Vec3 d = x0[i] - kO;
    const double u = dot(d, kA), v = dot(d, kB);
    // 8 % / -3 % stretch with shear.
    x1[i] = kO + (1.08 * u + 0.05 * v) * kA + (0.01 * u + 0.97 * v) * kB;
    x2[i] = rot(r, x1[i]) + Vec3{-2.0, 0.5, 7.0};
  }
  MembraneBlock b(block({{0, 1, 2, 3}, {1, 4, 2, 2}}), elastic(), x0.data());
  std::vector<Vec3> f1(5), f2(5), v(5);
  ForceTotals totals;
  ElementFailure failure;
  ASSERT_TRUE(b.add_forces(x1.data(), v.data(), 1e-6, f1.data(), totals, failure));
  ASSERT_TRUE(b.add_forces(x2.data(), v.data(), 1e-6, f2.data(), totals, failure)) << failure.message;
  double fmax = 0.0;
  for (const Vec3& fi : f1) fmax = std::max(fmax, norm(fi));
  // Forces rotate with the body: 1e-12 of the largest.
  for (int i = 0; i < 5; ++i) EXPECT_LT(norm(f2[i] - rot(r, f1[i])), 1e-12 * fmax) << i;
  // S (reference axes) and E are unchanged, Cauchy rotates: 1e-12 relative.
  for (size_t k = 0; k < 2; ++k) {
    for (int g = 0; g < (k == 0 ? 4 : 1); ++g) {
      double sig1[6], e1[6], s1[6], sig2[6], e2[6], s2[6];
      MembraneBlockTestAccess::point(b, k, g, x1.data(), sig1, e1, s1);
      MembraneBlockTestAccess::point(b, k, g, x2.data(), sig2, e2, s2);
      const auto sig1r = rotate(r, sig1);
      const double smax = std::max({std::abs(s1[0]), std::abs(s1[1]), std::abs(s1[2])});
      for (int c = 0; c < 6; ++c) {
        EXPECT_NEAR(s2[c], s1[c], 1e-12 * smax);
        EXPECT_NEAR(e2[c], e1[c], 1e-14);
        EXPECT_NEAR(sig2[c], sig1r[c], 1e-12 * smax);
      }
    }
  }
}

TEST(MembraneObjectivity, QuarterTurnAboutASkewAxis) { rotation_test({1.0, 2.0, 3.0}, std::numbers::pi / 2); }
TEST(MembraneObjectivity, HalfTurnFlipsTheNormalWithoutFailure) {
  // Half a turn about an in-plane axis points the normal opposite to the
  // reference one: not an inversion (the orientation test follows the element).
  rotation_test(kA + kB, std::numbers::pi);
}

TEST(MembraneUniaxial, ReactionIsTheFirstPiolaKirchhoffStress) {
  // A 2 x 1 quad stretched lambda1 = 1.2 along x, with the free contraction
  // of uniaxial stress (E22 = -nu E11, so S22 = 0): the reaction on the x = L
  // side is -P11 t W = -lambda1 E E11 t W (1e-10 relative), no transverse force.
  const double lx = 2.0, w = 1.0;
  const std::vector<Vec3> x0 = {{0, 0, 0}, {lx, 0, 0}, {lx, w, 0}, {0, w, 0}};
  const double l1 = 1.2, e11 = 0.5 * (l1 * l1 - 1.0);
  const double l2 = std::sqrt(1.0 - 2.0 * kNu * e11);
  std::vector<Vec3> x(4);
  for (int i = 0; i < 4; ++i) x[i] = {l1 * x0[i].x, l2 * x0[i].y, 0.0};
  MembraneBlock b(block({{0, 1, 2, 3}}), elastic(), x0.data());
  const std::vector<Vec3> v = {{0.1, 0.2, -0.3}, {1.0, 0.5, 0.2}, {0.7, -0.4, 0.0}, {-0.2, 0.3, 0.9}};
  std::vector<Vec3> f(4);
  ForceTotals totals;
  ElementFailure failure;
  ASSERT_TRUE(b.add_forces(x.data(), v.data(), 1e-6, f.data(), totals, failure));
  const double reaction = l1 * kE * e11 * kT * w;
  EXPECT_NEAR(f[1].x + f[2].x, -reaction, 1e-10 * reaction);
  EXPECT_NEAR(f[0].x + f[3].x, reaction, 1e-10 * reaction);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(f[i].y, 0.0, 1e-10 * reaction);
    EXPECT_EQ(f[i].z, 0.0);
  }
  // The power is that of the forces added (1e-14 relative).
  double p = 0.0;
  for (int i = 0; i < 4; ++i) p += dot(f[i], v[i]);
  EXPECT_NEAR(totals.internal_power, p, 1e-14 * reaction);
  // Uniaxial Cauchy stress P11 lambda1 / J = lambda1^2 E E11 / (lambda1 lambda2 lambda3): 1e-12 relative.
  double sig[6], e[6];
  b.element_output(0, x.data(), sig, e);
  const double l3 = std::sqrt(
      1.0 + 2.0 * ElasticPlaneStress(kE, kNu).thickness_strain(std::array{e11, -kNu * e11, 0.0}.data()));
  EXPECT_NEAR(sig[0], l1 * kE * e11 / (l2 * l3), 1e-12 * kE * e11);
  EXPECT_NEAR(sig[1], 0.0, 1e-12 * kE * e11);
  EXPECT_NEAR(e[0], e11, 1e-14);
  EXPECT_NEAR(e[1], -kNu * e11, 1e-14);
}

// The work of the internal forces of block b over a linear ramp of its nodes
// from x0 to xe in unit time, n steps: -integral of the power dt (trapezoid
// in time). NaN where a step fails.
double ramp_work(MembraneBlock& b, const std::vector<Vec3>& x0, const std::vector<Vec3>& xe, int n) {
  const size_t m = x0.size();
  std::vector<Vec3> v(m), x(m), f(m);
  for (size_t i = 0; i < m; ++i) v[i] = xe[i] - x0[i];
  const double dt = 1.0 / n;
  double work = 0.0, p_prev = 0.0;
  for (int s = 1; s <= n; ++s) {
    for (size_t i = 0; i < m; ++i) x[i] = x0[i] + (s * dt) * v[i];
    std::fill(f.begin(), f.end(), Vec3{});
    ForceTotals totals;
    ElementFailure failure;
    if (!b.add_forces(x.data(), v.data(), dt, f.data(), totals, failure)) return std::nan("");
    work -= 0.5 * (p_prev + totals.internal_power) * dt;
    p_prev = totals.internal_power;
  }
  return work;
}

TEST(MembraneUniaxial, WorkOfTheRampIsTheStrainEnergy) {
  // A slow linear ramp of the nodes to the uniaxial state above (a path that
  // is not uniaxial stress on the way: the energy of the hyperelastic law is
  // path independent). Work -integral of the power dt (trapezoid in time)
  // equals W = S:E / 2 V0 within 1e-4 relative (measured ~1e-8).
  const double lx = 2.0, w = 1.0;
  const std::vector<Vec3> x0 = {{0, 0, 0}, {lx, 0, 0}, {lx, w, 0}, {0, w, 0}};
  const double l1 = 1.2, e11 = 0.5 * (l1 * l1 - 1.0);
  const double l2 = std::sqrt(1.0 - 2.0 * kNu * e11);
  std::vector<Vec3> xe(4);
  for (int i = 0; i < 4; ++i) xe[i] = {l1 * x0[i].x, l2 * x0[i].y, 0.0};
  MembraneBlock b(block({{0, 1, 2, 3}}), elastic(), x0.data());
  const double energy = 0.5 * kE * e11 * e11 * kT * lx * w;  // S22 = S12 = 0
  EXPECT_NEAR(ramp_work(b, x0, xe, 2000), energy, 1e-4 * energy);
}

// *MAT_MOONEY-RIVLIN_RUBBER of latex-like constants.
constexpr double kRubberA = 0.2e6, kRubberB = 0.03e6;
Material rubber() {
  Material m;
  m.id = 5;
  m.kind = MaterialKind::Rubber;
  m.density = kRho;
  m.poisson = 0.49;
  m.mooney_rivlin_a = kRubberA;
  m.mooney_rivlin_b = kRubberB;
  m.youngs = 6.0 * (kRubberA + kRubberB);
  return m;
}

TEST(MembraneRubber, SqueezedQuadHoldsWithMooneyRivlinsReaction) {
  // A 2 x 1 quad squeezed to lambda1 = 0.35 along x with the free contraction
  // of uniaxial stress (lambda2 = lambda1^(-1/2)): St. Venant-Kirchhoff would
  // have passed its peak (1/sqrt(3)); the rubber's reaction on the x = L side
  // is -P11 t W, P11 = 2 (lambda - lambda^-2) (A + B / lambda) (1e-10
  // relative), and the thickness stretch 1 / (lambda1 lambda2).
  const double lx = 2.0, w = 1.0, l1 = 0.35, l2 = 1.0 / std::sqrt(l1);
  const std::vector<Vec3> x0 = {{0, 0, 0}, {lx, 0, 0}, {lx, w, 0}, {0, w, 0}};
  std::vector<Vec3> x(4);
  for (int i = 0; i < 4; ++i) x[i] = {l1 * x0[i].x, l2 * x0[i].y, 0.0};
  MembraneBlock b(block({{0, 1, 2, 3}}), rubber(), x0.data());
  std::vector<Vec3> f(4), v(4);
  ForceTotals totals;
  ElementFailure failure;
  ASSERT_TRUE(b.add_forces(x.data(), v.data(), 1e-6, f.data(), totals, failure)) << failure.message;
  const double p11 = 2.0 * (l1 - 1.0 / (l1 * l1)) * (kRubberA + kRubberB / l1);  // < 0
  const double reaction = p11 * kT * w;
  EXPECT_NEAR(f[1].x + f[2].x, -reaction, 1e-10 * std::abs(reaction));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f[i].y, 0.0, 1e-10 * std::abs(reaction));
  double sig[6], e[6];
  b.element_output(0, x.data(), sig, e);
  const double l3 = 1.0 / (l1 * l2);
  EXPECT_NEAR(e[2], 0.5 * (l3 * l3 - 1.0), 1e-12);
  // Cauchy sigma11 = P11 lambda1 / J with J = 1: incompressible.
  EXPECT_NEAR(sig[0], p11 * l1, 1e-10 * std::abs(p11));
}

TEST(MembraneRubber, WorkOfASqueezeAndStretchIsTheStrainEnergy) {
  // Slow linear ramps of the nodes (not a uniaxial path on the way; the
  // law's energy is path independent) to a squeeze lambda1 = 0.5 and to a
  // stretch lambda1 = 2 with lambda2 = lambda1^(-1/2): the work -integral of
  // the power dt equals W t A0, W = A (I1 - 3) + B (I2 - 3),
  // I1 = lambda^2 + 2 / lambda, I2 = 2 lambda + 1 / lambda^2, within 1e-4
  // relative. The stable step uses the small-strain speed sqrt(8 (A + B) / rho).
  const double lx = 2.0, w = 1.0;
  const std::vector<Vec3> x0 = {{0, 0, 0}, {lx, 0, 0}, {lx, w, 0}, {0, w, 0}};
  for (const double l1 : {0.5, 2.0}) {
    const double l2 = 1.0 / std::sqrt(l1);
    std::vector<Vec3> xe(4);
    for (int i = 0; i < 4; ++i) xe[i] = {l1 * x0[i].x, l2 * x0[i].y, 0.0};
    MembraneBlock b(block({{0, 1, 2, 3}}), rubber(), x0.data());
    const double work = ramp_work(b, x0, xe, 4000);
    const double i1 = l1 * l1 + 2.0 / l1, i2 = 2.0 * l1 + 1.0 / (l1 * l1);
    const double energy = (kRubberA * (i1 - 3.0) + kRubberB * (i2 - 3.0)) * kT * lx * w;
    EXPECT_NEAR(work, energy, 1e-4 * energy) << l1;
    const double c = std::sqrt(8.0 * (kRubberA + kRubberB) / kRho);
    EXPECT_NEAR(b.stable_time_step(x0.data()), 1.0 / c, 1e-14 / c);
  }
}

TEST(MembraneViscoelastic, HeldEquibiaxialStretchRelaxesWithThePlaneStressTimeConstant) {
  // A unit square (a quad and, beside it, two triangles) stretched lambda =
  // 1.05 equibiaxially in a step of length zero, then held. The reaction on
  // the x = 1 side is -lambda S11 t W with S11 relaxing from
  // 18 K G0 / (3 K + 4 G0) E to 18 K GI / (3 K + 4 GI) E with the time constant
  // tau = (3 K + 4 G0) / ((3 K + 4 GI) beta). Steps tau / 200; tau read off at
  // t = tau and 2 tau within 1 %, the end points within 1e-10 and 1e-3.
  const std::vector<Vec3> x0 = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  MembraneBlock b(block({{0, 1, 2, 3}, {1, 4, 5, 5}, {1, 5, 2, 2}}), viscoelastic(), x0.data());
  const double lambda = 1.05, e = 0.5 * (lambda * lambda - 1.0);
  std::vector<Vec3> x(6), v(6);
  for (int i = 0; i < 6; ++i) x[i] = lambda * x0[i];
  const double m0 = 18.0 * kK * kG0 / (3.0 * kK + 4.0 * kG0), minf = 18.0 * kK * kGI / (3.0 * kK + 4.0 * kGI);
  const double tau = (3.0 * kK + 4.0 * kG0) / ((3.0 * kK + 4.0 * kGI) * kBeta);
  // S11 from the reactions of the quad (nodes 1, 2 at x = 1 carry both
  // parts) and of the two triangles (nodes 4, 5 at x = 2).
  auto s11 = [&](double dt, double& s_tri) {
    std::vector<Vec3> f(6);
    ForceTotals totals;
    ElementFailure failure;
    EXPECT_TRUE(b.add_forces(x.data(), v.data(), dt, f.data(), totals, failure));
    s_tri = -(f[4].x + f[5].x) / (lambda * kT * 1.0);
    return (f[0].x + f[3].x) / (lambda * kT * 1.0);
  };
  double st;
  const double s0 = s11(0.0, st);
  EXPECT_NEAR(s0, m0 * e, 1e-10 * m0 * e);
  EXPECT_NEAR(st, m0 * e, 1e-10 * m0 * e);
  const double dt = tau / 200.0;
  double s_tau = 0.0, s_2tau = 0.0, s_end = 0.0, st_tau = 0.0;
  for (int n = 1; n <= 2000; ++n) {
    const double s = s11(dt, st);
    if (n == 200) {
      s_tau = s;
      st_tau = st;
    }
    if (n == 400) s_2tau = s;
    s_end = s;
  }
  const double relaxing = (m0 - minf) * e;
  EXPECT_NEAR(-tau / std::log((s_tau - minf * e) / relaxing), tau, 1e-2 * tau);
  EXPECT_NEAR(-2.0 * tau / std::log((s_2tau - minf * e) / relaxing), tau, 1e-2 * tau);
  EXPECT_NEAR(-tau / std::log((st_tau - minf * e) / relaxing), tau, 1e-2 * tau);
  EXPECT_NEAR(s_end, minf * e, 1e-3 * minf * e);  // 10 tau: exp(-10) of the relaxing part
  // The thickness thins at the long-time Poisson ratio: Cauchy = F S F^T / J
  // with J = lambda^2 sqrt(1 + 2 E33), E33 from sigma33 = 0 (1e-3 relative).
  double sig[6], eps[6];
  b.element_output(0, x.data(), sig, eps);
  const double nu_inf = (3.0 * kK - 2.0 * kGI) / (2.0 * (3.0 * kK + kGI));
  const double e33 = -2.0 * nu_inf / (1.0 - nu_inf) * e;
  EXPECT_NEAR(eps[2], e33, 1e-3 * std::abs(e33));
  EXPECT_NEAR(sig[0], minf * e / std::sqrt(1.0 + 2.0 * e33), 1e-3 * minf * e);
}

TEST(MembraneMass, LumpedMassAndStableStep) {
  // A 2 x 1 quad (t = 2 mm) and a right triangle of legs 1 and 0.5 (t = 3 mm):
  // masses rho t A in equal shares; the step min L / c with L = A / longest
  // side (quad) and 2 A / longest side (triangle), c = sqrt(E / (rho (1 - nu^2))).
  // Exact to 1e-14 relative.
  const std::vector<Vec3> x0 = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {3, 0, 0}, {2, 0.5, 0}};
  ElementBlock eb = block({{0, 1, 2, 3}, {1, 4, 5, 5}});
  eb.thickness[1] = 0.003;
  MembraneBlock b(eb, elastic(), x0.data());
  std::vector<double> m(6, 0.0);
  b.lump_mass(m.data());
  const double mq = kRho * kT * 2.0, mt = kRho * 0.003 * 0.25;
  EXPECT_NEAR(m[0], mq / 4, 1e-14 * mq);
  EXPECT_NEAR(m[1], mq / 4 + mt / 3, 1e-14 * mq);
  EXPECT_NEAR(m[4], mt / 3, 1e-14 * mq);
  double total = 0.0;
  for (double mi : m) total += mi;
  EXPECT_NEAR(total, mq + mt, 1e-14 * mq);
  const double c = std::sqrt(kE / (kRho * (1.0 - kNu * kNu)));
  const double l_tri = 2.0 * 0.25 / std::sqrt(1.25), l_quad = 1.0;
  EXPECT_NEAR(b.stable_time_step(x0.data()), std::min(l_tri, l_quad) / c, 1e-14 * l_tri / c);
  // Current geometry: stretched 3 times along y the quad gives 6 / 3 = 2 and
  // the triangle 2 (0.75) / sqrt(1 + 2.25).
  std::vector<Vec3> x(6);
  for (int i = 0; i < 6; ++i) x[i] = {x0[i].x, 3.0 * x0[i].y, 0.0};
  EXPECT_NEAR(b.stable_time_step(x.data()), 1.5 / std::sqrt(3.25) / c, 1e-14 / c);
  // Viscoelastic: c of the short-time moduli from K and G0, not the
  // Material's E and PR.
  MembraneBlock bv(block({{0, 1, 2, 3}}), viscoelastic(), x0.data());
  const double e0 = 9.0 * kK * kG0 / (3.0 * kK + kG0),
               nu0 = (3.0 * kK - 2.0 * kG0) / (2.0 * (3.0 * kK + kG0));
  const double cv = std::sqrt(e0 / (kRho * (1.0 - nu0 * nu0)));
  EXPECT_NEAR(bv.stable_time_step(x0.data()), 1.0 / cv, 1e-14 / cv);
}

// The constructor throws demfem::Error (InvalidInput) naming the element.
void expect_rejected(const ElementBlock& eb, const Material& mat, const std::vector<Vec3>& x0,
                     const std::string& element) {
  try {
    MembraneBlock b(eb, mat, x0.data());
    ADD_FAILURE() << "accepted; expected an error naming " << element;
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::InvalidInput);
    EXPECT_NE(std::string(e.what()).find(element + ":"), std::string::npos) << e.what();
  }
}

TEST(MembraneInput, BadElementsAndMaterialsAreRejectedByElement) {
  const std::vector<Vec3> x0 = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}};
  const std::vector<std::array<int32_t, 4>> good = {{0, 1, 2, 3}, {1, 4, 2, 2}};
  ElementBlock zero_t = block(good, 11);
  zero_t.thickness[1] = 0.0;
  expect_rejected(zero_t, elastic(), x0, "element 12");
  ElementBlock nan_t = block(good, 11);
  nan_t.thickness[0] = std::nan("");
  expect_rejected(nan_t, elastic(), x0, "element 11");
  expect_rejected(block({{0, 1, 2, 3}, {1, 4, 5, 5}}), elastic(), x0, "element 12");  // collinear triangle
  expect_rejected(block({{0, 1, 4, 5}}, 7), elastic(), x0, "element 7");              // collinear quad
  expect_rejected(block({{0, 1, 2, 1}}, 8), elastic(), x0, "element 8");              // repeated node
  expect_rejected(block({{0, 1, -2, 3}}, 9), elastic(), x0, "element 9");             // no such node
  expect_rejected(block({{0, 2, 1, 3}}, 10), elastic(), x0, "element 10");            // not convex
  expect_rejected(block(good, 21), elastic(-1.0), x0, "element 21");
  expect_rejected(block(good, 21), elastic(kE, 0.5), x0, "element 21");
  Material rigid = elastic();
  rigid.kind = MaterialKind::Rigid;
  expect_rejected(block(good, 31), rigid, x0, "element 31");
  Material no_density = elastic();
  no_density.density = 0.0;
  expect_rejected(block(good, 32), no_density, x0, "element 32");
  Material v = viscoelastic();
  v.gi = 2.0 * kG0;
  expect_rejected(block(good, 41), v, x0, "element 41");
  v = viscoelastic();
  v.bulk = 0.0;
  expect_rejected(block(good, 42), v, x0, "element 42");
  v = viscoelastic();
  v.beta = -1.0;
  expect_rejected(block(good, 43), v, x0, "element 43");
  // The good block is accepted, in both materials.
  EXPECT_NO_THROW(MembraneBlock(block(good), elastic(), x0.data()));
  EXPECT_NO_THROW(MembraneBlock(block(good), viscoelastic(), x0.data()));
}

TEST(MembraneInput, CollapsedElementStopsTheRunNamingItAndAFoldGoesOn) {
  const std::vector<Vec3> x0 = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  MembraneBlock b(block({{0, 1, 2, 3}, {1, 4, 5, 5}}, 11), elastic(), x0.data());
  std::vector<Vec3> v(6);
  auto run = [&](const std::vector<Vec3>& x, ElementFailure& failure) {
    std::vector<Vec3> f(6);
    ForceTotals totals;
    return b.add_forces(x.data(), v.data(), 1e-6, f.data(), totals, failure);
  };
  // The triangle squashed onto a line (node 5 onto the side 1-4).
  std::vector<Vec3> x = x0;
  x[5] = {1.5, 0.0, 0.0};
  ElementFailure failure;
  EXPECT_FALSE(run(x, failure));
  EXPECT_EQ(failure.element, 12);
  EXPECT_NE(failure.message.find("element 12"), std::string::npos) << failure.message;
  // The quad's corner 2 pushed through the diagonal 1-3: a fold, which a
  // membrane may make (no bending stiffness); its forces push the corner
  // back out.
  x = x0;
  x[2] = {0.3, 0.3, 0.0};
  failure = {};
  {
    std::vector<Vec3> f(6);
    ForceTotals totals;
    EXPECT_TRUE(b.add_forces(x.data(), v.data(), 1e-6, f.data(), totals, failure)) << failure.message;
    EXPECT_GT(f[2].x, 0.0);
    EXPECT_GT(f[2].y, 0.0);
    // Counted: the point nearest the corner (at least) turned over.
    EXPECT_GE(totals.folded_points, 1);
    EXPECT_LE(totals.folded_points, 4);
  }
  // A non-finite position.
  x = x0;
  x[4].x = std::nan("");
  failure = {};
  EXPECT_FALSE(run(x, failure));
  EXPECT_EQ(failure.element, 12);
  // And the undeformed block runs, nothing folded.
  failure = {};
  EXPECT_TRUE(run(x0, failure));
  {
    std::vector<Vec3> f(6);
    ForceTotals totals;
    EXPECT_TRUE(b.add_forces(x0.data(), v.data(), 1e-6, f.data(), totals, failure));
    EXPECT_EQ(totals.folded_points, 0);
  }
}

}  // namespace
}  // namespace demfem::fem
