// Belytschko-Tsay shells: see shell_bt.hpp for the formulation, the energy
// convention and the hourglass and rotary-inertia choices.
#include "demfem/fem/shell_bt.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "demfem/base/status.hpp"

namespace demfem::fem {
namespace {

constexpr double kHg[4] = {1.0, -1.0, 1.0, -1.0};
constexpr int kMaxNip = 10;

// Offsets in an element's block of state_ (after the 3 nip point stresses).
constexpr size_t kShear = 0, kHgState = 2, kStrain = 7, kNormal = 12, kTail = 15;

// Gauss-Legendre rule of n points on [-1, 1] (Newton on P_n from the usual
// cosine guesses; converged to round-off for n <= 10).
void gauss_legendre(int n, double* x, double* w) {
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);  // P_n' from P_n = p1, P_{n-1} = p0
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-17) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

std::string element_name(const ElementBlock& e, size_t k) { return "element " + std::to_string(e.id[k]); }

[[noreturn]] void invalid(const ElementBlock& e, size_t k, const std::string& why) {
  throw Error(Status::InvalidInput, element_name(e, k) + ": " + why);
}

// The corotational frame of a quad (x3 = x4 for a triangle) and its local
// in-plane coordinates relative to node 1; returns 2 A (0 if collapsed).
struct Local {
  Vec3 e1, e2, e3;
  double xl[4], yl[4];
  double two_area;
};

bool local_frame(const Vec3 (&p)[4], Local& l) {
  const Vec3 n = cross(p[2] - p[0], p[3] - p[1]);
  const double nn = norm(n);
  if (!(nn > 0.0)) return false;
  l.e3 = (1.0 / nn) * n;
  const Vec3 d21 = p[1] - p[0];
  Vec3 e1 = d21 - dot(d21, l.e3) * l.e3;
  const double n1 = norm(e1);
  if (!(n1 > 0.0)) return false;
  l.e1 = (1.0 / n1) * e1;
  l.e2 = cross(l.e3, l.e1);
  for (int i = 0; i < 4; ++i) {
    const Vec3 d = p[i] - p[0];
    l.xl[i] = dot(l.e1, d);
    l.yl[i] = dot(l.e2, d);
  }
  l.two_area = nn;
  return true;
}

// R s R^T for a symmetric local tensor (xx, yy, xy, yz, xz with zz given),
// R = [e1 e2 e3], written in the order xx, yy, zz, xy, yz, zx.
void to_global(const Vec3& e1, const Vec3& e2, const Vec3& e3, double sxx, double syy, double szz, double sxy,
               double syz, double sxz, double out[6]) {
  const double s[3][3] = {{sxx, sxy, sxz}, {sxy, syy, syz}, {sxz, syz, szz}};
  const Vec3 e[3] = {e1, e2, e3};
  double r[3][3];  // r[i][a] = e_a[i]
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 3; ++a) r[i][a] = e[a][i];
  auto comp = [&](int i, int j) {
    double v = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) v += r[i][a] * s[a][b] * r[j][b];
    return v;
  };
  out[0] = comp(0, 0);
  out[1] = comp(1, 1);
  out[2] = comp(2, 2);
  out[3] = comp(0, 1);
  out[4] = comp(1, 2);
  out[5] = comp(2, 0);
}

// The step's failures, out of the element loop (cold).
[[gnu::noinline]] bool inverted(const ElementBlock& e, size_t k, double area, double along, double area0,
                                ElementFailure& failure) {
  const std::array<int32_t, 4>& nd = e.node[k];
  std::ostringstream os;
  os << element_name(e, k) << " turned inside out at node indices " << nd[0] << ", " << nd[1] << ", " << nd[2]
     << ", " << nd[3] << " (area " << area << " with its normal " << (along < 0.0 ? "reversed" : "lost")
     << " against the last step; initial area " << area0 << ")";
  failure.element = e.id[k];
  failure.message = os.str();
  return false;
}

[[gnu::noinline]] bool not_finite(const ElementBlock& e, size_t k, ElementFailure& failure) {
  const std::array<int32_t, 4>& nd = e.node[k];
  std::ostringstream os;
  os << element_name(e, k) << " turned inside out at node indices " << nd[0] << ", " << nd[1] << ", " << nd[2]
     << ", " << nd[3] << " or was given non-finite positions or velocities: its forces are not finite";
  failure.element = e.id[k];
  failure.message = os.str();
  return false;
}

