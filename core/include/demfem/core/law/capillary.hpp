#pragma once
// Capillary bridge of fixed volume between two spheres (Rabinovich et al.
// 2005), as LS-DYNA's CAP = 1 (seed 000):
//   V   = 4/3 pi (r1^3 + r2^3) / 10 * CAPVOL
//   r   = 2 r1 r2 / (r1 + r2)
//   s   = separation |x1 - x2| - r1 - r2
//   s <= 0:          F = -2 pi GAMMA r cos(theta)
//   0 < s <= s_crit: F = -2 pi GAMMA r cos(theta) / (1 + s / d_sp),
//                    d_sp = sqrt(s^2 + 2 V / (pi r)) - s
//   s > s_crit:      F = 0,  s_crit = (1 + theta/2) V^(1/3) (Lian et al. 1993)
// F < 0 pulls the spheres together; theta = CAPANG in radians.
// The bridge forms at any separation below s_crit, so it is a potential:
// with a = 2 V / (pi r), F = -F0 (1 - s / sqrt(s^2 + a)) for 0 < s <= s_crit
// integrates to the energy that holds the pair,
//   U(s) = -F0 [(s_crit - sqrt(s_crit^2 + a)) - (s - sqrt(s^2 + a))]  (< 0),
// 0 at rupture and U(0) + F0 s below contact (F0 = 2 pi GAMMA r cos(theta)):
// the energy balance counts it, or a bridge's pull would look like energy
// from nowhere.
#include <cmath>
#include <numbers>

namespace demfem::law {

struct Capillary {
  double volume;     // V
  double r_bar;      // 2 r1 r2 / (r1 + r2)
  double rupture;    // s_crit
  double max_force;  // 2 pi GAMMA r cos(theta), the magnitude at contact

  double force(double separation) const {
    if (separation > rupture) return 0.0;
    if (separation <= 0.0) return -max_force;
    const double d_sp =
        std::sqrt(separation * separation + 2.0 * volume / (std::numbers::pi * r_bar)) - separation;
    return -max_force / (1.0 + separation / d_sp);
  }
  // U(s), with -dU/ds = force(s).
  double potential(double separation) const {
    if (separation > rupture) return 0.0;
    const double a = 2.0 * volume / (std::numbers::pi * r_bar);
    const double at_rupture = rupture - std::sqrt(rupture * rupture + a);
    if (separation <= 0.0) return -max_force * (at_rupture + std::sqrt(a)) + max_force * separation;
    return -max_force * (at_rupture - (separation - std::sqrt(separation * separation + a)));
  }
};

inline double capillary_volume(double r1, double r2, double capvol) {
  return 4.0 / 3.0 * std::numbers::pi * (r1 * r1 * r1 + r2 * r2 * r2) / 10.0 * capvol;
}

inline Capillary capillary(double r1, double r2, double gamma, double capvol, double angle_deg) {
  const double theta = angle_deg * std::numbers::pi / 180.0;
  const double v = capillary_volume(r1, r2, capvol);
  const double rb = 2.0 * r1 * r2 / (r1 + r2);
  return {v, rb, (1.0 + 0.5 * theta) * std::cbrt(v), 2.0 * std::numbers::pi * gamma * rb * std::cos(theta)};
}

}  // namespace demfem::law
