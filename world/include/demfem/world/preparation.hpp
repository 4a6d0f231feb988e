#pragma once
// *DEMFEM_RADIUS_EXPANSION: specimen preparation by radius expansion (PFC's
// way, WooDEM's cylTriax's): every sphere's radius grows at the relative
// rate RATE, r <- r (1 + RATE dt) each step, at the same density, until a
// measurement region (RID, a *DEMFEM_MEASURE_REGION) reaches TARGET: its
// solid fraction (MODE 1) or its mean stress p = -(sxx + syy + szz) / 3,
// compression positive (MODE 2). A solid fraction is then kept: growth
// stops for good and the run goes on to ENDTIM (the specimen settles). A
// stress is then held, as a servo on the radii: the radii grow or shrink at
// RATE times the relative error, clamped to [-1, 1], until ENDTIM, so the
// specimen written at the end carries the target stress (growth stopped at
// the target lets a packing near jamming relax to no stress at all).
// The friction during growth is
// the deck's: 0 packs dense, the grains' own friction packs loose; the
// test decks that *INCLUDE the specimen (written at the end of the run,
// io) restore the grains' friction.
#include <cmath>
#include <cstdint>

#include "demfem/base/rules.hpp"

namespace demfem::world {

// The region is checked every this many steps (the overshoot is
// 3 RATE dt kExpansionCheckSteps in solid fraction).
inline constexpr int64_t kExpansionCheckSteps = 10;

struct RadiusExpansion {
  enum class Target : int { SolidFraction = 1, MeanStress = 2 };
  int64_t region_id = 0;  // RID
  Target mode = Target::SolidFraction;
  double target = 0.0;  // TARGET
  double rate = 0.0;    // RATE, per unit time

  // RID positive; MODE 1 or 2; TARGET in (0, 1) for a solid fraction,
  // positive for a stress; RATE positive.
  FieldCheck check() const {
    if (region_id <= 0) return FieldError{"RID", "must be a positive region id (*DEMFEM_MEASURE_REGION)"};
    if (mode != Target::SolidFraction && mode != Target::MeanStress)
      return FieldError{"MODE", "must be 1 (solid fraction) or 2 (mean stress)"};
    if (mode == Target::SolidFraction && !(target > 0.0 && target < 1.0))
      return FieldError{"TARGET", "must lie in (0, 1) (a solid fraction)"};
    return rule::first({rule::positive("TARGET", target), rule::positive("RATE", rate)});
  }
};

}  // namespace demfem::world