// The membrane forces and moments per unit length of one element: its
// stresses at the NIP points through the thickness updated by the strain
// increments (the mid-surface's plus z times the curvature's), and summed.
struct Resultants {
  double nx = 0.0, ny = 0.0, nxy = 0.0, mx = 0.0, my = 0.0, mxy = 0.0;
};
struct StrainIncrements {
  double ex, ey, exy;  // of the mid-surface
  double kx, ky, kxy;  // of the curvature
};

[[gnu::always_inline]] inline Resultants through_thickness(double* st, int nip, const double* zeta,
                                                           const double* weight, double t, double c11,
                                                           double c12, double g, const StrainIncrements& d) {
  Resultants r;
  for (int q = 0; q < nip; ++q) {
    const double z = zeta[q] * t, wq = weight[q] * t;
    const double ex = d.ex + z * d.kx, ey = d.ey + z * d.ky, exy = d.exy + z * d.kxy;
    double* s = st + 3 * q;
    const double sx = s[0] + c11 * ex + c12 * ey;
    const double sy = s[1] + c12 * ex + c11 * ey;
    const double sxy = s[2] + g * exy;
    s[0] = sx;
    s[1] = sy;
    s[2] = sxy;
    r.nx += wq * sx;
    r.ny += wq * sy;
    r.nxy += wq * sxy;
    r.mx += wq * z * sx;
    r.my += wq * z * sy;
    r.mxy += wq * z * sxy;
  }
  return r;
}

// The hourglass mode's shape gamma = h - (h . x) b - (h . y) b of a quad and
// the rates of its five hourglass modes (membrane x, y, out of plane,
// bending about x, y).
struct HourglassRates {
  double gam[4];
  double qmx = 0.0, qmy = 0.0, qw = 0.0, qbx = 0.0, qby = 0.0;
};

[[gnu::always_inline]] inline HourglassRates hourglass_rates(const double* xl, const double* yl,
                                                             const double* b1, const double* b2,
                                                             const double* vx, const double* vy,
                                                             const double* vz, const double* wx,
                                                             const double* wy) {
  HourglassRates r;
  const double hx = xl[0] - xl[1] + xl[2] - xl[3];
  const double hy = yl[0] - yl[1] + yl[2] - yl[3];
  for (int i = 0; i < 4; ++i) {
    r.gam[i] = kHg[i] - hx * b1[i] - hy * b2[i];
    r.qmx += r.gam[i] * vx[i];
    r.qmy += r.gam[i] * vy[i];
    r.qw += r.gam[i] * vz[i];
    r.qbx += r.gam[i] * wx[i];
    r.qby += r.gam[i] * wy[i];
  }
  return r;
}

// Stiffness hourglass control (IHQ 4, 5): the five hourglass forces hs grow
// with the rates, with QM E for the membrane and bending modes and QM k G
// for the out-of-plane one.
[[gnu::always_inline]] inline void stiffness_hourglass(double qm_e, double qm_kg, double t, double area,
                                                       const double* b1, const double* b2, double dt,
                                                       const HourglassRates& r, double* hs) {
  double bb = 0.0;
  for (int i = 0; i < 4; ++i) bb += b1[i] * b1[i] + b2[i] * b2[i];
  const double cm = qm_e * t * area * bb / 8.0 * dt;
  const double cwt = qm_kg * t * t * t * bb / 12.0 * dt;
  const double cb = qm_e * t * t * t * area * bb / 192.0 * dt;
  hs[0] += cm * r.qmx;
  hs[1] += cm * r.qmy;
  hs[2] += cwt * r.qw;
  hs[3] += cb * r.qbx;
  hs[4] += cb * r.qby;
}

}  // namespace

