/*
 * bad_input_test.c - the C API's cases of issue 12 ("bad input and silent
 * misreads"), each once a crash, a hang, an OK over garbage or a silent
 * acceptance: a sphere put onto another (by add and by set), counts whose
 * 3 * count overflowed, a refusal message that overflowed first + count,
 * FE ids the deck refuses, the 16-bit world serial in ids, a destroy from
 * the callback without a message, a view of a field FE nodes lack, and
 * /dev/zero as a deck.
 */
#include <stdint.h>
#include <string.h>

#include "check.h"

#define R 1.0e-3

static int contains(const char* s, const char* part) { return s && strstr(s, part) != NULL; }

/* Two spheres apart, no gravity, fixed step; `extra_x` (3 doubles) adds a
 * third sphere there when not NULL. Not initialized. */
static demfem_world* two_spheres(const double* extra_x, demfem_id* part) {
  demfem_world* w = NULL;
  demfem_control_def control;
  double x[9] = {0.0, 0.0, 0.0, 5 * R, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double radii[3] = {R, R, R};
  REQUIRE_OK(demfem_world_create(NULL, &w));
  *part = check_sphere_part(w, 2500.0, 1.0e7, 0.3, NULL);
  if (extra_x) memcpy(x + 6, extra_x, 3 * sizeof(double));
  REQUIRE_OK(demfem_particles_add(w, *part, extra_x ? 3 : 2, x, radii, NULL, NULL));
  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = 1.0e-3;
  control.dtinit = 1.0e-5;
  REQUIRE_OK(demfem_control_set(w, &control));
  return w;
}

static void sphere_onto_another(void) {
  demfem_id part;
  const double on_first[3] = {0.0, 0.0, 0.0};
  demfem_world* w = two_spheres(on_first, &part);
  /* added onto sphere 1: initialize refuses (the step once returned OK over NaN) */
  CHECK_STATUS(demfem_world_initialize(w), DEMFEM_STATUS_INVALID_INPUT);
  CHECK(contains(demfem_world_last_error(w), "overlap by 0.002 (200 %"));
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);

  w = two_spheres(NULL, &part);
  REQUIRE_OK(demfem_world_initialize(w));
  {
    double x[6];
    REQUIRE_OK(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3));
    x[3] = x[0];
    x[4] = x[1];
    x[5] = x[2];
    /* set onto the other: refused, naming both */
    CHECK_STATUS(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3), DEMFEM_STATUS_INVALID_ARGUMENT);
    CHECK(contains(demfem_world_last_error(w), "nodes 1 and 2"));
  }
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

