// Shared by the Belytschko-Tsay shell tests (tests/fem/shell_bt*_test.cpp):
// material and section constants, access to the integration points, node
// sets, small 3x3 algebra and the patch meshes. Not a test file: the suite
// globs only *.cpp.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/fem/shell_bt.hpp"
#include "support/fem_builders.hpp"

namespace demfem::fem {

// The stresses of the through-thickness points (the friend of ShellBlock).
struct ShellBlockTestAccess {
  static int nip(const ShellBlock& b) { return b.nip_; }
  // In-plane stress c (xx, yy, xy, corotational frame) of point q of element k.
  static double point_stress(const ShellBlock& b, size_t k, int q, int c) {
    return b.state_[k * b.stride_ + 3 * static_cast<size_t>(q) + static_cast<size_t>(c)];
  }
  // Height of point q in element k (thickness t).
  static double height(const ShellBlock& b, int q, double t) { return b.zeta_[q] * t; }
  static double weight(const ShellBlock& b, int q, double t) { return b.weight_[q] * t; }
  // Transverse shear stress xz (c = 0), yz (c = 1), corotational frame.
  static double shear_stress(const ShellBlock& b, size_t k, int c) {
    return b.state_[k * b.stride_ + 3 * static_cast<size_t>(b.nip_) + static_cast<size_t>(c)];
  }
};

namespace {

constexpr double kE = 70.0e9, kNu = 0.3, kRho = 2700.0, kT = 0.01;

Material elastic(double youngs = kE, double poisson = kNu) { return test::elastic(5, kRho, youngs, poisson); }

ElementBlock block(const std::vector<std::array<int32_t, 4>>& nodes, double thickness = kT,
                   int64_t first_id = 11) {
  ElementBlock b;
  b.part = 0;
  for (size_t k = 0; k < nodes.size(); ++k) {
    b.id.push_back(first_id + static_cast<int64_t>(k));
    b.node.push_back(nodes[k]);
    b.thickness.push_back(thickness);
  }
  return b;
}

ShellSectionParams section(int nip = 2) {
  ShellSectionParams s;
  s.nip = nip;
  return s;
}

HourglassControl hourglass(int ihq = 4, double qm = 0.1) {
  HourglassControl h;
  h.ihq = ihq;
  h.qm = qm;
  return h;
}

// Nodal arrays of one test; forces and moments cleared before each call.
struct Nodes {
  std::vector<Vec3> x0, x, v, w, f, m;
  explicit Nodes(std::vector<Vec3> p) : x0(p), x(p), v(p.size()), w(p.size()), f(p.size()), m(p.size()) {}
  size_t size() const { return x.size(); }
};

bool forces(ShellBlock& b, Nodes& n, double dt, ForceTotals& totals) {
  std::fill(n.f.begin(), n.f.end(), Vec3{});
  std::fill(n.m.begin(), n.m.end(), Vec3{});
  ElementFailure failure;
  const bool ok =
      b.add_forces(n.x.data(), n.v.data(), n.w.data(), dt, n.f.data(), n.m.data(), totals, failure);
  EXPECT_TRUE(ok) << failure.message;
  return ok;
}

// 3 x 3 matrices for rotations and velocity gradients.
struct Mat3 {
  double a[3][3] = {};
  Vec3 operator*(const Vec3& v) const {
    return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z, a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
            a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
  }
  Mat3 operator*(const Mat3& o) const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r.a[i][j] += a[i][k] * o.a[k][j];
    return r;
  }
  Mat3 transpose() const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.a[i][j] = a[j][i];
    return r;
  }
};

[[maybe_unused]] Mat3 rotation(Vec3 axis, double angle) {
  axis *= 1.0 / norm(axis);
  const double c = std::cos(angle), s = std::sin(angle), C = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  Mat3 r;
  r.a[0][0] = c + x * x * C;
  r.a[0][1] = x * y * C - z * s;
  r.a[0][2] = x * z * C + y * s;
  r.a[1][0] = y * x * C + z * s;
  r.a[1][1] = c + y * y * C;
  r.a[1][2] = y * z * C - x * s;
  r.a[2][0] = z * x * C - y * s;
  r.a[2][1] = z * y * C + x * s;
  r.a[2][2] = c + z * z * C;
  return r;
}

// Symmetric tensor in the output order xx, yy, zz, xy, yz, zx.
Mat3 from_voigt(const double s[6]) {
  Mat3 t;
  t.a[0][0] = s[0];
  t.a[1][1] = s[1];
  t.a[2][2] = s[2];
  t.a[0][1] = t.a[1][0] = s[3];
  t.a[1][2] = t.a[2][1] = s[4];
  t.a[2][0] = t.a[0][2] = s[5];
  return t;
}

double max_abs(const Mat3& t) {
  double r = 0.0;
  for (const auto& row : t.a)
    for (double v : row) r = std::max(r, std::abs(v));
  return r;
}

double max_diff(const Mat3& a, const Mat3& b) {
  double r = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r = std::max(r, std::abs(a.a[i][j] - b.a[i][j]));
  return r;
}