ShellBlock::ShellBlock(ElementBlock elements, const Material& material, ShellSectionParams section,
                       HourglassControl hourglass, const Vec3* x0, BulkViscosity bulk_viscosity)
    : e_(std::move(elements)), mat_(material), sec_(section), hg_(hourglass), bulk_(bulk_viscosity) {
  const size_t m = e_.size();
  if (e_.node.size() != m || e_.thickness.size() != m)
    throw Error(Status::InvalidInput, "shell block of part " + std::to_string(e_.part) +
                                          ": ids, nodes and thicknesses differ in number");
  if (m > 0 && x0 == nullptr)
    throw Error(Status::InvalidInput, element_name(e_, 0) + ": no initial node positions given");
  // Block-wide checks, reported against the first element (the part's).
  if (m > 0) {
    if (mat_.kind != MaterialKind::Elastic)
      invalid(e_, 0,
              "Belytschko-Tsay shells take *MAT_ELASTIC; material " + std::to_string(mat_.id) + " is " +
                  (mat_.kind == MaterialKind::Rigid ? std::string("*MAT_RIGID")
                   : mat_.kind == MaterialKind::Viscoelastic
                       ? std::string("*MAT_VISCOELASTIC (use a membrane section)")
                   : mat_.kind == MaterialKind::Rubber
                       ? std::string("*MAT_MOONEY-RIVLIN_RUBBER (use a membrane section)")
                       : "of kind " + std::to_string(static_cast<int>(mat_.kind))));
    if (!(mat_.youngs > 0.0) || !std::isfinite(mat_.youngs))
      invalid(e_, 0, "Young's modulus E of material " + std::to_string(mat_.id) + " must be > 0");
    if (!(mat_.density > 0.0) || !std::isfinite(mat_.density))
      invalid(e_, 0, "density RO of material " + std::to_string(mat_.id) + " must be > 0");
    if (!(mat_.poisson > -1.0 && mat_.poisson < 0.5))
      invalid(e_, 0, "Poisson's ratio PR of material " + std::to_string(mat_.id) + " must be in (-1, 0.5)");
    if (sec_.nip < 1 || sec_.nip > kMaxNip)
      invalid(e_, 0,
              "NIP = " + std::to_string(sec_.nip) +
                  " points through the thickness (*SECTION_SHELL) is outside 1..10");
    if (!(sec_.shear_factor > 0.0) || !std::isfinite(sec_.shear_factor))
      invalid(e_, 0, "shear factor SHRF of its section must be > 0");
    if (hg_.ihq < 0 || hg_.ihq > 5)
      invalid(e_, 0,
              "hourglass type IHQ = " + std::to_string(hg_.ihq) +
                  " is not one of 0-3 (viscous) or 4-5 (stiffness) for Belytschko-Tsay shells");
    if (!(hg_.qm >= 0.0) || !std::isfinite(hg_.qm)) invalid(e_, 0, "hourglass coefficient QM must be >= 0");
    if (const FieldCheck bad = bulk_.check())
      invalid(e_, 0, "bulk viscosity (*CONTROL_BULK_VISCOSITY) " + bad->field + " " + bad->rule);
  }
  nip_ = std::clamp(sec_.nip, 1, kMaxNip);
  stiffness_hg_ = hg_.ihq >= 4;
  double gx[kMaxNip], gw[kMaxNip];
  gauss_legendre(nip_, gx, gw);
  for (int p = 0; p < nip_; ++p) {
    zeta_[p] = 0.5 * gx[p];
    weight_[p] = 0.5 * gw[p];
  }
  const double E = mat_.youngs, nu = mat_.poisson;
  c11_ = E / (1.0 - nu * nu);
  c12_ = nu * c11_;
  g_ = E / (2.0 * (1.0 + nu));
  kg_ = sec_.shear_factor * g_;
  wave_speed_ = std::sqrt(E / (mat_.density * (1.0 - nu * nu)));
  volumetric_ = (1.0 - 2.0 * nu) / (1.0 - nu);

  area0_.assign(m, 0.0);
  rot_ratio_.assign(m, 0.0);
  hg_visc_.assign(m, 0.0);
  stride_ = 3 * static_cast<size_t>(nip_) + kTail;
  state_.assign(m * stride_, 0.0);

  const double lam_c = std::max(E / (1.0 - nu), E / (1.0 + nu));  // largest eigenvalue of C
  for (size_t k = 0; k < m; ++k) {
    const std::array<int32_t, 4>& nd = e_.node[k];
    for (int32_t a : nd)
      if (a < 0) invalid(e_, k, "negative node index " + std::to_string(a));
    const bool tri = nd[2] == nd[3];
    if (nd[0] == nd[1] || nd[0] == nd[2] || nd[1] == nd[2] || (!tri && (nd[3] == nd[0] || nd[3] == nd[1])))
      invalid(e_, k, "a node repeats (only N3 = N4, a triangle, is allowed)");
    const double t = e_.thickness[k];
    if (!(t > 0.0) || !std::isfinite(t))
      invalid(e_, k,
              t == 0.0 ? "zero thickness (T1..T4 of its section)"
                       : "thickness " + std::to_string(t) + " is not positive (T1..T4 of its section)");
    const Vec3 p[4] = {x0[nd[0]], x0[nd[1]], x0[nd[2]], x0[nd[3]]};
    for (const Vec3& q : p)
      if (!finite(q)) invalid(e_, k, "a node position is not finite");
    Local l;
    double lmax2 = 0.0;
    for (int i = 0; i < 4; ++i) lmax2 = std::max(lmax2, norm2(p[(i + 1) % 4] - p[i]));
    if (!local_frame(p, l) || !(l.two_area > 1e-14 * lmax2))
      invalid(e_, k, "zero area in the initial configuration (collinear or coincident nodes)");
    const double A = 0.5 * l.two_area;
    area0_[k] = A;
    double* s = &state_[k * stride_ + 3 * static_cast<size_t>(nip_)];
    s[kNormal] = l.e3.x;
    s[kNormal + 1] = l.e3.y;
    s[kNormal + 2] = l.e3.z;

    // Rotary inertia (see lump_mass in the header). B on the distinct nodes.
    const double* xl = l.xl;
    const double* yl = l.yl;
    const double inv2a = 1.0 / l.two_area;
    double b1[4] = {(yl[1] - yl[3]) * inv2a, (yl[2] - yl[0]) * inv2a, (yl[3] - yl[1]) * inv2a,
                    (yl[0] - yl[2]) * inv2a};
    double b2[4] = {(xl[3] - xl[1]) * inv2a, (xl[0] - xl[2]) * inv2a, (xl[1] - xl[3]) * inv2a,
                    (xl[2] - xl[0]) * inv2a};
    const int nn = tri ? 3 : 4;
    if (tri) {
      b1[2] += b1[3];
      b2[2] += b2[3];
    }
    double sx = 0.0, sy = 0.0, sxy = 0.0;
    for (int i = 0; i < nn; ++i) {
      sx += b1[i] * b1[i];
      sy += b2[i] * b2[i];
      sxy += b1[i] * b2[i];
    }
    const double tmax = 0.5 * (sx + sy) + std::sqrt(0.25 * (sx - sy) * (sx - sy) + sxy * sxy);
    const double pw = 1.0 / nn;  // sum of the squared centre weights (1/4 or 1/3 each)
    const double m_node = mat_.density * t * A / nn;
    const double kshear = kg_ * t * A;
    double k_rot = kshear * pw + A * (t * t * t / 12.0) * lam_c * 3.0 * std::max(sx, sy);
    double k_w = 0.0;
    if (!tri && stiffness_hg_ && hg_.qm > 0.0) {
      const double hx = xl[0] - xl[1] + xl[2] - xl[3], hy = yl[0] - yl[1] + yl[2] - yl[3];
      double tau2 = 0.0;
      for (int i = 0; i < 4; ++i) {
        const double g = kHg[i] - hx * b1[i] - hy * b2[i];
        tau2 += g * g;
      }
      const double bb = sx + sy;
      k_rot += hg_.qm * E * t * t * t * A * bb / 192.0 * tau2;
      k_w = hg_.qm * kg_ * t * t * t * bb / 12.0 * tau2;
    }
    double side = 0.0;
    for (int i = 0; i < nn; ++i) side = std::max(side, norm2(p[(i + 1) % nn] - p[i]));
    const double len = (tri ? 2.0 : 1.0) * A / std::sqrt(side);
    const double omega2 = 4.0 * wave_speed_ * wave_speed_ / (len * len);
    // The translational part (shear and w hourglass on vz) leaves this much;
    // where it alone nearly reaches omega2 (nu well below 0), the rotations
    // are held to a quarter of it.
    const double avail = std::max(omega2 - (kshear * tmax + k_w) / m_node, 0.25 * omega2);
    const double inertia = std::max(m_node * t * t / 12.0, k_rot / avail);
    rot_ratio_[k] = inertia / m_node;
    hg_visc_[k] = hg_.qm * mat_.density * wave_speed_ * t * std::sqrt(A) / 4.0;
  }
}

