/*
 * invalid_args.h - the harness of the C API refusal tests (invalid_args_test.c,
 * invalid_args_running_test.c): REFUSED/ACCEPTED, which check the status, the
 * message and that the world stays usable; valid definitions to break one
 * field at a time; the main world and its entities. One copy per program.
 */
#ifndef DEMFEM_TESTS_CAPI_INVALID_ARGS_H
#define DEMFEM_TESTS_CAPI_INVALID_ARGS_H

#include <math.h>

#include "check.h"

#define IA DEMFEM_STATUS_INVALID_ARGUMENT
#define II DEMFEM_STATUS_INVALID_INPUT
#define STALE DEMFEM_STATUS_STALE_ID
#define WP DEMFEM_STATUS_WRONG_PHASE
#define OK DEMFEM_STATUS_OK

/* The world the refusals are made on (NULL: none), and its phase, for the
 * usability check that follows each one. */
static demfem_world* g_world = NULL;
static int g_running = 0;

static inline void check_usable_(const char* file, int line) {
  const double a[2] = {0.0, 1.0}, o[2] = {1.0, 1.0};
  demfem_id curve = 0;
  demfem_status s;
  if (!g_world) return;
  s = g_running ? demfem_world_step(g_world, 1) : demfem_curve_add(g_world, 2, a, o, &curve);
  if (!check_status_(s, OK, file, line,
                     g_running ? "(usable after it) demfem_world_step(world, 1)"
                               : "(usable after it) demfem_curve_add(world, 2, ...)"))
    return;
  if (!g_running) check_true_(curve != 0, file, line, "(usable after it) curve != 0");
}

/* `any`: any non-OK status; else `a` or `b`. */
static inline void refused_(demfem_status got, demfem_status a, demfem_status b, int any, const char* text,
                            const char* file, int line) {
  ++check_count_;
  if (any ? got == OK : (got != a && got != b)) {
    ++check_failures_;
    fprintf(stderr, "%s:%d: refusal failed: %s\n", file, line, text);
    if (any)
      fprintf(stderr, "    expected: any failure\n");
    else if (a == b)
      check_print_status_("expected", a);
    else
      fprintf(stderr, "    expected: %d (%s) or %d (%s)\n", (int)a, demfem_status_message(a), (int)b,
              demfem_status_message(b));
    check_print_status_("got     ", got);
    if (got != OK) fprintf(stderr, "    demfem_last_error(): \"%s\"\n", demfem_last_error());
  }
  /* CAPI_TEST_VERBOSE=1: which of two allowed codes the library chose. */
  if ((any || a != b) && getenv("CAPI_TEST_VERBOSE"))
    printf("%s:%d: %s -> %d (%s): \"%s\"\n", file, line, text, (int)got, demfem_status_message(got),
           demfem_world_last_error(g_world));
  if (got != OK) {
    /* The message of the world concerned (the thread's when there is none),
     * and the same in the thread's. */
    const char* wmsg = demfem_world_last_error(g_world);
    const char* tmsg = demfem_last_error();
    if (!check_true_(wmsg != NULL && wmsg[0] != '\0', file, line, "a message for the refusal"))
      fprintf(stderr, "    (of %s)\n", text);
    else if (!check_true_(tmsg != NULL && strcmp(wmsg, tmsg) == 0, file, line,
                          "demfem_world_last_error(world) == demfem_last_error()"))
      fprintf(stderr, "    (of %s)\n    world: \"%s\"\n    thread: \"%s\"\n", text, wmsg,
              tmsg ? tmsg : "(null)");
  }
  check_usable_(file, line);
}

#define REFUSED(call, s) refused_((call), (s), (s), 0, #call, __FILE__, __LINE__)
#define REFUSED_ANY(call) refused_((call), OK, OK, 1, #call, __FILE__, __LINE__)

/* A valid call made among the refusals. */
#define ACCEPTED(call) check_status_((call), OK, __FILE__, __LINE__, #call)

/* Shared data for the calls. */
static const double a2[2] = {0.0, 1.0}, o2[2] = {1.0, 1.0};
static const double sphere_x[6] = {0.0, 0.0, 0.01, 0.01, 0.0, 0.01};
static const double sphere_r[2] = {1.0e-3, 1.0e-3};
static const double plate_x[12] = {-0.05, -0.05, -0.3, 0.05,  -0.05, -0.3,
                                   0.05,  0.05,  -0.3, -0.05, 0.05,  -0.3};
static const int64_t plate_quad[4] = {0, 1, 2, 3};
static const int64_t fe_ids[4] = {501, 502, 503, 504};
static const double fe_x[12] = {-0.05, -0.05, -0.5, 0.05, -0.05, -0.5, 0.05, 0.05, -0.5, -0.05, 0.05, -0.5};
static const int64_t fe_shell[4] = {501, 502, 503, 504};
static const char* const small_deck =
    "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-3\n*MAT_ELASTIC\n1,2500,1e7,0.3\n*PART\np\n1,0,1\n"
    "*NODE\n1,0,0,0.01\n*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,0.001\n*END\n";

static inline demfem_status noop_callback(void* user, demfem_id surface, double time, double dt,
                                          int64_t count, const double* forces, double* positions,
                                          double* velocities) {
  (void)user, (void)surface, (void)time, (void)dt, (void)count, (void)forces, (void)positions,
      (void)velocities;
  return OK;
}

