#pragma once
// The normal dashpot on one step of the leapfrog integrator.
//
// The integrator kicks with the forces at x(t) and drifts with the half-step
// velocity, so a kernel sees positions at t_{n+1} and velocities at
// t_{n+1/2}. Evaluated as it stands, the dashpot lags by half a step and a
// contact opens and closes between samples. At the default step (about
// T / 22 of a linear contact) that put a head-on restitution 4 to 9 % below
// exp(-pi z / sqrt(1 - z^2)) for NDAMP z = 0.2 to 0.5, and by as much again
// either way depending on where the first touch fell within its step.
// Three corrections, each first order in dt, bring it within 0.45 % for
// z <= 0.5 (tests/validation/restitution_default_step_test.cpp):
//
//   end-of-step velocity  the dashpot takes the normal velocity at t_{n+1}:
//       the half-step one plus half a step of the contact's acceleration,
//       estimated as its last one, (vn - vn_prev) / dt from the velocity
//       the contact had a step before (its history), plus the change of
//       its own spring force over the last drift. At rest both vanish, so
//       the static overlap is the spring's alone.
//   onset weight  the linear law's dashpot force jumps from 0 to Dn |vn| at
//       first touch, and the step's impulse stands for the window
//       [t_{n+1/2}, t_{n+3/2}]; on the contact's first step the dashpot is
//       weighted by the part of that window in contact, 1/2 + s, where s dt
//       is how long ago the touch was (s = overlap / (|vn| dt), in [0, 1]).
//   exit impulse  the same jump on opening: on the first step apart, the
//       dashpot of the last contact step is corrected by (s_e - 1/2), s_e dt
//       the time in contact after that step's sample (s_e = 1 - gap / (vn dt)).
//
// Hertz's dashpot vanishes with the overlap (Dn ~ overlap^1/4), so it has no
// jump to weight, and it keeps the half-step velocity: the end-of-step one
// cost the settle benchmark 12 % of its rate (a history read and write per
// contact) and did not help there. At its automatic step Hertz's rebound
// is within -4.3 % .. +1.4 % of COR 0.3 .. 0.9 (docs/validation.md), its
// steep rise at first touch being the cause: not corrected yet.
#include <algorithm>

namespace demfem::law {

// The normal velocity at the end of the step (< 0 approaching): vn the
// half-step velocity, vn_prev the contact's a step before (its first step:
// vn), spring_change the change of its spring force (> 0 pushing apart)
// over the last drift.
inline double dashpot_velocity(double vn, double vn_prev, double spring_change, double m_eff, double dt) {
  return vn + 0.5 * (vn - vn_prev) + 0.5 * dt * spring_change / m_eff;
}

// The dashpot's weight on the first step of a contact: 1/2 + s, s the
// fraction of the last drift spent in contact, from the overlap it made at
// the approach speed -vn; 1 when the pair is not approaching (it touched
// without closing: a tangential graze).
inline double onset_weight(double overlap, double vn, double dt) {
  if (!(vn < 0.0)) return 1.0;
  return 0.5 + std::min(1.0, overlap / (-vn * dt));
}

// The weight of the dashpot force Dn vn that the first step apart adds
// (> 0: more of the attractive end of the contact; < 0: it took too much):
// s_e - 1/2, s_e = 1 - gap / (vn dt) the fraction of the last drift still in
// contact; 0 when the pair is not separating.
inline double exit_weight(double gap, double vn, double dt) {
  if (!(vn > 0.0)) return 0.0;
  return 0.5 - std::min(1.0, gap / (vn * dt));
}

}  // namespace demfem::law
