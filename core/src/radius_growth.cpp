// Simulation::grow_radii: the radius expansion of specimen preparation.
#include <cmath>

#include "demfem/core/simulation.hpp"

namespace demfem {

Status Simulation::grow_radii(double factor, const std::vector<PointContact>& surface) {
  if (!(factor > 0.5 && factor < 2.0))
    return fail(Status::InvalidArgument, "the radius growth factor must lie in (0.5, 2)");
  if (!contact_forces_current())
    return fail(Status::WrongPhase, "the contact forces of this step were not kept (radius growth)");
  const size_t n = p_.size();
  const double dr = factor - 1.0;  // relative
  // The first half of the trapezoid, at the forces of now.
  double work = 0.5 * growth_contact_work(dr, surface);
  const double f3 = factor * factor * factor, f5 = f3 * factor * factor;
  double r_max = 0.0;
  for (size_t i = 0; i < n; ++i) {
    // The added mass moves with the sphere: its kinetic energy is given.
    work += 0.5 * ((f3 - 1.0) * p_.mass(i) * norm2(p_.v[i]) + (f5 - 1.0) * p_.inertia(i) * norm2(p_.w[i]));
    r_max = std::max(r_max, p_.radius[i]);
    p_.radius[i] *= factor;
    p_.inv_mass[i] /= f3;
    p_.inv_inertia[i] /= f5;
  }
  work_.growth += work;
  growth_pending_ = dr / factor;
  count_momentum();
  // A surface moved out by dr r_max: as far toward a partner as a drift.
  moved_bound_ += std::abs(dr) * r_max;
  grown_since_build_ += std::abs(dr) * r_max;
  return Status::Ok;
}

double Simulation::growth_contact_work(double dr, const std::vector<PointContact>& surface) const {
  // The normal force times (dr r_i + dr r_j), from the kept forces.
  const size_t n = p_.size();
  double work = 0.0;
  for (size_t i = 0; i < n; ++i)
    for (uint32_t k = nl_.row_start[i]; k < nl_.row_start[i + 1]; ++k) {
      if (!nl_.touching[k]) continue;
      const uint32_t j = nl_.partner[k];
      const Vec3 l = p_.x[i] - (p_.x[j] + nl_.shift[nl_.image[k]]);
      const double d = norm(l);
      if (!(d > 0.0)) continue;
      work += dot(record_.pair[k], l) / d * dr * (p_.radius[i] + p_.radius[j]);
    }
  for (size_t c = 0; c < wc_.size(); ++c)
    if (wc_.touching[c])
      work += dot(record_.wall[c], model_.walls[wc_.wall[c]].normal) * dr * p_.radius[wc_.sphere[c]];
  for (const PointContact& c : surface) {
    const double a = norm(c.arm);
    if (c.sphere < n && a > 0.0) work -= dot(c.force, c.arm) / a * dr * p_.radius[c.sphere];
  }
  return work;
}

void Simulation::count_growth_work(const std::vector<PointContact>& surface) {
  if (growth_pending_ == 0.0 || !contact_forces_current()) return;
  // The overlap the growth added, dr r_old = dr / (1 + dr) r_new, with the
  // forces of the grown spheres after their step.
  work_.growth += 0.5 * growth_contact_work(growth_pending_, surface);
  growth_pending_ = 0.0;
}

}  // namespace demfem
