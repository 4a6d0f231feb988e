/* The C API's sources, sinks and bonds: demfem_injection_add,
 * demfem_active_region_set, demfem_bond_add with valid and invalid
 * arguments, and what demfem_world_stats reports of them: the injected mass
 * against the rate, the deleted mass, a bond and its missing contact. */
#include <math.h>
#include <stdio.h>

#include "check.h"

static const double kRho = 2500.0, kG = 9.81, kRate = 0.02;

static void sources(void) {
  demfem_world* w = NULL;
  demfem_id part, injection, other_kind;
  demfem_injection_def in;
  demfem_active_region_def region;
  demfem_control_def control;
  demfem_stats stats;
  double t = 0.0;
  REQUIRE_OK(demfem_world_create(NULL, &w));
  part = check_sphere_part(w, kRho, 1e7, 0.3, &other_kind);
  REQUIRE_OK(demfem_control_def_default(&control));
  control.gravity[2] = -kG;
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_injection_def_default(&in));
  CHECK(in.t_end >= 1e20 && in.seed == 1 && in.radii == DEMFEM_RADII_UNIFORM);
  in.part = part;
  in.centre[2] = 0.5;
  in.length_x = in.length_y = 0.04;
  in.mass_rate = kRate;
  in.r_min = 1e-3;
  in.r_max = 2e-3;
  in.velocity[2] = -0.5;
  /* Refused: radii the wrong way, a rectangle too small, a material id as the part. */
  in.r_max = 0.5e-3;
  CHECK_STATUS(demfem_injection_add(w, &in, &injection), DEMFEM_STATUS_INVALID_ARGUMENT);
  in.r_max = 2e-3;
  in.length_x = 3e-3;
  CHECK_STATUS(demfem_injection_add(w, &in, &injection), DEMFEM_STATUS_INVALID_ARGUMENT);
  in.length_x = 0.04;
  in.part = other_kind;
  CHECK_STATUS(demfem_injection_add(w, &in, &injection), DEMFEM_STATUS_STALE_ID);
  in.part = part;
  in.radii = 7;
  CHECK_STATUS(demfem_injection_add(w, &in, &injection), DEMFEM_STATUS_INVALID_ARGUMENT);
  in.radii = DEMFEM_RADII_GAUSSIAN;
  CHECK_STATUS(demfem_injection_add(w, NULL, &injection), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_injection_add(w, &in, &injection), DEMFEM_STATUS_OK);
  CHECK(injection != 0);

  REQUIRE_OK(demfem_active_region_def_default(&region));
  region.lo[0] = region.lo[1] = -0.1;
  region.hi[0] = region.hi[1] = 0.1;
  region.lo[2] = 0.3;
  region.hi[2] = 0.6;
  CHECK_STATUS(demfem_active_region_set(w, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  region.hi[2] = 0.2;
  CHECK_STATUS(demfem_active_region_set(w, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  region.hi[2] = 0.6;
  CHECK_STATUS(demfem_active_region_set(w, &region), DEMFEM_STATUS_OK);

  REQUIRE_OK(demfem_world_initialize(w));
  CHECK_STATUS(demfem_injection_add(w, &in, &injection), DEMFEM_STATUS_WRONG_PHASE);
  REQUIRE_OK(demfem_world_step_to(w, 0.4, NULL));
  REQUIRE_OK(demfem_world_time(w, &t));
  stats.size = (int64_t)sizeof stats;
  REQUIRE_OK(demfem_world_stats(w, &stats));
  /* RMASS t within 2 % (and the spheres that fell out of the region are weighed). */
  CHECK_NEAR(stats.injected_mass, kRate * t, 0.02);
  CHECK(stats.injected > 100);
  CHECK(stats.removed > 0 && stats.removed_mass > 0.0);
  CHECK(stats.particles + stats.removed == stats.injected);
  CHECK_EQ_I64(stats.bonds, 0);
  REQUIRE_OK(demfem_world_destroy(w));
}

static void bonds(void) {
  demfem_world* w = NULL;
  demfem_id part, bond;
  demfem_bond_def b;
  demfem_control_def control;
  demfem_stats stats;
  const double x[6] = {0.0, 0.0, 0.0, 2e-3, 0.0, 0.0}, r[2] = {1e-3, 1e-3};
  REQUIRE_OK(demfem_world_create(NULL, &w));
  part = check_sphere_part(w, kRho, 1e8, 0.25, NULL);
  REQUIRE_OK(demfem_particles_add(w, part, 2, x, r, NULL, NULL));
  REQUIRE_OK(demfem_control_def_default(&control));
  control.dtinit = 1e-8;
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_bond_def_default(&b));
  CHECK(b.sfa == 1.0 && b.bendsf == 1.0 && b.maxgap == 1e-4);
  b.spheres = part;
  CHECK_STATUS(demfem_bond_add(w, &b, &bond), DEMFEM_STATUS_INVALID_ARGUMENT); /* PBN 0 */
  b.pbn = 1e8;
  b.pbs = 0.5;
  b.alpha = 1.5;
  CHECK_STATUS(demfem_bond_add(w, &b, &bond), DEMFEM_STATUS_INVALID_ARGUMENT);
  b.alpha = 0.0;
  b.pbn_s = NAN;
  CHECK_STATUS(demfem_bond_add(w, &b, &bond), DEMFEM_STATUS_INVALID_ARGUMENT);
  b.pbn_s = 0.0;
  CHECK_STATUS(demfem_bond_add(NULL, &b, &bond), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_bond_add(w, &b, &bond), DEMFEM_STATUS_OK);
  REQUIRE_OK(demfem_world_initialize(w));
  REQUIRE_OK(demfem_world_step(w, 10));
  stats.size = (int64_t)sizeof stats;
  REQUIRE_OK(demfem_world_stats(w, &stats));
  CHECK_EQ_I64(stats.bonds, 1);
  CHECK_EQ_I64(stats.broken_bonds, 0);
  CHECK_EQ_I64(stats.contacts, 0); /* touching, but bonded: no contact */
  CHECK(stats.bond_released_energy == 0.0);
  REQUIRE_OK(demfem_world_destroy(w));
}

int main(void) {
  sources();
  bonds();
  return check_summary();
}
