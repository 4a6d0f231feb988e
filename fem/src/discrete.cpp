#include "demfem/fem/discrete.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "demfem/base/status.hpp"

namespace demfem::fem {
namespace {

[[noreturn]] void invalid(const DiscreteElement& e, const std::string& what) {
  throw Error(Status::InvalidInput, "discrete element " + std::to_string(e.id) + " (part " +
                                        std::to_string(e.part_id) + "): " + what);
}

// The curve at x, its end segments' slopes carried on beyond its ends.
double extrapolated(const Curve& c, double x) {
  const std::vector<double>& a = c.abscissa;
  const std::vector<double>& o = c.ordinate;
  const size_t n = a.size();
  if (n >= 2 && x < a.front()) return o[0] + (x - a[0]) * (o[1] - o[0]) / (a[1] - a[0]);
  if (n >= 2 && x > a.back())
    return o[n - 1] + (x - a[n - 1]) * (o[n - 1] - o[n - 2]) / (a[n - 1] - a[n - 2]);
  return c.eval(x);
}

double steepest_slope(const Curve& c) {
  double k = 0.0;
  for (size_t i = 1; i < c.abscissa.size(); ++i)
    k = std::max(k, std::fabs((c.ordinate[i] - c.ordinate[i - 1]) / (c.abscissa[i] - c.abscissa[i - 1])));
  return k;
}

double largest_value(const Curve& c) {
  double v = 0.0;
  for (double y : c.ordinate) v = std::max(v, std::fabs(y));
  return v;
}

bool finite_nonnegative(double v) { return v >= 0.0 && std::isfinite(v); }

}  // namespace

DiscreteSet::DiscreteSet(std::vector<DiscreteElement> elements, std::vector<DiscreteMaterial> materials,
                         const std::vector<Curve>& curves, const std::vector<Vec3>& x0)
    : e_(std::move(elements)), mat_(std::move(materials)), curves_(curves) {
  length0_.resize(e_.size());
  stiffness_.resize(e_.size());
  damping_.resize(e_.size());
  contact_.assign(e_.size(), 0);
  for (size_t k = 0; k < e_.size(); ++k) {
    const DiscreteElement& e = e_[k];
    const auto nodes = static_cast<int64_t>(x0.size());
    if (e.n1 < 0 || e.n2 < 0 || e.n1 >= nodes || e.n2 >= nodes) invalid(e, "a node is missing");
    if (e.n1 == e.n2) invalid(e, "N1 and N2 are the same node");
    if (e.material < 0 || static_cast<size_t>(e.material) >= mat_.size()) invalid(e, "no discrete material");
    if (!finite_nonnegative(e.scale)) invalid(e, "field S (the force's scale factor) must be >= 0");
    if (!std::isfinite(e.offset)) invalid(e, "field OFFSET must be finite");
    const double l0 = norm(x0[static_cast<size_t>(e.n2)] - x0[static_cast<size_t>(e.n1)]);
    // The line between the nodes is the element's direction (VID = 0).
    if (!(l0 > 0.0))
      invalid(e,
              "its nodes coincide: a discrete element of zero length needs an orientation (VID), which "
              "demfem does not support; place N2 apart from N1 along the spring");
    length0_[k] = l0;
    const DiscreteMaterial& m = mat_[static_cast<size_t>(e.material)];
    const std::string of = "material " + std::to_string(m.id) + ": ";
    auto curve = [&](int c, const char* field) -> const Curve& {
      if (c < 0 || static_cast<size_t>(c) >= curves_.size())
        invalid(e, of + "curve " + field + " is missing");
      const Curve& cv = curves_[static_cast<size_t>(c)];
      if (cv.abscissa.size() < 2)
        invalid(e, of + "curve " + std::to_string(cv.id) + " (" + field + ") needs at least two points");
      return cv;
    };
    switch (m.kind) {
      case DiscreteMaterial::Kind::SpringElastic:
        if (!finite_nonnegative(m.k)) invalid(e, of + "field K must be >= 0");
        stiffness_[k] = e.scale * m.k;
        break;
      case DiscreteMaterial::Kind::DamperViscous:
        if (!finite_nonnegative(m.dc)) invalid(e, of + "field DC must be >= 0");
        damping_[k] = e.scale * m.dc;
        break;
      case DiscreteMaterial::Kind::SpringNonlinearElastic: {
        const double factor = m.rate_curve >= 0 ? largest_value(curve(m.rate_curve, "LCR")) : 1.0;
        const Curve& c = curve(m.curve, "LCD");
        stiffness_[k] = e.scale * factor * steepest_slope(c);
        // Zero on one side of d = 0 (a spring that only pushes: a cushion),
        // it acts as a contact does: it starts and ends within a step.
        contact_[k] = extrapolated(c, 1e-9) == 0.0 || extrapolated(c, -1e-9) == 0.0;
        break;
      }
      default:
        invalid(e, of + "not a spring or a damper");
    }
  }
}

double DiscreteSet::law(const DiscreteMaterial& m, double elongation, double rate) const {
  switch (m.kind) {
    case DiscreteMaterial::Kind::SpringElastic:
      return m.k * elongation;
    case DiscreteMaterial::Kind::DamperViscous:
      return m.dc * rate;
    case DiscreteMaterial::Kind::SpringNonlinearElastic: {
      const double f = extrapolated(curves_[static_cast<size_t>(m.curve)], elongation);
      return m.rate_curve >= 0 ? f * curves_[static_cast<size_t>(m.rate_curve)].eval(rate) : f;
    }
  }
  return 0.0;
}

double DiscreteSet::initial_energy() const {
  double sum = 0.0;
  for (const DiscreteElement& e : e_) {
    if (e.offset == 0.0) continue;
    const DiscreteMaterial& m = mat_[static_cast<size_t>(e.material)];
    double energy = 0.0;
    if (m.kind == DiscreteMaterial::Kind::SpringElastic) {
      energy = 0.5 * m.k * e.offset * e.offset;
    } else if (m.kind == DiscreteMaterial::Kind::SpringNonlinearElastic) {
      // The curve is piecewise linear: the trapezoids from 0 to OFFSET, at
      // the curve's points between them, are exact.
      const Curve& c = curves_[static_cast<size_t>(m.curve)];
      std::vector<double> at = {0.0, e.offset};
      for (double x : c.abscissa)
        if ((x > 0.0 && x < e.offset) || (x < 0.0 && x > e.offset)) at.push_back(x);
      std::sort(at.begin(), at.end());
      for (size_t i = 1; i < at.size(); ++i)
        energy += 0.5 * (at[i] - at[i - 1]) * (extrapolated(c, at[i]) + extrapolated(c, at[i - 1]));
      if (e.offset < 0.0) energy = -energy;  // the sum ran from OFFSET up to 0
      if (m.rate_curve >= 0) energy *= curves_[static_cast<size_t>(m.rate_curve)].eval(0.0);
    }
    sum += e.scale * energy;
  }
  return sum;
}

DiscreteSet::State DiscreteSet::state(size_t k, const Vec3* x, const Vec3* v) const {
  const DiscreteElement& e = e_[k];
  const Vec3 d = x[e.n2] - x[e.n1];
  State st;
  st.length = norm(d);
  st.n = (1.0 / st.length) * d;
  st.elongation = st.length - length0_[k] + e.offset;
  st.force =
      e.scale * law(mat_[static_cast<size_t>(e.material)], st.elongation, dot(v[e.n2] - v[e.n1], st.n));
  return st;
}

double DiscreteSet::force(size_t k, const Vec3* x, const Vec3* v, double* elongation) const {
  const State st = state(k, x, v);
  if (elongation) *elongation = st.elongation;
  return st.force;
}

int64_t DiscreteSet::add_forces(const Vec3* x, const Vec3* v, Vec3* f) const {
  for (size_t k = 0; k < e_.size(); ++k) {
    const State st = state(k, x, v);
    if (!std::isfinite(st.force) || !(st.length > 0.0)) return static_cast<int64_t>(k);
    f[e_[k].n1] += st.force * st.n;  // tension pulls N1 toward N2
    f[e_[k].n2] -= st.force * st.n;
  }
  return -1;
}

double DiscreteSet::stable_time_step(const std::vector<double>& inverse_mass,
                                     const std::vector<int64_t>& unit) const {
  // Per mass: the stiffness and damping on it, the largest inverse mass of
  // the nodes they act at. (A sorted list of (unit, element end), summed.)
  struct End {
    int64_t unit;
    double k, c, im;
    bool contact;
  };
  std::vector<End> ends;
  ends.reserve(2 * e_.size());
  for (size_t k = 0; k < e_.size(); ++k) {
    const size_t a = static_cast<size_t>(e_[k].n1), b = static_cast<size_t>(e_[k].n2);
    if (unit[a] == unit[b]) continue;  // both ends on one body: no net force on it
    // A row of M^-1 K: the element's k on the diagonal, and again off it
    // unless the other end is held (then it is no unknown of the system).
    const double to_b = inverse_mass[b] > 0.0 ? 2.0 : 1.0, to_a = inverse_mass[a] > 0.0 ? 2.0 : 1.0;
    ends.push_back({unit[a], to_b * stiffness_[k], to_b * damping_[k], inverse_mass[a], contact_[k] != 0});
    ends.push_back({unit[b], to_a * stiffness_[k], to_a * damping_[k], inverse_mass[b], contact_[k] != 0});
  }
  std::sort(ends.begin(), ends.end(), [](const End& p, const End& q) { return p.unit < q.unit; });
  double dt = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < ends.size();) {
    double k = 0.0, c = 0.0, im = 0.0;
    bool contact = false;
    size_t t = s;
    for (; t < ends.size() && ends[t].unit == ends[s].unit; ++t) {
      k += ends[t].k;
      c += ends[t].c;
      im = std::max(im, ends[t].im);
      contact = contact || ends[t].contact;
    }
    s = t;
    if (!(im > 0.0)) continue;  // held
    if (k > 0.0) {
      const double w = std::sqrt(im * k), z = 0.5 * im * c / w;
      dt = std::min(dt, (2.0 / w) * (std::sqrt(1.0 + z * z) - z));
      // A spring that only pushes takes the steps of a contact: its half
      // period pi / w in kStepsPerContact (the DEM's rule); at the stable
      // step alone a blow on one gained 80 % of its energy.
      if (contact) dt = std::min(dt, 3.14159265358979323846 / (kStepsPerContact * w));
    } else if (c > 0.0) {
      dt = std::min(dt, 2.0 / (im * c));  // dashpots alone: |1 - dt im C| <= 1
    }
  }
  return dt;
}

}  // namespace demfem::fem
