#include "demfem/core/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "demfem/core/law/normal_linear.hpp"

namespace demfem {

double hertz_contact_time(double m_eff, double r_eff, double y_eff, double v) {
  return 2.87 * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v), 0.2);
}

namespace {

double impact_speed(const Model& model, const Particles& p, const Vec3& g) {
  double vmax2 = 0.0;
  Vec3 lo = p.x.empty() ? Vec3{} : p.x[0], hi = lo;
  for (size_t i = 0; i < p.size(); ++i) {
    vmax2 = std::max(vmax2, norm2(p.v[i]));
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p.x[i][k]);
      hi[k] = std::max(hi[k], p.x[i][k]);
    }
  }
  double v = 2.0 * std::sqrt(vmax2);
  const double gmag = norm(g);
  if (gmag > 0.0) {
    Vec3 extent = hi - lo;
    if (model.domain.bounded) extent = model.domain.hi - model.domain.lo;
    const double h = std::fabs(dot(extent, (1.0 / gmag) * g));
    v = std::max(v, std::sqrt(2.0 * gmag * h));
  }
  if (v == 0.0) {
    double c = std::numeric_limits<double>::infinity();
    for (const Part& part : model.parts) {
      const Material& m = model.materials[part.material];
      c = std::min(c, std::sqrt(m.youngs / m.density));
    }
    v = 1e-3 * c;
  }
  return v;
}

}  // namespace

double shortest_contact_time(const Model& model, const ContactParameters& cp, const Particles& p,
                             const Vec3& gravity) {
  const size_t n = p.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  const int np = cp.parts;
  // Per part: the lightest sphere (and its radius), for cross-part pairs.
  std::vector<double> m_min(np, std::numeric_limits<double>::infinity()), r_of(np, 0.0);
  for (size_t i = 0; i < n; ++i)
    if (p.mass(i) < m_min[p.part[i]]) {
      m_min[p.part[i]] = p.mass(i);
      r_of[p.part[i]] = p.radius[i];
    }
  double tmin = std::numeric_limits<double>::infinity();
  if (cp.law == NormalLaw::Linear) {
    if (cp.normk < 0.0) {
      double m_lo = std::numeric_limits<double>::infinity();
      for (double m : m_min) m_lo = std::min(m_lo, m);
      return std::numbers::pi * std::sqrt(0.5 * m_lo / -cp.normk);
    }
    for (size_t i = 0; i < n; ++i) {
      const double kr = cp.bulk[p.part[i]] * p.radius[i];
      tmin = std::min(tmin, std::numbers::pi * std::sqrt(p.mass(i) / (kr * cp.normk)));
    }
    for (int a = 0; a < np; ++a)
      for (int b = a + 1; b < np; ++b) {
        if (!std::isfinite(m_min[a]) || !std::isfinite(m_min[b])) continue;
        const double m_eff = m_min[a] * m_min[b] / (m_min[a] + m_min[b]);
        const double kn = law::linear_stiffness(cp.bulk[a] * r_of[a], cp.bulk[b] * r_of[b], cp.normk);
        tmin = std::min(tmin, std::numbers::pi * std::sqrt(m_eff / kn));
      }
    return tmin;
  }
  const double v = impact_speed(model, p, gravity);
  for (size_t i = 0; i < n; ++i) {
    const int a = p.part[i];
    // identical sphere, then a rigid-ish half-space of the same material
    tmin = std::min(tmin,
                    hertz_contact_time(0.5 * p.mass(i), 0.5 * p.radius[i], cp.y_eff[size_t(a) * np + a], v));
    if (!model.walls.empty())
      tmin = std::min(tmin, hertz_contact_time(p.mass(i), p.radius[i], cp.wall_y[a], v));
  }
  for (int a = 0; a < np; ++a)
    for (int b = a + 1; b < np; ++b) {
      if (!std::isfinite(m_min[a]) || !std::isfinite(m_min[b])) continue;
      const double m_eff = m_min[a] * m_min[b] / (m_min[a] + m_min[b]);
      const double r_eff = r_of[a] * r_of[b] / (r_of[a] + r_of[b]);
      tmin = std::min(tmin, hertz_contact_time(m_eff, r_eff, cp.y_eff[size_t(a) * np + b], v));
    }
  return tmin;
}

double stable_time_step(const Model& model, const ContactParameters& cp, const Particles& p,
                        const TimeControl& time, const Vec3& gravity) {
  if (time.dtinit > 0.0) return time.dtinit;
  return time.tssfac * shortest_contact_time(model, cp, p, gravity) / kStepsPerContact;
}

}  // namespace demfem
