#pragma once
// The automatic stable time step: the shortest binary contact resolved with
// at least 20 steps, times TSSFAC.
//   linear law: T = pi sqrt(m*/Kn) (undamped: the shortest), taken over the
//     contact of each sphere with an identical sphere (= with a rigid wall),
//     and over the lightest spheres of each pair of parts;
//   Hertz:      T = 2.87 (m*^2 / (R* Y*^2 v))^(1/5) (Chung & Ooi 2011) for the
//     same pairs at the impact speed v = max(2 max|v_i|, sqrt(2 |g| H)), H the
//     extent of the spheres (or of the bounded domain) along gravity. With
//     neither motion nor gravity v = 1e-3 sqrt(E/rho). Set DTINIT for
//     persistent, dense packings, whose time scale is not an impact.
#include "demfem/core/forces.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"

namespace demfem {

inline constexpr double kStepsPerContact = 20.0;

// Duration of the shortest binary contact (before the 1/20 and TSSFAC);
// `gravity`: the body acceleration at the start (the Hertz impact speed).
double shortest_contact_time(const Model& model, const ContactParameters& cp, const Particles& p,
                             const Vec3& gravity = {});

// DTINIT if > 0, else TSSFAC * shortest_contact_time / 20.
double stable_time_step(const Model& model, const ContactParameters& cp, const Particles& p,
                        const TimeControl& time = {}, const Vec3& gravity = {});

// Hertz contact duration of a binary impact at relative speed v.
double hertz_contact_time(double m_eff, double r_eff, double y_eff, double v);

}  // namespace demfem