void ShellBlock::lump_mass(double* mass, double* rotational_inertia) const {
  for (size_t k = 0; k < e_.size(); ++k) {
    const std::array<int32_t, 4>& nd = e_.node[k];
    const int nn = e_.triangle(k) ? 3 : 4;
    const double share = mat_.density * e_.thickness[k] * area0_[k] / nn;
    for (int i = 0; i < nn; ++i) {
      mass[nd[i]] += share;
      rotational_inertia[nd[i]] += share * rot_ratio_[k];
    }
  }
}

double ShellBlock::stable_time_step(const Vec3* x) const {
  double lmin = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < e_.size(); ++k) {
    const std::array<int32_t, 4>& nd = e_.node[k];
    const Vec3 p[4] = {x[nd[0]], x[nd[1]], x[nd[2]], x[nd[3]]};
    const double two_area = norm(cross(p[2] - p[0], p[3] - p[1]));
    const bool tri = nd[2] == nd[3];
    const int nn = tri ? 3 : 4;
    double side = 0.0;
    for (int i = 0; i < nn; ++i) side = std::max(side, norm2(p[(i + 1) % nn] - p[i]));
    // quad: A / longest side; triangle: 2 A / longest side.
    const double len = (tri ? 1.0 : 0.5) * two_area / std::sqrt(side);
    lmin = std::min(lmin, len);
  }
  // The linear bulk viscosity damps the highest mode by the fraction Q2:
  // the central difference's limit 2 / w becomes (2 / w) (sqrt(1 + Q2^2) - Q2).
  const double viscous = bulk_.shells ? bulk_.q2 + std::sqrt(bulk_.q2 * bulk_.q2 + 1.0) : 1.0;
  return lmin / (wave_speed_ * viscous);
}