/* Valid definitions of everything (the refusals change one field). */
static inline demfem_material_def valid_material(void) {
  demfem_material_def d;
  demfem_material_def_default(&d);
  d.density = 2500.0;
  d.youngs = 1.0e7;
  d.poisson = 0.3;
  return d;
}
static inline demfem_control_def valid_control(void) {
  demfem_control_def d;
  demfem_control_def_default(&d);
  d.end_time = 1.0e-3;
  d.dtinit = 1.0e-5;
  d.gravity[2] = -9.81;
  return d;
}
static inline demfem_wall_def valid_wall(void) {
  demfem_wall_def d;
  demfem_wall_def_default(&d);
  d.normal[2] = 1.0;
  return d;
}
static inline demfem_fe_part_def valid_fe_part(void) {
  demfem_fe_part_def d;
  demfem_fe_part_def_default(&d);
  d.material = DEMFEM_FE_ELASTIC;
  d.formulation = DEMFEM_SHELL_BELYTSCHKO_TSAY;
  d.density = 1000.0;
  d.youngs = 1.0e7;
  d.poisson = 0.3;
  d.thickness = 0.01;
  return d;
}
static inline demfem_host_surface_def valid_host(demfem_id spheres) {
  demfem_host_surface_def d;
  demfem_host_surface_def_default(&d);
  d.spheres = spheres;
  d.node_count = 4;
  d.positions = plate_x;
  d.element_count = 1;
  d.nodes_per_element = 4;
  d.connectivity = plate_quad;
  d.damp = 0.1;
  return d;
}

static inline demfem_domain_def valid_domain(void) {
  demfem_domain_def d;
  int k;
  demfem_domain_def_default(&d);
  for (k = 0; k < 3; ++k) {
    d.lo[k] = -1.0;
    d.hi[k] = 1.0;
  }
  return d;
}
/* Node 501 (of the main world) moving at 0 along z. Never added: 501 has
 * an SPC, and the refusals change one field of it. */
static inline demfem_fe_motion_def valid_motion(void) {
  demfem_fe_motion_def d;
  demfem_fe_motion_def_default(&d);
  d.node_id = 501;
  d.dof = 3;
  d.vad = DEMFEM_MOTION_VELOCITY;
  d.scale = 0.0;
  return d;
}

/* The entities of the main world and of the others, for the stale ids. */
typedef struct entities {
  demfem_id material, part, curve, wall, fe_part, coupling, host;
  demfem_world* other_world;            /* a second, live world */
  demfem_id other_material, other_part; /* of it */
  demfem_id dead_material, dead_part;   /* of a destroyed world */
  demfem_id made_up;
} entities;

/* A definition struct padded beyond the library's, claiming the bigger size. */
#define BIGGER(type, valid)                  \
  struct {                                   \
    type def;                                \
    unsigned char newer[16];                 \
  } big_##type;                              \
  memset(&big_##type, 0, sizeof big_##type); \
  big_##type.def = (valid);                  \
  big_##type.def.size = (int64_t)sizeof big_##type

static inline void other_worlds(entities* e) {
  demfem_world* dead = NULL;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_part_def_default(&part);

  /* The same calls in the same order as in the main world: if ids were
   * plain counters they would collide, and a world could not tell its own
   * from another's. */
  REQUIRE_OK(demfem_world_create(NULL, &e->other_world));
  REQUIRE_OK(demfem_material_add(e->other_world, &mat, &e->other_material));
  part.material = e->other_material;
  part.id = 5;
  REQUIRE_OK(demfem_part_add(e->other_world, &part, &e->other_part));

  REQUIRE_OK(demfem_world_create(NULL, &dead));
  REQUIRE_OK(demfem_material_add(dead, &mat, &e->dead_material));
  part.material = e->dead_material;
  REQUIRE_OK(demfem_part_add(dead, &part, &e->dead_part));
  REQUIRE_OK(demfem_world_destroy(dead));
}

static inline demfem_world* build_main(entities* e) {
  demfem_world* w = NULL;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_contact_def contact;
  demfem_control_def control = valid_control();
  demfem_wall_def wall = valid_wall();
  demfem_fe_part_def fe = valid_fe_part();
  demfem_coupling_def coupling;
  demfem_host_surface_def host;
  const int64_t ids[2] = {1, 2};

  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_material_add(w, &mat, &e->material));
  demfem_part_def_default(&part);
  part.id = 5;
  part.material = e->material;
  REQUIRE_OK(demfem_part_add(w, &part, &e->part));
  REQUIRE_OK(demfem_particles_add(w, e->part, 2, sphere_x, sphere_r, NULL, ids));
  demfem_contact_def_default(&contact);
  REQUIRE_OK(demfem_contact_set(w, &contact));
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_wall_add(w, &wall, &e->wall));
  REQUIRE_OK(demfem_curve_add(w, 2, a2, o2, &e->curve));
  REQUIRE_OK(demfem_fe_part_add(w, &fe, &e->fe_part));
  REQUIRE_OK(demfem_fe_nodes_add(w, 4, fe_ids, fe_x, NULL));
  REQUIRE_OK(demfem_fe_shells_add(w, e->fe_part, 1, fe_shell, NULL));
  REQUIRE_OK(demfem_fe_spc_add(w, 4, fe_ids, 63));
  demfem_coupling_def_default(&coupling);
  coupling.spheres = e->part;
  coupling.surface = e->fe_part;
  coupling.damp = 0.1;
  REQUIRE_OK(demfem_coupling_add(w, &coupling, &e->coupling));
  host = valid_host(e->part);
  REQUIRE_OK(demfem_host_surface_add(w, &host, &e->host));
  e->made_up = (demfem_id)0x7fffffffffff1234ull;
  return w;
}

#endif
