// Membranes, total Lagrangian. Per integration point, from the reference
// shape-function gradients g_a = dN_a/dX (X in the point's reference tangent
// frame, precomputed):
//   F = sum_a x_a (x) g_a (3 x 2, columns F1, F2), C = F^T F, E = (C - I) / 2,
//   S = law(E) (plane_stress.hpp), f_a -= t0 w det(j) F S g_a.
// The reference frame of a quad's Gauss point is the tangent plane of the
// bilinear reference surface at that point, so a warped reference quad starts
// exactly strain free.
#include "demfem/fem/membrane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "demfem/base/status.hpp"

namespace demfem::fem {
namespace {

// det C = (current / reference area)^2 at or below which a point has collapsed.
constexpr double kMinDetC = 1e-12;
// Reference area / (longest side)^2 at or below which an element is degenerate.
constexpr double kMinShape = 1e-10;
constexpr double kGauss = 0.57735026918962576451;  // 1 / sqrt(3)
constexpr double kQuadR[4] = {-1.0, 1.0, 1.0, -1.0};
constexpr double kQuadS[4] = {-1.0, -1.0, 1.0, 1.0};

[[noreturn]] void invalid(int64_t id, const std::string& what) {
  throw Error(Status::InvalidInput, "element " + std::to_string(id) + ": " + what);
}

Vec3 unit(const Vec3& a) { return (1.0 / norm(a)) * a; }

void set_failure(ElementFailure& failure, int64_t id, double det_c) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "element %lld: membrane collapsed (its area vanished at an integration point: det C = %.3g, "
                "or not finite)",
                static_cast<long long>(id), det_c);
  failure.element = id;
  failure.message = buf;
}

// The laws as the loops see them: point j of the block, in-plane E -> S.
struct ElasticLaw {
  ElasticPlaneStress law;
  void operator()(size_t, const double e[3], double s[3]) const { law.stress(e, s); }
};
struct RubberLaw {
  RubberPlaneStress law;
  void operator()(size_t, const double e[3], double s[3]) const { law.stress(e, s); }
};
struct ViscoLaw {
  ViscoelasticPlaneStress::Step st;
  ViscoelasticPoint* hist;
  double* s_last;
  void operator()(size_t j, const double e[3], double s[3]) const {
    ViscoelasticPlaneStress::stress(st, e, hist[j], s);
    s_last[3 * j] = s[0];
    s_last[3 * j + 1] = s[1];
    s_last[3 * j + 2] = s[2];
  }
};

// Green-Lagrange strain and, through the law, S; false where the point has
// collapsed (or anything is not finite).
template <class Law>
inline bool point_stress(const Law& law, size_t j, const Vec3& f1, const Vec3& f2, double& det_c,
                         double s[3]) {
  const Vec3 c = cross(f1, f2);
  det_c = dot(c, c);  // = C11 C22 - C12^2 without the cancellation
  const double e[3] = {0.5 * (dot(f1, f1) - 1.0), 0.5 * (dot(f2, f2) - 1.0), 0.5 * dot(f1, f2)};
  law(j, e, s);
  return det_c > kMinDetC && std::isfinite(det_c) && std::isfinite(s[0] + s[1] + s[2]);
}

template <class Law>
bool triangle_forces(const ElementBlock& eb, const std::vector<uint32_t>& list, const double* geo,
                     const Law& law, const Vec3* x, const Vec3* v, Vec3* f, double& power,
                     ElementFailure& failure) {
  const size_t n = list.size();
  for (size_t i = 0; i < n; ++i, geo += 7) {
    const auto& nd = eb.node[list[i]];
    const Vec3 x0 = x[nd[0]];
    const Vec3 d1 = x[nd[1]] - x0;
    const Vec3 d2 = x[nd[2]] - x0;
    // sum_a g_a = 0, so F = sum_a (x_a - x_0) (x) g_a.
    const Vec3 f1 = geo[1] * d1 + geo[2] * d2;
    const Vec3 f2 = geo[4] * d1 + geo[5] * d2;
    double det_c, s[3];
    if (!point_stress(law, i, f1, f2, det_c, s)) {
      set_failure(failure, eb.id[list[i]], det_c);
      return false;
    }
    const double w = geo[6];
    const Vec3 p1 = (w * s[0]) * f1 + (w * s[2]) * f2;  // t0 A0 F S
    const Vec3 p2 = (w * s[2]) * f1 + (w * s[1]) * f2;
    for (int a = 0; a < 3; ++a) {
      const Vec3 fa = -(geo[a] * p1 + geo[3 + a] * p2);
      f[nd[a]] += fa;
      power += dot(fa, v[nd[a]]);
    }
  }
  return true;
}