bool ShellBlock::add_forces(const Vec3* x, const Vec3* v, const Vec3* w, double dt, Vec3* f, Vec3* m,
                            ForceTotals& totals, ElementFailure& failure) {
  const size_t ne = e_.size();
  const int nip = nip_;
  const size_t stride = stride_;
  const size_t off = 3 * static_cast<size_t>(nip);
  const double c11 = c11_, c12 = c12_, g = g_, kg = kg_;
  const bool hg_on = hg_.qm > 0.0;
  const bool hg_stiff = stiffness_hg_;
  const double qm = hg_.qm, E = mat_.youngs;
  double p_int = 0.0, p_hg = 0.0;
  for (size_t k = 0; k < ne; ++k) {
    const std::array<int32_t, 4>& nd = e_.node[k];
    const bool tri = nd[2] == nd[3];
    const double t = e_.thickness[k];
    double* st = &state_[k * stride];
    double* tail = st + off;
    const Vec3 p1 = x[nd[0]], p2 = x[nd[1]], p3 = x[nd[2]], p4 = x[nd[3]];
    // Frame: e3 along x31 x x42; inside out if it turned against last step's.
    const Vec3 nvec = cross(p3 - p1, p4 - p2);
    const double along = nvec.x * tail[kNormal] + nvec.y * tail[kNormal + 1] + nvec.z * tail[kNormal + 2];
    if (!(along > 0.0)) return inverted(e_, k, 0.5 * norm(nvec), along, area0_[k], failure);
    const double two_area = std::sqrt(norm2(nvec));
    const double inv_n = 1.0 / two_area;
    const Vec3 e3 = inv_n * nvec;
    const Vec3 d21 = p2 - p1;
    Vec3 e1 = d21 - dot(d21, e3) * e3;
    e1 *= 1.0 / std::sqrt(norm2(e1));
    const Vec3 e2 = cross(e3, e1);
    tail[kNormal] = e3.x;
    tail[kNormal + 1] = e3.y;
    tail[kNormal + 2] = e3.z;

    const Vec3 d31 = p3 - p1, d41 = p4 - p1;
    const double xl[4] = {0.0, dot(e1, d21), dot(e1, d31), dot(e1, d41)};
    const double yl[4] = {0.0, dot(e2, d21), dot(e2, d31), dot(e2, d41)};
    const double inv2a = inv_n;  // 1 / (2 A): the projected area is |x31 x x42| / 2
    // A b (the forces need A B^T) and b = A b / A.
    const double ab1[4] = {0.5 * (yl[1] - yl[3]), 0.5 * (yl[2] - yl[0]), 0.5 * (yl[3] - yl[1]),
                           0.5 * (yl[0] - yl[2])};
    const double ab2[4] = {0.5 * (xl[3] - xl[1]), 0.5 * (xl[0] - xl[2]), 0.5 * (xl[1] - xl[3]),
                           0.5 * (xl[2] - xl[0])};
    const double inv_a = 2.0 * inv2a;
    double b1[4], b2[4];
    for (int i = 0; i < 4; ++i) {
      b1[i] = ab1[i] * inv_a;
      b2[i] = ab2[i] * inv_a;
    }
    // Local velocities and angular velocities.
    double vx[4], vy[4], vz[4], wx[4], wy[4];
    for (int i = 0; i < 4; ++i) {
      const Vec3& vi = v[nd[i]];
      const Vec3& wi = w[nd[i]];
      vx[i] = dot(e1, vi);
      vy[i] = dot(e2, vi);
      vz[i] = dot(e3, vi);
      wx[i] = dot(e1, wi);
      wy[i] = dot(e2, wi);
    }
    // Centre weights of the rotations in the transverse shear.
    const double cw[4] = {tri ? 1.0 / 3 : 0.25, tri ? 1.0 / 3 : 0.25, tri ? 1.0 / 6 : 0.25,
                          tri ? 1.0 / 6 : 0.25};
    double dmx = 0.0, dmy = 0.0, dmxy = 0.0, kx = 0.0, ky = 0.0, kxy = 0.0, gxz = 0.0, gyz = 0.0;
    for (int i = 0; i < 4; ++i) {
      dmx += b1[i] * vx[i];
      dmy += b2[i] * vy[i];
      dmxy += b2[i] * vx[i] + b1[i] * vy[i];
      kx += b1[i] * wy[i];
      ky -= b2[i] * wx[i];
      kxy += b2[i] * wy[i] - b1[i] * wx[i];
      gxz += b1[i] * vz[i] + cw[i] * wy[i];
      gyz += b2[i] * vz[i] - cw[i] * wx[i];
    }
    // Through the thickness: stress update and resultants.
    const double dmx_dt = dmx * dt, dmy_dt = dmy * dt, dmxy_dt = dmxy * dt;
    const Resultants res = through_thickness(st, nip, zeta_, weight_, t, c11, c12, g,
                                             {dmx_dt, dmy_dt, dmxy_dt, kx * dt, ky * dt, kxy * dt});
    double nx = res.nx, ny = res.ny;
    const double nxy = res.nxy, mx = res.mx, my = res.my, mxy = res.mxy;
    if (bulk_.shells) {
      // Bulk viscosity while the element's volume shrinks: a pressure on the
      // in-plane resultants, not kept in the stresses (a rate's force).
      const double rate = (dmx + dmy) * volumetric_;
      if (rate < 0.0) {
        const double l = std::sqrt(0.5 * two_area);
        const double q = mat_.density * l * (bulk_.q1 * l * rate * rate - bulk_.q2 * wave_speed_ * rate);
        nx -= q * t;
        ny -= q * t;
      }
    }
    const double txz = tail[kShear] + kg * gxz * dt;
    const double tyz = tail[kShear + 1] + kg * gyz * dt;
    tail[kShear] = txz;
    tail[kShear + 1] = tyz;
    const double qx = t * txz, qy = t * tyz;
    double* eps = tail + kStrain;
    eps[0] += dmx_dt;
    eps[1] += dmy_dt;
    eps[2] += 0.5 * dmxy_dt;
    eps[3] += 0.5 * gyz * dt;
    eps[4] += 0.5 * gxz * dt;

    // Local nodal forces and moments (restoring: -A B^T sigma).
    const double area = 0.5 * two_area;
    double fx[4], fy[4], fz[4], mxl[4], myl[4];
    for (int i = 0; i < 4; ++i) {
      fx[i] = -(ab1[i] * nx + ab2[i] * nxy);
      fy[i] = -(ab2[i] * ny + ab1[i] * nxy);
      fz[i] = -(ab1[i] * qx + ab2[i] * qy);
      mxl[i] = ab2[i] * my + ab1[i] * mxy + area * cw[i] * qy;
      myl[i] = -(ab1[i] * mx + ab2[i] * mxy + area * cw[i] * qx);
    }
    // Hourglass control (quads only: a triangle has no hourglass mode).
    double ph = 0.0;
    if (hg_on && !tri) {
      const HourglassRates r = hourglass_rates(xl, yl, b1, b2, vx, vy, vz, wx, wy);
      double hq[5];
      double* hs = tail + kHgState;
      if (hg_stiff) {
        stiffness_hourglass(qm * E, qm * kg, t, area, b1, b2, dt, r, hs);
        for (int j = 0; j < 5; ++j) hq[j] = hs[j];
      } else {
        const double a = hg_visc_[k], ar = a * rot_ratio_[k];
        hq[0] = a * r.qmx;
        hq[1] = a * r.qmy;
        hq[2] = a * r.qw;
        hq[3] = ar * r.qbx;
        hq[4] = ar * r.qby;
      }
      for (int i = 0; i < 4; ++i) {
        fx[i] -= r.gam[i] * hq[0];
        fy[i] -= r.gam[i] * hq[1];
        fz[i] -= r.gam[i] * hq[2];
        mxl[i] -= r.gam[i] * hq[3];
        myl[i] -= r.gam[i] * hq[4];
      }
      ph = -(hq[0] * r.qmx + hq[1] * r.qmy + hq[2] * r.qw + hq[3] * r.qbx + hq[4] * r.qby);
    }
    // Power of the element's forces (slots 3 and 4 of a triangle share a
    // node and its velocity, so this counts the node once with their sum).
    double pe = 0.0;
    for (int i = 0; i < 4; ++i)
      pe += fx[i] * vx[i] + fy[i] * vy[i] + fz[i] * vz[i] + mxl[i] * wx[i] + myl[i] * wy[i];
    if (!std::isfinite(pe + nx + ny + nxy + mx + my + mxy + qx + qy + ph + e1.x + e1.y + e1.z))
      return not_finite(e_, k, failure);
    for (int i = 0; i < 4; ++i) {
      f[nd[i]] += fx[i] * e1 + fy[i] * e2 + fz[i] * e3;
      m[nd[i]] += mxl[i] * e1 + myl[i] * e2;
    }
    p_int += pe;
    p_hg += ph;
  }
  totals.internal_power += p_int;
  totals.hourglass_power += p_hg;
  return true;
}

