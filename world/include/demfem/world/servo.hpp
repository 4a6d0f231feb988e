#pragma once
// *DEMFEM_SERVO: a rigid part moved along one axis so that the contact force
// the spheres put on it follows a target, as PFC's servo walls and
// LIGGGHTS's fix mesh/surface/stress/servo do: before each step the part's
// velocity along DOF is set to
//   v = GAIN (F - SF curve(t)),  clamped to [-VMAX, VMAX],
// F the DOF component of the spheres' contact force on the part at t (the
// part's row of rcforc.csv). A platen that the spheres push toward +z (a top
// platen) holds a positive SF; one they push toward -z (a bottom platen) a
// negative one; a stress target is SF = sigma A.
//
// Choosing GAIN: with K the stiffness the part feels (the contact
// stiffnesses Kn of the n_c contacts on it, in series with the specimen
// behind them), the force closes on its target as exp(-t / tau) with
// tau = 1 / (GAIN K), provided that is slow against the specimen's
// response. The discrete loop is stable for GAIN K dt < 1: PFC's rule
// GAIN = alpha / (K dt) with alpha <= 0.5, K ~ n_c Kn. For a quasi-static
// test pick tau much longer than the time a wave needs to cross the
// specimen (tau = alpha-independent: GAIN = 1 / (K tau)), and VMAX to bound
// the strain rate (the inertial number) while the platen travels to
// contact. The velocity is held as a prescribed motion, so its work enters
// the energy balance as the constraint's.
#include <cmath>
#include <cstdint>

#include "demfem/base/rules.hpp"

namespace demfem::world {

struct ServoDefinition {
  int32_t part = -1;    // index into the FE model's parts (a *MAT_RIGID part)
  int64_t part_id = 0;  // its PID, for messages
  int dof = 3;          // DOF: 1, 2, 3 translation along x, y, z
  int curve = -1;       // LCID: index into the run's curves; -1: constant 1
  double scale = 0.0;   // SF: the target force at curve value 1
  double gain = 0.0;    // GAIN > 0: velocity per unit force error
  double vmax = 0.0;    // VMAX > 0: the largest speed

  // DOF 1, 2 or 3; SF finite; GAIN and VMAX positive.
  FieldCheck check() const {
    if (dof < 1 || dof > 3) return FieldError{"DOF", "must be 1, 2 or 3 (translation along x, y, z)"};
    if (!std::isfinite(scale)) return FieldError{"SF", "must be a finite number"};
    return rule::first({rule::positive("GAIN", gain), rule::positive("VMAX", vmax)});
  }
  // The velocity for the force `force` against the target `target`.
  double velocity(double force, double target) const {
    const double v = gain * (force - target);
    return v > vmax ? vmax : (v < -vmax ? -vmax : v);
  }
};

}  // namespace demfem::world