template <class Law>
bool quad_forces(const ElementBlock& eb, const std::vector<uint32_t>& list, const double* geo,
                 size_t first_point, const Law& law, const Vec3* x, const Vec3* v, Vec3* f, double& power,
                 int64_t& folded, ElementFailure& failure) {
  const size_t n = list.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& nd = eb.node[list[i]];
    const Vec3 x0 = x[nd[0]];
    const Vec3 d1 = x[nd[1]] - x0;
    const Vec3 d2 = x[nd[2]] - x0;
    const Vec3 d3 = x[nd[3]] - x0;
    const Vec3 ne = cross(d2, d3 - d1);  // the element's normal (diagonals), to count folds
    // A point whose own normal turns against the element's (diagonals) is a
    // fold: a membrane has no bending stiffness and folds as a fabric does
    // (a shortened triaxial membrane wrinkles into the pores between the
    // grains), and its stress follows from C whichever side the fold lies, as
    // a triangle's does. The fold needs the segment pressure that follows
    // the bilinear surface (Structure::compute_forces): the diagonals' normal
    // of a folded quad turns outward and inflated it. Only a point whose
    // area vanishes stops the run.
    Vec3 fe[4];
    for (int g = 0; g < 4; ++g, geo += 9) {
      const Vec3 f1 = geo[1] * d1 + geo[2] * d2 + geo[3] * d3;
      const Vec3 f2 = geo[5] * d1 + geo[6] * d2 + geo[7] * d3;
      double det_c, s[3];
      const bool ok = point_stress(law, first_point + 4 * i + static_cast<size_t>(g), f1, f2, det_c, s);
      if (!ok) {
        set_failure(failure, eb.id[list[i]], det_c);
        return false;
      }
      folded += dot(cross(f1, f2), ne) > 0.0 ? 0 : 1;
      const double w = geo[8];
      const Vec3 p1 = (w * s[0]) * f1 + (w * s[2]) * f2;
      const Vec3 p2 = (w * s[2]) * f1 + (w * s[1]) * f2;
      for (int a = 0; a < 4; ++a) fe[a] -= geo[a] * p1 + geo[4 + a] * p2;
    }
    for (int a = 0; a < 4; ++a) {
      f[nd[a]] += fe[a];
      power += dot(fe[a], v[nd[a]]);
    }
  }
  return true;
}

}  // namespace

