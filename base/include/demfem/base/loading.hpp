#pragma once
// What the DEM and the FE structures of a run share, fixed while it runs:
// the time control, the load curves and the body loads. A world holds them
// once (world::WorldModel) and gives them to both sides; neither side owns
// a copy that a front end must keep in step.
#include <optional>
#include <string>
#include <vector>

#include "demfem/base/curve.hpp"
#include "demfem/base/rules.hpp"
#include "demfem/base/vec3.hpp"

namespace demfem {

// *CONTROL_TERMINATION and *CONTROL_TIMESTEP.
struct TimeControl {
  double end_time = 0.0;  // ENDTIM
  int64_t end_cycle = 0;  // ENDCYC: > 0, the run also stops after this many steps
  // DTMIN: the run stops when the step falls below DTMIN times the first
  // one (LS-DYNA's TSMIN); demfem's step is fixed for a run, so it is never
  // reached for DTMIN < 1.
  double dtmin = 0.0;
  double dtinit = 0.0;  // DTINIT: > 0, a fixed step
  double tssfac = 0.9;  // TSSFAC: the scale on the automatic step
  // ENDTIM, ENDCYC, DTINIT not negative, DTMIN in [0, 1), TSSFAC in (0, 1].
  FieldCheck check() const {
    if (FieldCheck e =
            rule::first({rule::not_negative("ENDTIM", end_time), rule::not_negative("DTINIT", dtinit)}))
      return e;
    if (end_cycle < 0) return FieldError{"ENDCYC", "must not be negative"};
    if (!(dtmin >= 0.0 && dtmin < 1.0))
      return FieldError{"DTMIN", "must lie in [0, 1) (the run would stop before its first step)"};
    if (!(tssfac > 0.0 && tssfac <= 1.0)) return FieldError{"TSSFAC", "must lie in (0, 1]"};
    return std::nullopt;
  }
};

// *LOAD_BODY_X/Y/Z: the acceleration -SF * curve(t) along the axis (LS-DYNA's
// sign: SF = 9.81 along z is gravity toward -z), on spheres and FE nodes alike.
struct BodyLoad {
  int axis = 2;
  int curve = -1;  // index into Loading::curves; -1: constant 1
  double scale = 1.0;
};

struct Loading {
  std::vector<Curve> curves;  // *DEFINE_CURVE, in deck order
  std::vector<BodyLoad> body_loads;

  // Inline, so that it compiles with the flags of the side that steps
  // (core and fem are built for the machine's CPU, base is not).
  Vec3 body_acceleration(double t) const {
    Vec3 g;
    for (const BodyLoad& load : body_loads) {
      const double value =
          load.scale * (load.curve >= 0 ? curves[static_cast<size_t>(load.curve)].eval(t) : 1.0);
      g[load.axis] -= value;  // LS-DYNA: a positive body load pulls toward -axis
    }
    return g;
  }
  // curve(t) of a curve index, or `none` for -1.
  double curve_value(int curve, double t, double none) const {
    return curve >= 0 ? curves[static_cast<size_t>(curve)].eval(t) : none;
  }
  bool has_curve(int curve) const { return curve >= -1 && curve < static_cast<int>(curves.size()); }
};

}  // namespace demfem