// Plane stress in the plane z = 0 of a 2D strain (xx, yy, xy tensor).
Mat3 plane_stress(double exx, double eyy, double exy, double E = kE, double nu = kNu) {
  const double c = E / (1.0 - nu * nu);
  Mat3 s;
  s.a[0][0] = c * (exx + nu * eyy);
  s.a[1][1] = c * (nu * exx + eyy);
  s.a[0][1] = s.a[1][0] = E / (1.0 + nu) * exy;
  return s;
}

// The 2 x 2 patch with its centre node off-centre (indices row-major).
std::vector<Vec3> patch_nodes() {
  return {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {1.23, 0.81, 0.0},
          {2.0, 1.0, 0.0}, {0.0, 2.0, 0.0}, {1.0, 2.0, 0.0}, {2.0, 2.0, 0.0}};
}
const std::vector<std::array<int32_t, 4>> kPatchQuads = {
    {0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
// The same patch cut into 8 triangles (N3 = N4).
const std::vector<std::array<int32_t, 4>> kPatchTriangles = {{0, 1, 4, 4}, {0, 4, 3, 3}, {1, 2, 5, 5},
                                                             {1, 5, 4, 4}, {3, 4, 7, 7}, {3, 7, 6, 6},
                                                             {4, 5, 8, 8}, {4, 8, 7, 7}};
constexpr int32_t kCentre = 4;

// Membrane patch: a uniform in-plane velocity gradient L (the plane z = 0
// carried by the rotation q) over one step, x = x0 + dt L x0, v = L x0.
[[maybe_unused]] void membrane_patch(const std::vector<std::array<int32_t, 4>>& elements, const Mat3& q) {
  Nodes n(patch_nodes());
  for (Vec3& p : n.x0) p = q * p;
  Mat3 l2;  // in-plane gradient [1/s]
  l2.a[0][0] = 2.0e-3;
  l2.a[0][1] = 0.7e-3;
  l2.a[1][0] = -0.3e-3;
  l2.a[1][1] = -1.1e-3;
  const Mat3 l = q * l2 * q.transpose();
  const double dt = 0.5;
  for (size_t i = 0; i < n.size(); ++i) {
    n.v[i] = l * n.x0[i];
    n.x[i] = n.x0[i] + dt * n.v[i];
  }
  ShellBlock b(block(elements), elastic(), section(3), hourglass(4, 0.1), n.x0.data());
  ForceTotals totals;
  ASSERT_TRUE(forces(b, n, dt, totals));
  // The rate of deformation of the step in the current configuration:
  // grad v = L2 (I + dt L2)^-1 in the plane.
  const double a = 1.0 + dt * l2.a[0][0], bb = dt * l2.a[0][1], c = dt * l2.a[1][0],
               d = 1.0 + dt * l2.a[1][1];
  const double det = a * d - bb * c;
  const double inv[2][2] = {{d / det, -bb / det}, {-c / det, a / det}};
  double gv[2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) gv[i][j] = l2.a[i][0] * inv[0][j] + l2.a[i][1] * inv[1][j];
  const double exx = gv[0][0] * dt, eyy = gv[1][1] * dt, exy = 0.5 * (gv[0][1] + gv[1][0]) * dt;
  const Mat3 sigma = q * plane_stress(exx, eyy, exy) * q.transpose();
  Mat3 eps2;
  eps2.a[0][0] = exx;
  eps2.a[1][1] = eyy;
  eps2.a[0][1] = eps2.a[1][0] = exy;
  eps2.a[2][2] = -kNu / (1.0 - kNu) * (exx + eyy);
  const Mat3 eps = q * eps2 * q.transpose();
  // Every element: stress C : eps to 1e-10 of its largest component, strain likewise.
  for (size_t k = 0; k < b.size(); ++k) {
    double s[6], e[6];
    b.element_output(k, n.x.data(), s, e);
    EXPECT_LE(max_diff(from_voigt(s), sigma), 1e-10 * max_abs(sigma)) << "element " << k;
    EXPECT_LE(max_diff(from_voigt(e), eps), 1e-10 * max_abs(eps)) << "element " << k;
  }
  // The centre node's net force vanishes to 1e-10 of the largest boundary force.
  double fmax = 0.0;
  for (size_t i = 0; i < n.size(); ++i)
    if (i != kCentre) fmax = std::max(fmax, norm(n.f[i]));
  EXPECT_GT(fmax, 0.0);
  EXPECT_LE(norm(n.f[kCentre]), 1e-10 * fmax);
  EXPECT_LE(norm(n.m[kCentre]), 1e-10 * fmax * 1.0);  // moments ~ force x length 1
  // Linear velocity: no hourglass rate, no hourglass power.
  EXPECT_LE(std::abs(totals.hourglass_power), 1e-14 * std::abs(totals.internal_power));
  // Power of the forces is minus the deformation power sum A t sigma : d.
  double area = 0.0;
  for (const auto& nd : elements) {
    const Vec3 p1 = n.x[nd[0]], p2 = n.x[nd[1]], p3 = n.x[nd[2]], p4 = n.x[nd[3]];
    area += 0.5 * norm(cross(p3 - p1, p4 - p2));
  }
  double sd = 0.0;  // sigma : d (sigma_zz = 0: eps_zz does no work)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sd += sigma.a[i][j] * eps.a[i][j] / dt;
  EXPECT_NEAR(totals.internal_power, -area * kT * sd, 1e-10 * area * kT * std::abs(sd));
}

}  // namespace
}  // namespace demfem::fem