MembraneBlock::MembraneBlock(ElementBlock elements, const Material& material, const Vec3* x0)
    : e_(std::move(elements)), mat_(material) {
  const size_t m = e_.size();
  const int64_t first = m > 0 ? e_.id[0] : 0;
  if (e_.node.size() != m || e_.thickness.size() != m) {
    throw Error(Status::InvalidInput, "membrane part " + std::to_string(e_.part) +
                                          ": element ids, nodes and thicknesses differ in number");
  }
  // The material, checked once; its errors name the first element.
  const std::string mat = "material " + std::to_string(mat_.id) + ": ";
  if (!(mat_.density > 0.0) || !std::isfinite(mat_.density)) invalid(first, mat + "density must be > 0");
  switch (mat_.kind) {
    case MaterialKind::Elastic:
      if (!(mat_.youngs > 0.0) || !std::isfinite(mat_.youngs)) {
        invalid(first, mat + "Young's modulus must be > 0");
      }
      if (!(mat_.poisson > -1.0 && mat_.poisson < 0.5)) {
        invalid(first, mat + "Poisson's ratio must be in (-1, 0.5)");
      }
      elastic_ = ElasticPlaneStress(mat_.youngs, mat_.poisson);
      wave_speed_ = mat_.plate_wave_speed();
      break;
    case MaterialKind::Viscoelastic: {
      if (!(mat_.bulk > 0.0) || !std::isfinite(mat_.bulk)) invalid(first, mat + "bulk modulus must be > 0");
      if (!(mat_.g0 > 0.0) || !std::isfinite(mat_.g0)) invalid(first, mat + "G0 must be > 0");
      if (!(mat_.gi >= 0.0 && mat_.gi <= mat_.g0)) invalid(first, mat + "GI must be in [0, G0]");
      if (!(mat_.beta >= 0.0) || !std::isfinite(mat_.beta)) invalid(first, mat + "BETA must be >= 0");
      visco_ = ViscoelasticPlaneStress(mat_.bulk, mat_.g0, mat_.gi, mat_.beta);
      // The short-time moduli from K and G0 (not the Material's E, PR).
      const double e0 = visco_.short_time_youngs(), nu0 = visco_.short_time_poisson();
      wave_speed_ = std::sqrt(e0 / (mat_.density * (1.0 - nu0 * nu0)));
      break;
    }
    case MaterialKind::Rubber:
      if (FieldCheck e = mat_.check()) invalid(first, mat + e->field + " " + e->rule);
      rubber_ = RubberPlaneStress(mat_.mooney_rivlin_a, mat_.mooney_rivlin_b);
      // The small-strain moduli: E = 6 (A + B), nu = 1/2 (incompressible).
      wave_speed_ = std::sqrt(6.0 * (mat_.mooney_rivlin_a + mat_.mooney_rivlin_b) / (mat_.density * 0.75));
      break;
    default:
      invalid(first, mat +
                         "membranes (ELFORM 5, 9) take *MAT_ELASTIC, *MAT_VISCOELASTIC or "
                         "*MAT_MOONEY-RIVLIN_RUBBER only");
  }

  // Elements: checks, the two lists, reference geometry.
  slot_.resize(m);
  area0_.resize(m);
  axis1_.resize(m);
  for (size_t k = 0; k < m; ++k) {
    const auto& nd = e_.node[k];
    const int64_t id = e_.id[k];
    const double t = e_.thickness[k];
    if (!(t > 0.0) || !std::isfinite(t)) invalid(id, "thickness must be > 0 (is " + std::to_string(t) + ")");
    const bool tri = e_.triangle(k);
    const int nn = tri ? 3 : 4;
    for (int a = 0; a < 4; ++a) {
      if (nd[a] < 0) invalid(id, "node index " + std::to_string(nd[a]) + " is not a node");
    }
    for (int a = 0; a < nn; ++a) {
      if (!finite(x0[nd[a]])) invalid(id, "node position is not finite");
      for (int b = 0; b < a; ++b) {
        if (nd[a] == nd[b]) invalid(id, "repeated node (only N3 = N4, a triangle, may repeat)");
      }
    }
    double longest2 = 0.0;
    for (int a = 0; a < nn; ++a) longest2 = std::max(longest2, norm2(x0[nd[(a + 1) % nn]] - x0[nd[a]]));
    if (tri) {
      slot_[k] = static_cast<uint32_t>(tri_.size());
      tri_.push_back(static_cast<uint32_t>(k));
      const Vec3 d1 = x0[nd[1]] - x0[nd[0]], d2 = x0[nd[2]] - x0[nd[0]];
      const Vec3 c = cross(d1, d2);
      const double area = 0.5 * norm(c);
      if (!(area > kMinShape * longest2)) invalid(id, "zero reference area (collinear nodes)");
      const Vec3 n = unit(c), e1 = unit(d1), e2 = cross(n, e1);
      // Local coordinates of nodes 1, 2 (node 0 at the origin).
      const double x1 = dot(d1, e1), y1 = dot(d1, e2), x2 = dot(d2, e1), y2 = dot(d2, e2);
      const double j = x1 * y2 - x2 * y1;  // 2 A > 0
      tri_geo_.insert(tri_geo_.end(),
                      {(y1 - y2) / j, y2 / j, -y1 / j, (x2 - x1) / j, -x2 / j, x1 / j, t * area});
      area0_[k] = area;
      axis1_[k] = e1;
      normal0_.push_back(n);
    } else {
      slot_[k] = static_cast<uint32_t>(quad_.size());
      quad_.push_back(static_cast<uint32_t>(k));
      const Vec3 xa[4] = {x0[nd[0]], x0[nd[1]], x0[nd[2]], x0[nd[3]]};
      // Element frame: normal from the diagonals, axis 1 along side 1-2 projected.
      const Vec3 dn = cross(xa[2] - xa[0], xa[3] - xa[1]);
      if (!(norm(dn) > 2.0 * kMinShape * longest2)) invalid(id, "zero reference area (collinear nodes)");
      const Vec3 ne = unit(dn);
      const Vec3 s12 = xa[1] - xa[0];
      const Vec3 e1 = unit(s12 - dot(s12, ne) * ne);
      axis1_[k] = e1;
      double area = 0.0;
      for (int g = 0; g < 4; ++g) {
        const double r = kGauss * kQuadR[g], s = kGauss * kQuadS[g];
        double dr[4], ds[4];
        Vec3 gr, gs;  // reference tangents dX/dr, dX/ds
        for (int a = 0; a < 4; ++a) {
          dr[a] = 0.25 * kQuadR[a] * (1.0 + s * kQuadS[a]);
          ds[a] = 0.25 * kQuadS[a] * (1.0 + r * kQuadR[a]);
          gr += dr[a] * xa[a];
          gs += ds[a] * xa[a];
        }
        const Vec3 ng = cross(gr, gs);
        const double det = norm(ng);  // det j of the tangent frame
        if (!(det > 0.25 * kMinShape * longest2) || !(dot(ng, ne) > 0.0)) {
          invalid(id, "zero or negative reference area at a Gauss point (collinear nodes, or not convex)");
        }
        const Vec3 n = (1.0 / det) * ng;
        const Vec3 t1 = unit(e1 - dot(e1, n) * n), t2 = cross(n, t1);
        const double j11 = dot(gr, t1), j12 = dot(gs, t1), j21 = dot(gr, t2), j22 = dot(gs, t2);
        const double jd = j11 * j22 - j12 * j21;  // = det
        double* out = &*quad_geo_.insert(quad_geo_.end(), 9, 0.0);
        for (int a = 0; a < 4; ++a) {
          out[a] = (j22 * dr[a] - j21 * ds[a]) / jd;
          out[4 + a] = (-j12 * dr[a] + j11 * ds[a]) / jd;
        }
        out[8] = t * det;  // Gauss weight 1
        area += det;
      }
      area0_[k] = area;
    }
  }
  // Quad point normals after the triangles' (point numbering of the header).
  for (size_t i = 0; i < quad_.size(); ++i) {
    const auto& nd = e_.node[quad_[i]];
    for (int g = 0; g < 4; ++g) {
      const double r = kGauss * kQuadR[g], s = kGauss * kQuadS[g];
      Vec3 gr, gs;
      for (int a = 0; a < 4; ++a) {
        gr += (0.25 * kQuadR[a] * (1.0 + s * kQuadS[a])) * x0[nd[a]];
        gs += (0.25 * kQuadS[a] * (1.0 + r * kQuadR[a])) * x0[nd[a]];
      }
      normal0_.push_back(unit(cross(gr, gs)));
    }
  }
  if (mat_.kind == MaterialKind::Viscoelastic) {
    hist_.assign(normal0_.size(), ViscoelasticPoint{});
    s_last_.assign(3 * normal0_.size(), 0.0);
  }
}

