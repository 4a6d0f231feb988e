#pragma once
// Specimen preparation (*DEMFEM_GENERATE): N spheres of one part with radii
// uniform in [RMIN, RMAX] placed at random, without overlap, inside a
// region (a box or a cylinder of *DEMFEM_MEASURE_REGION: the mould). Random
// sequential addition: each centre is drawn uniformly where its sphere lies
// wholly inside the region and kept when it overlaps no sphere placed
// before (nor any sphere already in the model); a sphere that finds no room
// in kPlacementTries draws ends the generation (refused). It jams near a solid fraction of 0.38 (Feder's RSA
// limit, lower for a small mould); prepare dense specimens by generating
// loose and growing the radii (*DEMFEM_RADIUS_EXPANSION). Reproducible: the
// same SEED gives the same spheres bit for bit.
#include <cstdint>

#include "demfem/base/rules.hpp"
#include "demfem/core/measure.hpp"
#include "demfem/core/particles.hpp"

namespace demfem {

inline constexpr int64_t kPlacementTries = 100000;

struct SphereGeneration {
  int32_t part = -1;  // PID: index into Model::parts
  int64_t count = 0;  // N
  double r_min = 0.0, r_max = 0.0;
  uint64_t seed = 1;
  MeasureRegion region;  // RID: where the spheres go
  int64_t first_id = 1;  // node ids first_id, first_id + 1, ...

  // N positive (at most 2^31 - 1), RMIN positive, RMAX not below RMIN, the
  // region valid and wide enough for a sphere of RMAX.
  FieldCheck check() const;
};

// Appends the spheres to `p` (part g.part, mass and inertia of a solid
// sphere of `density`). Throws Error (InvalidInput) when the rules fail or
// when not all of them fit: how many did, and their solid fraction.
void generate_spheres(const SphereGeneration& g, double density, Particles& p);

}  // namespace demfem
