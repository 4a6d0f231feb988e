/*
 * measure_test.c - measurement regions through the C API
 * (demfem_measure_region_add / _find, demfem_measure).
 *
 * A periodic FCC crystal of 108 spheres built by calls, overlapping its 12
 * neighbours: demfem_measure gives the analytic Love-Weber stress
 * -8 l F / a^3 (F the Hertz force) within 1e-9, the solid fraction and the
 * coordination 12, at t = 0 and after steps; a deck's region is found by
 * its ID. Then the refusals: rules in the struct's field names, a taken
 * id, the wrong phase, a stale id, a wrong out->size.
 */
#include <math.h>

#include "check.h"

#define CELLS 3
#define SPHERES (4 * CELLS * CELLS * CELLS)

static const double kA = 1e-3, kR = 0.36e-3, kE = 1e7, kNu = 0.3;

static demfem_world* crystal(demfem_id* region) {
  demfem_world* w = NULL;
  demfem_material_def mat;
  demfem_part_def part;
  demfem_contact_def contact;
  demfem_control_def control;
  demfem_domain_def domain;
  demfem_measure_region_def def;
  demfem_id material = 0, p = 0;
  static double x[3 * SPHERES], r[SPHERES];
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const double side = CELLS * kA;
  int i, j, k, b, n = 0;
  for (i = 0; i < CELLS; ++i)
    for (j = 0; j < CELLS; ++j)
      for (k = 0; k < CELLS; ++k)
        for (b = 0; b < 4; ++b) {
          x[3 * n] = kA * (i + 0.25 + basis[b][0]);
          x[3 * n + 1] = kA * (j + 0.25 + basis[b][1]);
          x[3 * n + 2] = kA * (k + 0.25 + basis[b][2]);
          r[n++] = kR;
        }
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_material_def_default(&mat));
  mat.id = 1;
  mat.density = 2500.0;
  mat.youngs = kE;
  mat.poisson = kNu;
  REQUIRE_OK(demfem_material_add(w, &mat, &material));
  REQUIRE_OK(demfem_part_def_default(&part));
  part.material = material;
  part.id = 1;
  REQUIRE_OK(demfem_part_add(w, &part, &p));
  REQUIRE_OK(demfem_particles_add(w, p, SPHERES, x, r, NULL, NULL));
  REQUIRE_OK(demfem_contact_def_default(&contact));
  contact.normal_law = DEMFEM_NORMAL_HERTZ;
  REQUIRE_OK(demfem_contact_set(w, &contact));
  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = 1e-3;
  control.dtinit = 1e-7;
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_domain_def_default(&domain));
  domain.hi[0] = domain.hi[1] = domain.hi[2] = side;
  domain.periodic[0] = domain.periodic[1] = domain.periodic[2] = 1;
  REQUIRE_OK(demfem_domain_set(w, &domain));
  REQUIRE_OK(demfem_measure_region_def_default(&def));
  def.id = 4;
  def.x2 = def.y2 = def.z2 = side;
  REQUIRE_OK(demfem_measure_region_add(w, &def, region));
  return w;
}

static void check_crystal(const demfem_measurement* m) {
  const double l = kA / sqrt(2.0), overlap = 2.0 * kR - l;
  const double y_eff = kE / (2.0 * (1.0 - kNu * kNu));
  const double force = 4.0 / 3.0 * y_eff * sqrt(0.5 * kR) * pow(overlap, 1.5);
  const double pressure = 8.0 * l * force / (kA * kA * kA);
  const double side = CELLS * kA;
  const double pi = 3.14159265358979323846;
  int k;
  CHECK_EQ_I64(m->spheres, SPHERES);
  CHECK_NEAR(m->solid_fraction, SPHERES * 4.0 / 3.0 * pi * kR * kR * kR / (side * side * side), 1e-12);
  CHECK(m->coordination == 12.0);
  CHECK(m->coordination_mech == 12.0);
  for (k = 0; k < 3; ++k) CHECK_NEAR(m->stress[k], -pressure, 1e-9);
  for (k = 3; k < 6; ++k) CHECK(fabs(m->stress[k]) <= 1e-9 * pressure);
}