void MembraneBlock::lump_mass(double* mass) const {
  for (size_t k = 0; k < e_.size(); ++k) {
    const auto& nd = e_.node[k];
    const int nn = e_.triangle(k) ? 3 : 4;
    const double share = mat_.density * e_.thickness[k] * area0_[k] / nn;
    for (int a = 0; a < nn; ++a) mass[nd[a]] += share;
  }
}

double MembraneBlock::stable_time_step(const Vec3* x) const {
  double lmin = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < e_.size(); ++k) {
    const auto& nd = e_.node[k];
    const Vec3 x0 = x[nd[0]], x1 = x[nd[1]], x2 = x[nd[2]];
    double l;
    if (e_.triangle(k)) {
      const double side2 = std::max({norm2(x1 - x0), norm2(x2 - x1), norm2(x0 - x2)});
      l = norm(cross(x1 - x0, x2 - x0)) / std::sqrt(side2);  // 2 A / longest side
    } else {
      const Vec3 x3 = x[nd[3]];
      const double side2 = std::max({norm2(x1 - x0), norm2(x2 - x1), norm2(x3 - x2), norm2(x0 - x3)});
      l = 0.5 * norm(cross(x2 - x0, x3 - x1)) / std::sqrt(side2);  // A / longest side
    }
    lmin = std::min(lmin, l);
  }
  return lmin / wave_speed_;
}

bool MembraneBlock::add_forces(const Vec3* x, const Vec3* v, double dt, Vec3* f, ForceTotals& totals,
                               ElementFailure& failure) {
  double power = 0.0;
  int64_t folded = 0;
  bool ok;
  const size_t nt = tri_.size();
  if (mat_.kind == MaterialKind::Elastic) {
    const ElasticLaw law{elastic_};
    ok = triangle_forces(e_, tri_, tri_geo_.data(), law, x, v, f, power, failure) &&
         quad_forces(e_, quad_, quad_geo_.data(), nt, law, x, v, f, power, folded, failure);
  } else if (mat_.kind == MaterialKind::Rubber) {
    const RubberLaw law{rubber_};
    ok = triangle_forces(e_, tri_, tri_geo_.data(), law, x, v, f, power, failure) &&
         quad_forces(e_, quad_, quad_geo_.data(), nt, law, x, v, f, power, folded, failure);
  } else {
    const ViscoLaw law{visco_.step(dt), hist_.data(), s_last_.data()};
    ok = triangle_forces(e_, tri_, tri_geo_.data(), law, x, v, f, power, failure) &&
         quad_forces(e_, quad_, quad_geo_.data(), nt, law, x, v, f, power, folded, failure);
  }
  totals.internal_power += power;
  totals.folded_points += folded;
  return ok;
}

