// Checks fem/src/shell_bt.cpp (Belytschko-Tsay shells): membrane and bending
// patch tests, objectivity under rigid rotation, the uniaxial stress and its
// strain energy, against closed-form values (the mass, time step, triangles,
// input checks and hourglass control: shell_bt_stability_test.cpp).
#include "demfem/fem/shell_bt.hpp"

#include "fem/shell_support.hpp"

namespace demfem::fem {
namespace {

TEST(ShellPatch, MembraneConstantStrainDistortedQuads) {
  membrane_patch(kPatchQuads, Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
}

TEST(ShellPatch, MembraneConstantStrainInATiltedPlane) {
  membrane_patch(kPatchQuads, rotation({1.0, -2.0, 0.5}, 0.9));
}

// Solves the n x n system a z = r by Gaussian elimination with partial pivoting.
std::vector<double> solve(std::vector<std::vector<double>> a, std::vector<double> r) {
  const size_t n = r.size();
  for (size_t c = 0; c < n; ++c) {
    size_t piv = c;
    for (size_t i = c + 1; i < n; ++i)
      if (std::abs(a[i][c]) > std::abs(a[piv][c])) piv = i;
    std::swap(a[c], a[piv]);
    std::swap(r[c], r[piv]);
    for (size_t i = c + 1; i < n; ++i) {
      const double fct = a[i][c] / a[c][c];
      for (size_t j = c; j < n; ++j) a[i][j] -= fct * a[c][j];
      r[i] -= fct * r[c];
    }
  }
  std::vector<double> z(n);
  for (size_t i = n; i-- > 0;) {
    double s = r[i];
    for (size_t j = i + 1; j < n; ++j) s -= a[i][j] * z[j];
    z[i] = s / a[i][i];
  }
  return z;
}

// Mean-gradient operator of a flat element in the plane z = 0 (global axes).
void b_matrix(const std::vector<Vec3>& x, const std::array<int32_t, 4>& nd, double b1[4], double b2[4]) {
  double xs[4], ys[4];
  for (int i = 0; i < 4; ++i) {
    xs[i] = x[nd[i]].x;
    ys[i] = x[nd[i]].y;
  }
  const double a2 = (xs[2] - xs[0]) * (ys[3] - ys[1]) + (xs[1] - xs[3]) * (ys[2] - ys[0]);
  const double y[4] = {ys[1] - ys[3], ys[2] - ys[0], ys[3] - ys[1], ys[0] - ys[2]};
  const double xx[4] = {xs[3] - xs[1], xs[0] - xs[2], xs[1] - xs[3], xs[2] - xs[0]};
  for (int i = 0; i < 4; ++i) {
    b1[i] = y[i] / a2;
    b2[i] = xx[i] / a2;
  }
}

// Moment resultants (global axes, 2 x 2 in a Mat3) of element k from its
// point stresses: M = sum_q w_q z_q sigma_q, rotated by the element's e1.
Mat3 moments(const ShellBlock& b, size_t k, const std::vector<Vec3>& x, double t) {
  const auto& nd = b.elements().node[k];
  Vec3 e1 = x[nd[1]] - x[nd[0]];
  e1 *= 1.0 / norm(e1);
  const double c = e1.x, s = e1.y;
  double ml[3] = {};
  for (int q = 0; q < ShellBlockTestAccess::nip(b); ++q)
    for (int j = 0; j < 3; ++j)
      ml[j] += ShellBlockTestAccess::weight(b, q, t) * ShellBlockTestAccess::height(b, q, t) *
               ShellBlockTestAccess::point_stress(b, k, q, j);
  Mat3 r, loc;
  r.a[0][0] = c;
  r.a[0][1] = -s;
  r.a[1][0] = s;
  r.a[1][1] = c;
  loc.a[0][0] = ml[0];
  loc.a[1][1] = ml[1];
  loc.a[0][1] = loc.a[1][0] = ml[2];
  return r * loc * r.transpose();
}

// Bending patch: nodal angular velocities linear in position (a constant
// curvature rate kx, ky, kxy in the plane z = 0) and the transverse nodal
// velocities that make every quad's transverse shear zero (solved for; the
// Kirchhoff vz = -(kx x^2 + ky y^2 + kxy x y) / 2 does so only on
// parallelograms); positions stay at x0. Every element's moments
// M = D kappa dt to 1e-8, exact for NIP >= 2 (the stress is linear in z;
// Gauss integrates z^2 exactly), zero for NIP 1; no membrane stress; for
// the quads no transverse shear and a zero net moment on the centre node.
void bending_patch(const std::vector<std::array<int32_t, 4>>& elements, int nip) {
  Nodes n(patch_nodes());
  const double kx = 3.0e-3, ky = -1.0e-3, kxy = 2.0e-3, dt = 0.25;
  for (size_t i = 0; i < n.size(); ++i) {
    const double x = n.x0[i].x, y = n.x0[i].y;
    n.w[i] = {-(ky * y + 0.5 * kxy * x), kx * x + 0.5 * kxy * y, 0.0};
  }
  // vz at the nodes (node 0 held at 0): per element b1.vz = -wy(centre), b2.vz = wx(centre).
  const size_t nu = n.size() - 1;
  std::vector<std::vector<double>> a;
  std::vector<double> r;
  for (const auto& nd : elements) {
    double b1[4], b2[4];
    b_matrix(n.x0, nd, b1, b2);
    const bool tri = nd[2] == nd[3];
    const double cw[4] = {tri ? 1.0 / 3 : 0.25, tri ? 1.0 / 3 : 0.25, tri ? 1.0 / 6 : 0.25,
                          tri ? 1.0 / 6 : 0.25};
    std::vector<double> rx(nu, 0.0), ry(nu, 0.0);
    double wxc = 0.0, wyc = 0.0;
    for (int i = 0; i < 4; ++i) {
      if (nd[i] > 0) {
        rx[nd[i] - 1] += b1[i];
        ry[nd[i] - 1] += b2[i];
      }
      wxc += cw[i] * n.w[nd[i]].x;
      wyc += cw[i] * n.w[nd[i]].y;
    }
    a.push_back(rx);
    r.push_back(-wyc);
    a.push_back(ry);
    r.push_back(wxc);
  }
  const bool triangles = a.size() > nu;
  if (triangles) {  // more equations than unknowns: least squares
    std::vector<std::vector<double>> ata(nu, std::vector<double>(nu, 0.0));
    std::vector<double> atr(nu, 0.0);
    for (size_t e = 0; e < a.size(); ++e)
      for (size_t i = 0; i < nu; ++i) {
        atr[i] += a[e][i] * r[e];
        for (size_t j = 0; j < nu; ++j) ata[i][j] += a[e][i] * a[e][j];
      }
    a = ata;
    r = atr;
  }
  const std::vector<double> vz = solve(a, r);
  for (size_t i = 1; i < n.size(); ++i) n.v[i].z = vz[i - 1];

  ShellBlock b(block(elements), elastic(), section(nip), hourglass(4, 0.1), n.x0.data());
  ForceTotals totals;
  ASSERT_TRUE(forces(b, n, dt, totals));
  const double dflex = kE * kT * kT * kT / (12.0 * (1.0 - kNu * kNu));
  Mat3 expect;  // D [(1 - nu) kappa + nu tr(kappa) I] dt, kappa the curvature tensor
  expect.a[0][0] = dflex * (kx + kNu * ky) * dt;
  expect.a[1][1] = dflex * (kNu * kx + ky) * dt;
  expect.a[0][1] = expect.a[1][0] = dflex * (1.0 - kNu) * 0.5 * kxy * dt;
  for (size_t k = 0; k < b.size(); ++k) {
    const Mat3 mk = moments(b, k, n.x, kT);
    if (nip == 1) {
      EXPECT_EQ(max_abs(mk), 0.0);  // one point at the mid-surface carries no moment
    } else {
      EXPECT_LE(max_diff(mk, expect), 1e-8 * max_abs(expect)) << "element " << k << " nip " << nip;
    }
    // No membrane stress, no transverse shear.
    double s[6], e[6];
    b.element_output(k, n.x.data(), s, e);
    const double sbend = 6.0 * max_abs(expect) / (kT * kT);  // surface bending stress
    const double in_plane = std::max({std::abs(s[0]), std::abs(s[1]), std::abs(s[2]), std::abs(s[3])});
    EXPECT_LE(in_plane, 1e-10 * sbend) << "element " << k;
    if (!triangles) {
      EXPECT_LE(std::max(std::abs(s[4]), std::abs(s[5])), 1e-10 * sbend) << "element " << k;
    }
  }
  // Triangles: no continuous vz makes the shear of all 8 vanish (16
  // conditions on 8 values), so their nodal moments carry a shear part.
  if (nip == 1 || triangles) return;
  // The centre node's net moment and force vanish (1e-10 of the boundary ones).
  double mmax = 0.0;
  for (size_t i = 0; i < n.size(); ++i)
    if (i != kCentre) mmax = std::max(mmax, norm(n.m[i]));
  EXPECT_GT(mmax, 0.0);
  EXPECT_LE(norm(n.m[kCentre]), 1e-10 * mmax);
}

class ShellBendingPatch : public ::testing::TestWithParam<int> {};

TEST_P(ShellBendingPatch, ConstantCurvatureQuads) { bending_patch(kPatchQuads, GetParam()); }
TEST_P(ShellBendingPatch, ConstantCurvatureTriangles) { bending_patch(kPatchTriangles, GetParam()); }

INSTANTIATE_TEST_SUITE_P(ShellNip, ShellBendingPatch, ::testing::Values(1, 2, 3, 5, 10));

// One distorted quad with a stress state of every kind (membrane, bending,
// transverse shear, hourglass) from one step of random velocities.
struct Prestressed {
  Nodes n{{{0.1, 0.0, 0.0}, {1.2, 0.1, 0.0}, {1.0, 0.9, 0.0}, {-0.1, 1.1, 0.0}}};
  ShellBlock b{block({{0, 1, 2, 3}}), elastic(), section(3), hourglass(4, 0.1), n.x0.data()};
  Prestressed() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (size_t i = 0; i < 4; ++i) {
      n.v[i] = {1e-3 * u(rng), 1e-3 * u(rng), 1e-3 * u(rng)};
      n.w[i] = {1e-3 * u(rng), 1e-3 * u(rng), 1e-3 * u(rng)};
    }
    ForceTotals totals;
    forces(b, n, 1.0, totals);  // at x0: the step's rates, no motion
    for (size_t i = 0; i < 4; ++i) n.v[i] = n.w[i] = {};
  }
};

TEST(ShellObjectivity, RigidRotationOfAnUnstressedElementGivesNoStressNoForce) {
  Nodes n({{0.1, 0.0, 0.0}, {1.2, 0.1, 0.0}, {1.0, 0.9, 0.0}, {-0.1, 1.1, 0.0}});
  ShellBlock b(block({{0, 1, 2, 3}}), elastic(), section(3), hourglass(4, 0.1), n.x0.data());
  const double dt = 1e-3, angle = std::numbers::pi / 6;
  const Vec3 axis{1.0, 2.0, 3.0}, c{0.5, 0.5, 0.0};
  const Vec3 omega = (angle / dt / norm(axis)) * axis;
  const Mat3 r = rotation(axis, angle);
  for (size_t i = 0; i < 4; ++i) {
    n.x[i] = c + r * (n.x0[i] - c);
    n.v[i] = cross(omega, n.x[i] - c);
    n.w[i] = omega;
  }
  ForceTotals totals;
  ASSERT_TRUE(forces(b, n, dt, totals));
  // A strain of 1 would give forces E t L = 7e8: round-off only (|v| dt ~ 0.5).
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_LE(norm(n.f[i]), 1e-12 * kE * kT) << i;
    EXPECT_LE(norm(n.m[i]), 1e-12 * kE * kT) << i;
  }
  double s[6], e[6];
  b.element_output(0, n.x.data(), s, e);
  EXPECT_LE(max_abs(from_voigt(s)), 1e-12 * kE);
  EXPECT_LE(max_abs(from_voigt(e)), 1e-12);
}

TEST(ShellObjectivity, StressAndForcesRotateWithTheElement) {
  // 30 degrees in one step and in 30 steps of one degree: the corotational
  // stress is carried along, so stress, forces and moments are those before
  // the rotation, rotated (1e-12 of their largest).
  for (int steps : {1, 30}) {
    Prestressed p;
    ForceTotals t0;
    ASSERT_TRUE(forces(p.b, p.n, 1e-3, t0));  // the forces of the stored state
    const std::vector<Vec3> f0 = p.n.f, m0 = p.n.m;
    double s0[6], e0[6];
    p.b.element_output(0, p.n.x.data(), s0, e0);
    const Vec3 axis{-1.0, 2.0, 0.5}, c{0.3, 0.4, -0.2};
    const double angle = std::numbers::pi / 6, dt = 1e-3;
    const Vec3 omega = (angle / steps / dt / norm(axis)) * axis;
    for (int s = 1; s <= steps; ++s) {
      const Mat3 r = rotation(axis, angle * s / steps);
      for (size_t i = 0; i < 4; ++i) {
        p.n.x[i] = c + r * (p.n.x0[i] - c);
        p.n.v[i] = cross(omega, p.n.x[i] - c);
        p.n.w[i] = omega;
      }
      ForceTotals t;
      ASSERT_TRUE(forces(p.b, p.n, dt, t));
    }
    const Mat3 r = rotation(axis, angle);
    double fmax = 0.0, mmax = 0.0;
    for (size_t i = 0; i < 4; ++i) {
      fmax = std::max(fmax, norm(f0[i]));
      mmax = std::max(mmax, norm(m0[i]));
    }
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_LE(norm(p.n.f[i] - r * f0[i]), 1e-12 * fmax) << steps << " steps, node " << i;
      EXPECT_LE(norm(p.n.m[i] - r * m0[i]), 1e-12 * mmax) << steps << " steps, node " << i;
    }
    double s1[6], e1[6];
    p.b.element_output(0, p.n.x.data(), s1, e1);
    const Mat3 srot = r * from_voigt(s0) * r.transpose(), erot = r * from_voigt(e0) * r.transpose();
    EXPECT_LE(max_diff(from_voigt(s1), srot), 1e-12 * max_abs(srot)) << steps;
    EXPECT_LE(max_diff(from_voigt(e1), erot), 1e-12 * max_abs(erot)) << steps;
  }
}