static void crystal_by_calls(void) {
  demfem_id region = 0, found = 0;
  demfem_measurement m;
  demfem_world* w = crystal(&region);
  memset(&m, 0, sizeof m);
  m.size = sizeof m;
  CHECK_STATUS(demfem_measure(w, region, &m), DEMFEM_STATUS_WRONG_PHASE); /* still building */
  CHECK_STATUS(demfem_measure_region_find(w, 4, &found), DEMFEM_STATUS_OK);
  CHECK(found == region);
  REQUIRE_OK(demfem_world_initialize(w));
  CHECK_STATUS(demfem_measure(w, region, &m), DEMFEM_STATUS_OK);
  CHECK(m.time == 0.0);
  check_crystal(&m);
  /* Any step: the world keeps the contact forces of each. */
  REQUIRE_OK(demfem_world_step(w, 7));
  CHECK_STATUS(demfem_measure(w, region, &m), DEMFEM_STATUS_OK);
  CHECK_NEAR(m.time, 7e-7, 1e-12);
  check_crystal(&m);
  /* An older caller's struct, up to spheres: only that is written. */
  {
    demfem_measurement old;
    memset(&old, 0xab, sizeof old);
    old.size = (int64_t)(sizeof(int64_t) + sizeof(double) + sizeof(int64_t));
    CHECK_STATUS(demfem_measure(w, region, &old), DEMFEM_STATUS_OK);
    CHECK_EQ_I64(old.spheres, SPHERES);
    CHECK(((const unsigned char*)&old.solid_fraction)[0] == 0xab);
  }
  m.size = 4;
  CHECK_STATUS(demfem_measure(w, region, &m), DEMFEM_STATUS_INVALID_ARGUMENT);
  m.size = sizeof m + 8;
  CHECK_STATUS(demfem_measure(w, region, &m), DEMFEM_STATUS_INVALID_ARGUMENT);
  m.size = sizeof m;
  CHECK_STATUS(demfem_measure(w, region, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_measure(w, 0, &m), DEMFEM_STATUS_INVALID_ARGUMENT);
  {
    demfem_id part = 0;
    REQUIRE_OK(demfem_part_find(w, 1, &part));
    CHECK_STATUS(demfem_measure(w, part, &m), DEMFEM_STATUS_STALE_ID);
  }
  {
    demfem_measure_region_def def;
    demfem_id again = 0;
    REQUIRE_OK(demfem_measure_region_def_default(&def));
    def.id = 5;
    def.x2 = def.y2 = def.z2 = 1.0;
    CHECK_STATUS(demfem_measure_region_add(w, &def, &again), DEMFEM_STATUS_WRONG_PHASE);
  }
  CHECK_STATUS(demfem_measure_region_find(w, 99, &found), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(found == 0);
  REQUIRE_OK(demfem_world_destroy(w));
}

static void refusals(void) {
  demfem_world* w = NULL;
  demfem_measure_region_def def;
  demfem_id region = 0;
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_measure_region_def_default(&def));
  CHECK(def.type == DEMFEM_REGION_BOX);
  CHECK(def.dt == 0.0);
  def.x2 = def.y2 = def.z2 = 1.0;
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_INVALID_ARGUMENT); /* id 0 */
  CHECK(strstr(demfem_world_last_error(w), "def->id") != NULL);
  def.id = 1;
  def.type = 3;
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "def->type must be 1 (box) or 2 (cylinder)") != NULL);
  def.type = DEMFEM_REGION_CYLINDER;
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "def->r must be positive") != NULL);
  def.r = NAN;
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  def.r = 0.5;
  def.dt = -1.0;
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "def->dt must not be negative") != NULL);
  def.dt = 0.0;
  def.z1 = INFINITY;
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "def->z1") != NULL);
  def.z1 = 0.0;
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_OK);
  CHECK(region != 0);
  CHECK_STATUS(demfem_measure_region_add(w, &def, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "taken") != NULL);
  CHECK_STATUS(demfem_measure_region_add(w, NULL, &region), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_measure_region_add(w, &def, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_measure_region_find(w, 1, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  REQUIRE_OK(demfem_world_destroy(w));
}

/* A deck's *DEMFEM_MEASURE_REGION, found by its ID and measured. */
static void from_a_deck(void) {
  const char* deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-3\n*CONTROL_TIMESTEP\n1.0e-6\n"
      "*MAT_ELASTIC\n1,2500.0,1.0e7,0.3\n*PART\ngrains\n1,0,1\n"
      "*DEMFEM_MEASURE_REGION\n12,2,0\n0,0,-1,0,0,1,0.01\n"
      "*NODE\n1,0,0,0\n2,0.1,0,0\n*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,0.001\n2,1,0,0,0.001\n*END\n";
  demfem_world* w = NULL;
  demfem_id region = 0;
  demfem_measurement m;
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_world_load_deck_text(w, deck, "region.k"));
  CHECK_STATUS(demfem_measure_region_find(w, 12, &region), DEMFEM_STATUS_OK);
  REQUIRE_OK(demfem_world_initialize(w));
  REQUIRE_OK(demfem_world_step(w, 3));
  m.size = sizeof m;
  CHECK_STATUS(demfem_measure(w, region, &m), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(m.spheres, 1); /* the sphere at x = 0.1 lies outside the cylinder */
  CHECK_NEAR(m.solid_fraction, (4.0 / 3.0 * 1e-9) / (0.01 * 0.01 * 2.0), 1e-12);
  CHECK(m.coordination == 0.0);
  REQUIRE_OK(demfem_world_destroy(w));
}

int main(void) {
  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  crystal_by_calls();
  refusals();
  from_a_deck();
  return check_summary();
}