void MembraneBlock::point_output(size_t k, int g, const Vec3* x, double stress[6], double strain[6],
                                 double pk2[6]) const {
  const auto& nd = e_.node[k];
  const bool tri = e_.triangle(k);
  const size_t j = tri ? slot_[k] : tri_.size() + 4 * size_t{slot_[k]} + static_cast<size_t>(g);
  const int nn = tri ? 3 : 4;
  const double* geo = tri ? &tri_geo_[7 * size_t{slot_[k]}] : &quad_geo_[9 * (4 * size_t{slot_[k]} + g)];
  Vec3 f1, f2;
  for (int a = 1; a < nn; ++a) {
    const Vec3 d = x[nd[a]] - x[nd[0]];
    f1 += geo[a] * d;
    f2 += geo[nn + a] * d;
  }
  const double e[3] = {0.5 * (dot(f1, f1) - 1.0), 0.5 * (dot(f2, f2) - 1.0), 0.5 * dot(f1, f2)};
  double s[3], e33;
  if (mat_.kind == MaterialKind::Elastic) {
    elastic_.stress(e, s);
    e33 = elastic_.thickness_strain(e);
  } else if (mat_.kind == MaterialKind::Rubber) {
    rubber_.stress(e, s);
    e33 = RubberPlaneStress::thickness_strain(e);
  } else {
    s[0] = s_last_[3 * j];
    s[1] = s_last_[3 * j + 1];
    s[2] = s_last_[3 * j + 2];
    e33 = hist_[j].e[3];
  }
  // J = sqrt(det C) (in plane) x sqrt(1 + 2 E33) (thickness stretch, floored
  // at 1e-6 where the St. Venant-Kirchhoff thickness would vanish).
  const double jac = norm(cross(f1, f2)) * std::sqrt(std::max(1.0 + 2.0 * e33, 1e-12));
  const Vec3 p1 = s[0] * f1 + s[2] * f2, p2 = s[2] * f1 + s[1] * f2;  // F S
  auto sym = [](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double out[6], double scale) {
    // scale (a b^T + c d^T), symmetric part, order xx, yy, zz, xy, yz, zx.
    out[0] = scale * (a.x * b.x + c.x * d.x);
    out[1] = scale * (a.y * b.y + c.y * d.y);
    out[2] = scale * (a.z * b.z + c.z * d.z);
    out[3] = 0.5 * scale * (a.x * b.y + a.y * b.x + c.x * d.y + c.y * d.x);
    out[4] = 0.5 * scale * (a.y * b.z + a.z * b.y + c.y * d.z + c.z * d.y);
    out[5] = 0.5 * scale * (a.z * b.x + a.x * b.z + c.z * d.x + c.x * d.z);
  };
  sym(p1, f1, p2, f2, stress, 1.0 / jac);  // F S F^T / J
  // Reference tensors T = sum T_ab t_a (x) t_b: t_a the point's reference frame.
  const Vec3 n = normal0_[j];
  const Vec3& e1 = axis1_[k];
  const Vec3 t1 = unit(e1 - dot(e1, n) * n), t2 = cross(n, t1);
  sym(e[0] * t1 + e[2] * t2, t1, e[2] * t1 + e[1] * t2, t2, strain, 1.0);
  sym(s[0] * t1 + s[2] * t2, t1, s[2] * t1 + s[1] * t2, t2, pk2, 1.0);
  const double nn3[6] = {n.x * n.x, n.y * n.y, n.z * n.z, n.x * n.y, n.y * n.z, n.z * n.x};
  for (int c = 0; c < 6; ++c) strain[c] += e33 * nn3[c];
}

void MembraneBlock::element_output(size_t k, const Vec3* x, double stress[6], double strain[6]) const {
  const int np = e_.triangle(k) ? 1 : 4;
  for (int c = 0; c < 6; ++c) stress[c] = strain[c] = 0.0;
  for (int g = 0; g < np; ++g) {
    double s[6], e[6], p[6];
    point_output(k, g, x, s, e, p);
    for (int c = 0; c < 6; ++c) {
      stress[c] += s[c] / np;
      strain[c] += e[c] / np;
    }
  }
}

}  // namespace demfem::fem