void ShellBlock::element_output(size_t k, const Vec3* x, double stress[6], double strain[6]) const {
  const std::array<int32_t, 4>& nd = e_.node[k];
  const Vec3 p[4] = {x[nd[0]], x[nd[1]], x[nd[2]], x[nd[3]]};
  Local l;
  if (!local_frame(p, l)) {
    l.e1 = {1.0, 0.0, 0.0};
    l.e2 = {0.0, 1.0, 0.0};
    l.e3 = {0.0, 0.0, 1.0};
  }
  const double* st = &state_[k * stride_];
  const double* tail = st + 3 * static_cast<size_t>(nip_);
  double sx = 0.0, sy = 0.0, sxy = 0.0;
  for (int q = 0; q < nip_; ++q) {
    sx += weight_[q] * st[3 * q];
    sy += weight_[q] * st[3 * q + 1];
    sxy += weight_[q] * st[3 * q + 2];
  }
  to_global(l.e1, l.e2, l.e3, sx, sy, 0.0, sxy, tail[kShear + 1], tail[kShear], stress);
  const double* eps = tail + kStrain;
  const double nu = mat_.poisson;
  const double ezz = -nu / (1.0 - nu) * (eps[0] + eps[1]);
  to_global(l.e1, l.e2, l.e3, eps[0], eps[1], ezz, eps[2], eps[3], eps[4], strain);
}

}  // namespace demfem::fem