static void counts_that_overflowed(void) {
  demfem_id part;
  demfem_world* w = two_spheres(NULL, &part);
  const double x[3] = {0.0, 0.0, 1.0};
  const double r[1] = {R};
  const int64_t ids[1] = {77};
  double out[3];
  /* 3 * count overflowed int64 in the finiteness check */
  CHECK_STATUS(demfem_particles_add(w, part, INT64_MAX / 3 + 1, x, r, NULL, NULL),
               DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(contains(demfem_world_last_error(w), "is more than a world holds"));
  CHECK_STATUS(demfem_fe_nodes_add(w, INT64_MAX / 3 + 1, ids, x, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  REQUIRE_OK(demfem_world_initialize(w));
  /* first + count overflowed in the refusal's own message */
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 1, INT64_MAX, out, 3),
               DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(contains(demfem_world_last_error(w), "9223372036854775807 rows from row 1 do not lie inside [0, 2)"));
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

static void fe_ids_the_deck_refuses(void) {
  demfem_id part, fe;
  demfem_world* w = two_spheres(NULL, &part);
  demfem_fe_part_def def;
  const int64_t nodes[4] = {11, 12, 13, 14}, quad[4] = {11, 12, 13, 14}, negative[1] = {-5};
  const int64_t twice[2] = {9, 9};
  const double x[12] = {0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  const int64_t sphere_id[1] = {2};
  const double xs[3] = {0, 0, 2};
  REQUIRE_OK(demfem_fe_part_def_default(&def));
  def.youngs = 1.0e9;
  def.density = 1000.0;
  def.thickness = 1.0e-3;
  REQUIRE_OK(demfem_fe_part_add(w, &def, &fe));
  REQUIRE_OK(demfem_fe_nodes_add(w, 4, nodes, x, NULL));
  REQUIRE_OK(demfem_fe_shells_add(w, fe, 1, quad, negative));
  CHECK_STATUS(demfem_world_initialize(w), DEMFEM_STATUS_INVALID_INPUT);
  CHECK(contains(demfem_world_last_error(w), "element -5: ids must be positive"));
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);

  w = two_spheres(NULL, &part);
  REQUIRE_OK(demfem_fe_part_add(w, &def, &fe));
  REQUIRE_OK(demfem_fe_nodes_add(w, 4, nodes, x, NULL));
  {
    int64_t two[8];
    memcpy(two, quad, sizeof quad);
    memcpy(two + 4, quad, sizeof quad);
    REQUIRE_OK(demfem_fe_shells_add(w, fe, 2, two, twice));
  }
  CHECK_STATUS(demfem_world_initialize(w), DEMFEM_STATUS_INVALID_INPUT);
  CHECK(contains(demfem_world_last_error(w), "element 9 is defined twice"));
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);

  w = two_spheres(NULL, &part);
  REQUIRE_OK(demfem_fe_part_add(w, &def, &fe));
  REQUIRE_OK(demfem_fe_nodes_add(w, 4, nodes, x, NULL));
  REQUIRE_OK(demfem_fe_shells_add(w, fe, 1, quad, NULL));
  REQUIRE_OK(demfem_fe_nodes_add(w, 1, sphere_id, xs, NULL)); /* the id of sphere 2 */
  CHECK_STATUS(demfem_world_initialize(w), DEMFEM_STATUS_INVALID_INPUT);
  CHECK(contains(demfem_world_last_error(w), "node 2 is both a sphere and an FE node"));
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

/* The serial was 16 bits and skipped 0: the world made after 65 534 others
 * had the serial of the first again, and took its ids. */
static void old_ids_stay_stale(void) {
  demfem_id part, part_again;
  demfem_world* old = two_spheres(NULL, &part);
  demfem_world* w = NULL;
  int k;
  CHECK_STATUS(demfem_world_destroy(old), DEMFEM_STATUS_OK);
  for (k = 0; k < 65534; ++k) {
    if (demfem_world_create(NULL, &w) != DEMFEM_STATUS_OK) break;
    demfem_world_destroy(w);
  }
  CHECK_EQ_I64(k, 65534);
  w = two_spheres(NULL, &part_again);
  {
    const double x[3] = {0.0, 0.0, 1.0};
    const double r[1] = {R};
    CHECK_STATUS(demfem_particles_add(w, part, 1, x, r, NULL, NULL), DEMFEM_STATUS_STALE_ID);
  }
  CHECK(part != part_again);
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

static demfem_status destroy_from_callback(void* user, demfem_id surface, double t, double dt, int64_t count,
                                           const double* forces, double* positions, double* velocities) {
  demfem_world* w = (demfem_world*)user;
  (void)surface;
  (void)t;
  (void)dt;
  (void)count;
  (void)forces;
  (void)positions;
  (void)velocities;
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_LOCKED);
  /* the refusal says why, on the world that lives on */
  CHECK(contains(demfem_world_last_error(w), "cannot be destroyed from its own host callback"));
  return DEMFEM_STATUS_OK;
}

static void destroy_inside_a_callback(void) {
  demfem_id part, surface;
  demfem_world* w = two_spheres(NULL, &part);
  demfem_host_surface_def host;
  const double x[12] = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1};
  const int64_t quad[4] = {0, 1, 2, 3};
  REQUIRE_OK(demfem_host_surface_def_default(&host));
  host.node_count = 4;
  host.positions = x;
  host.element_count = 1;
  host.nodes_per_element = 4;
  host.connectivity = quad;
  host.spheres = part;
  REQUIRE_OK(demfem_host_surface_add(w, &host, &surface));
  REQUIRE_OK(demfem_world_initialize(w));
  REQUIRE_OK(demfem_world_set_host_callback(w, destroy_from_callback, w));
  CHECK_STATUS(demfem_world_step(w, 1), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

static void views_and_decks(void) {
  demfem_id part;
  demfem_world* w = two_spheres(NULL, &part);
  demfem_view view;
  REQUIRE_OK(demfem_world_initialize(w));
  /* FE nodes have no radius, with or without FE nodes in the world */
  CHECK_STATUS(demfem_fe_nodes_view(w, DEMFEM_FIELD_RADIUS, &view), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_fe_nodes_view(w, DEMFEM_FIELD_POSITION, &view), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
  /* /dev/zero never ended its first line */
  REQUIRE_OK(demfem_world_create(NULL, &w));
  CHECK_STATUS(demfem_world_load_deck(w, "/dev/zero"), DEMFEM_STATUS_INVALID_INPUT);
  CHECK(contains(demfem_world_last_error(w), "NUL byte"));
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

int main(void) {
  sphere_onto_another();
  counts_that_overflowed();
  fe_ids_the_deck_refuses();
  old_ids_stay_stale();
  destroy_inside_a_callback();
  views_and_decks();
  return check_summary();
}