TEST(ShellUniaxial, StressAndStrainEnergyUnderSlowStretch) {
  // A 2 x 1 rectangle stretched along x with vx = rate x0, vy = -nu rate y0
  // (uniaxial stress), 1000 steps, x = x0 + t v. Stress: the sums of the
  // current-configuration rates, sigma_x = sum (C11 dx + C12 dy) dt with
  // dx = rate / (1 + rate t), dy = -nu rate / (1 - nu rate t), to 1e-12;
  // to first order sigma_x = E eps, sigma_y = 0.
  Nodes n({{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {2.0, 1.0, 0.0}, {0.0, 1.0, 0.0}});
  ShellBlock b(block({{0, 1, 2, 3}}), elastic(), section(2), hourglass(4, 0.1), n.x0.data());
  const int steps = 1000;
  const double eps_total = 1e-7, dt = 1e-4, rate = eps_total / (steps * dt);
  for (size_t i = 0; i < 4; ++i) n.v[i] = {rate * n.x0[i].x, -kNu * rate * n.x0[i].y, 0.0};
  const double c11 = kE / (1 - kNu * kNu), c12 = kNu * c11;
  double sx = 0.0, sy = 0.0, ex = 0.0, ey = 0.0, work = 0.0, p_prev = 0.0;
  for (int s = 1; s <= steps; ++s) {
    const double time = s * dt;
    for (size_t i = 0; i < 4; ++i) n.x[i] = n.x0[i] + time * n.v[i];
    ForceTotals totals;
    ASSERT_TRUE(forces(b, n, dt, totals));
    const double dx = rate / (1.0 + rate * time), dy = -kNu * rate / (1.0 - kNu * rate * time);
    sx += (c11 * dx + c12 * dy) * dt;
    sy += (c12 * dx + c11 * dy) * dt;
    ex += dx * dt;
    ey += dy * dt;
    // Trapezoid of the power of the forces before and after the step, both
    // with this step's (constant) velocities, as Structure does.
    work -= 0.5 * dt * (p_prev + totals.internal_power);
    p_prev = totals.internal_power;
    EXPECT_LE(totals.internal_power, 0.0);  // loading: internal forces do negative work
  }
  double st[6], e[6];
  b.element_output(0, n.x.data(), st, e);
  EXPECT_NEAR(st[0], sx, 1e-12 * sx);
  EXPECT_NEAR(st[1], sy, 1e-12 * sx);
  EXPECT_NEAR(st[0], kE * eps_total, 1e-6 * kE * eps_total);  // first order in eps
  EXPECT_NEAR(st[1], 0.0, 1e-6 * kE * eps_total);
  EXPECT_NEAR(e[0], ex, 1e-12 * ex);
  EXPECT_NEAR(e[1], ey, 1e-12 * ex);
  EXPECT_NEAR(e[2], -kNu / (1 - kNu) * (ex + ey), 1e-12 * ex);
  // Internal work = strain energy 1/2 sigma : eps V (V = 2 t) to 1e-6 (the
  // geometric change of a 1e-7 strain is below that).
  const double energy = 0.5 * (st[0] * e[0] + st[1] * e[1]) * 2.0 * kT;
  EXPECT_NEAR(work, energy, 1e-6 * energy);
}

}  // namespace
}  // namespace demfem::fem
