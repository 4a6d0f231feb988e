/*
 * invalid_args_test.c - every function refuses what the header says it
 * refuses, says why, and leaves the world usable.
 *
 * The header's rules:
 *   NULL, a wrong count or size, a NaN        DEMFEM_STATUS_INVALID_ARGUMENT
 *   an id of another kind, world or a
 *   destroyed world (and one never issued)    DEMFEM_STATUS_STALE_ID
 *   a building call while running, or the
 *   reverse                                   DEMFEM_STATUS_WRONG_PHASE
 * After each refusal the world's message (demfem_world_last_error) is
 * non-empty and the same as the thread's (demfem_last_error), and a valid
 * call on the same world succeeds: a building one (a curve) in the building
 * phase, a step while running.
 *
 * Where the header leaves the code open, a check accepts two codes and says
 * so: a value out of its range (a negative radius, a zero normal) is
 * INVALID_ARGUMENT or INVALID_INPUT ("the model is invalid (definition
 * values)"), and a 0 id where one is required (0 means "none") is
 * INVALID_ARGUMENT or STALE_ID.
 */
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

static void check_usable_(const char* file, int line) {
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
static void refused_(demfem_status got, demfem_status a, demfem_status b, int any, const char* text,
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
static const char* small_deck =
    "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-3\n*MAT_ELASTIC\n1,2500,1e7,0.3\n*PART\np\n1,0,1\n"
    "*NODE\n1,0,0,0.01\n*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,0.001\n*END\n";

static demfem_status noop_callback(void* user, demfem_id surface, double time, double dt, int64_t count,
                                   const double* forces, double* positions, double* velocities) {
  (void)user, (void)surface, (void)time, (void)dt, (void)count, (void)forces, (void)positions,
      (void)velocities;
  return OK;
}

/* Valid definitions of everything (the refusals change one field). */
static demfem_material_def valid_material(void) {
  demfem_material_def d;
  demfem_material_def_default(&d);
  d.density = 2500.0;
  d.youngs = 1.0e7;
  d.poisson = 0.3;
  return d;
}
static demfem_control_def valid_control(void) {
  demfem_control_def d;
  demfem_control_def_default(&d);
  d.end_time = 1.0e-3;
  d.dtinit = 1.0e-5;
  d.gravity[2] = -9.81;
  return d;
}
static demfem_wall_def valid_wall(void) {
  demfem_wall_def d;
  demfem_wall_def_default(&d);
  d.normal[2] = 1.0;
  return d;
}
static demfem_fe_part_def valid_fe_part(void) {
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
static demfem_host_surface_def valid_host(demfem_id spheres) {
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

static demfem_domain_def valid_domain(void) {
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
static demfem_fe_motion_def valid_motion(void) {
  demfem_fe_motion_def d;
  demfem_fe_motion_def_default(&d);
  d.node_id = 501;
  d.dof = 3;
  d.vad = DEMFEM_MOTION_VELOCITY;
  d.scale = 0.0;
  return d;
}

/* 1. The _init functions ------------------------------------------------- */

/* For each def: size 8 writes the size only (a caller whose struct is that
 * old), sizeof works, bigger than the library's (a newer header), smaller
 * than the size field, negative and NULL are refused. The struct sits in a
 * bigger buffer so that a library that wrote past it would be caught, not
 * crash. */
#define CHECK_DEF_INIT(type, init)                                                              \
  do {                                                                                          \
    struct {                                                                                    \
      type def;                                                                                 \
      unsigned char after[64];                                                                  \
    } buf;                                                                                      \
    const unsigned char* bytes = (const unsigned char*)&buf;                                    \
    size_t k, untouched = 0;                                                                    \
    memset(&buf, 0xab, sizeof buf);                                                             \
    CHECK_STATUS(init(&buf.def, 8), OK);                                                        \
    CHECK_EQ_I64(buf.def.size, 8);                                                              \
    for (k = 8; k < sizeof buf; ++k) untouched += bytes[k] == 0xab;                             \
    CHECK_EQ_I64(untouched, sizeof buf - 8);                                                    \
    memset(&buf, 0xab, sizeof buf);                                                             \
    CHECK_STATUS(init(&buf.def, (int64_t)sizeof buf.def), OK);                                  \
    CHECK_EQ_I64(buf.def.size, sizeof buf.def);                                                 \
    for (k = sizeof buf.def, untouched = 0; k < sizeof buf; ++k) untouched += bytes[k] == 0xab; \
    CHECK_EQ_I64(untouched, sizeof buf - sizeof buf.def);                                       \
    memset(&buf, 0xab, sizeof buf);                                                             \
    REFUSED(init(&buf.def, (int64_t)sizeof buf.def + 8), IA);                                   \
    for (k = sizeof buf.def, untouched = 0; k < sizeof buf; ++k) untouched += bytes[k] == 0xab; \
    CHECK_EQ_I64(untouched, sizeof buf - sizeof buf.def);                                       \
    REFUSED(init(&buf.def, 4), IA);                                                             \
    REFUSED(init(&buf.def, 0), IA);                                                             \
    REFUSED(init(&buf.def, -8), IA);                                                            \
    REFUSED(init(NULL, (int64_t)sizeof buf.def), IA);                                           \
  } while (0)

static void def_inits(void) {
  g_world = NULL;
  CHECK_DEF_INIT(demfem_world_def, demfem_world_def_init);
  CHECK_DEF_INIT(demfem_material_def, demfem_material_def_init);
  CHECK_DEF_INIT(demfem_part_def, demfem_part_def_init);
  CHECK_DEF_INIT(demfem_contact_def, demfem_contact_def_init);
  CHECK_DEF_INIT(demfem_control_def, demfem_control_def_init);
  CHECK_DEF_INIT(demfem_wall_def, demfem_wall_def_init);
  CHECK_DEF_INIT(demfem_fe_part_def, demfem_fe_part_def_init);
  CHECK_DEF_INIT(demfem_coupling_def, demfem_coupling_def_init);
  CHECK_DEF_INIT(demfem_host_surface_def, demfem_host_surface_def_init);
  CHECK_DEF_INIT(demfem_domain_def, demfem_domain_def_init);
  CHECK_DEF_INIT(demfem_fe_motion_def, demfem_fe_motion_def_init);

  /* The defaults the header documents. */
  {
    demfem_world_def w;
    demfem_contact_def c;
    demfem_control_def t;
    demfem_fe_part_def f;
    demfem_coupling_def k;
    demfem_host_surface_def h;
    demfem_fe_motion_def m;
    CHECK_STATUS(demfem_world_def_default(&w), OK);
    CHECK_EQ_I64(w.surface_broad_phase, DEMFEM_BROAD_PHASE_TREE);
    CHECK_STATUS(demfem_contact_def_default(&c), OK);
    CHECK_EQ_I64(c.normal_law, DEMFEM_NORMAL_LINEAR);
    CHECK(c.normk == 0.01);
    CHECK_NEAR(c.sheark, 2.0 / 7.0, 1e-15);
    CHECK(c.cor == 1.0);
    CHECK_STATUS(demfem_control_def_default(&t), OK);
    CHECK(t.tssfac == 0.9);
    CHECK(t.dtinit == 0.0);
    CHECK(t.gravity[0] == 0.0 && t.gravity[1] == 0.0 && t.gravity[2] == 0.0);
    CHECK_STATUS(demfem_fe_part_def_default(&f), OK);
    CHECK_EQ_I64(f.nip, 2);
    CHECK_STATUS(demfem_coupling_def_default(&k), OK);
    CHECK(k.sfp == 1.0 && k.sft == 1.0);
    CHECK_EQ_I64(k.bsort, 100);
    CHECK(k.spheres == 0 && k.surface == 0);
    CHECK_STATUS(demfem_host_surface_def_default(&h), OK);
    CHECK(h.sfp == 1.0 && h.sft == 1.0);
    CHECK_EQ_I64(h.bsort, 100);
    CHECK(h.thickness == 0.0);
    CHECK(h.youngs > 1e11 && h.youngs < 3e11); /* "default steel" */
    CHECK(h.positions == NULL && h.connectivity == NULL);
    CHECK_STATUS(demfem_fe_motion_def_default(&m), OK);
    CHECK(m.scale == 1.0);
    CHECK(m.curve == 0 && m.part == 0 && m.node_id == 0);
  }
}

/* 2. Every function with a NULL world ------------------------------------ */

static void null_world(void) {
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_contact_def contact;
  demfem_control_def control = valid_control();
  demfem_wall_def wall = valid_wall();
  demfem_fe_part_def fe = valid_fe_part();
  demfem_coupling_def coupling;
  demfem_host_surface_def host = valid_host(0);
  demfem_domain_def domain = valid_domain();
  demfem_fe_motion_def motion = valid_motion();
  demfem_stats stats;
  demfem_view view;
  demfem_id id = 0;
  double t, buf[12];
  int64_t n, ibuf[4];
  char dir[1024];

  g_world = NULL;
  check_tmp_path(dir, sizeof dir, "invalid_args_null_world");
  demfem_part_def_default(&part);
  part.material = 1;
  demfem_contact_def_default(&contact);
  demfem_coupling_def_default(&coupling);
  coupling.surface = 1;
  memset(&stats, 0, sizeof stats);
  stats.size = (int64_t)sizeof stats;

  REFUSED(demfem_world_load_deck(NULL, DEMFEM_SOURCE_DIR "/examples/box_fill/box_fill.k"), IA);
  REFUSED(demfem_world_load_deck_text(NULL, small_deck, "x.k"), IA);
  REFUSED(demfem_material_add(NULL, &mat, &id), IA);
  REFUSED(demfem_part_find(NULL, 1, &id), IA);
  REFUSED(demfem_part_add(NULL, &part, &id), IA);
  REFUSED(demfem_particles_add(NULL, 1, 1, sphere_x, sphere_r, NULL, NULL), IA);
  REFUSED(demfem_contact_set(NULL, &contact), IA);
  REFUSED(demfem_control_set(NULL, &control), IA);
  REFUSED(demfem_body_load_add(NULL, 2, 0, 1.0), IA);
  REFUSED(demfem_domain_set(NULL, &domain), IA);
  REFUSED(demfem_wall_add(NULL, &wall, &id), IA);
  REFUSED(demfem_curve_add(NULL, 2, a2, o2, &id), IA);
  REFUSED(demfem_fe_part_add(NULL, &fe, &id), IA);
  REFUSED(demfem_fe_nodes_add(NULL, 4, fe_ids, fe_x, NULL), IA);
  REFUSED(demfem_fe_shells_add(NULL, 1, 1, fe_shell, NULL), IA);
  REFUSED(demfem_fe_spc_add(NULL, 4, fe_ids, 7), IA);
  REFUSED(demfem_fe_load_add(NULL, 501, 1, 0, 1.0), IA);
  REFUSED(demfem_fe_motion_add(NULL, &motion), IA);
  REFUSED(demfem_coupling_add(NULL, &coupling, &id), IA);
  REFUSED(demfem_host_surface_add(NULL, &host, &id), IA);
  REFUSED(demfem_world_initialize(NULL), IA);
  REFUSED(demfem_world_step(NULL, 1), IA);
  REFUSED(demfem_world_step_to(NULL, 1.0, NULL), IA);
  REFUSED(demfem_world_run(NULL, dir), IA);
  REFUSED(demfem_world_time(NULL, &t), IA);
  REFUSED(demfem_world_time_step(NULL, &t), IA);
  REFUSED(demfem_world_steps(NULL, &n), IA);
  REFUSED(demfem_world_stats(NULL, &stats), IA);
  REFUSED(demfem_host_surface_set_state(NULL, 1, 4, plate_x, NULL), IA);
  REFUSED(demfem_world_advance(NULL, 1.0e-5, &n), IA);
  REFUSED(demfem_host_surface_forces(NULL, 1, 4, buf, NULL), IA);
  REFUSED(demfem_world_set_host_callback(NULL, noop_callback, NULL), IA);
  REFUSED(demfem_particle_count(NULL, &n), IA);
  REFUSED(demfem_particles_get(NULL, DEMFEM_FIELD_POSITION, 0, 1, buf, 3), IA);
  REFUSED(demfem_particles_get_ids(NULL, 0, 1, ibuf), IA);
  REFUSED(demfem_particles_set(NULL, DEMFEM_FIELD_POSITION, 0, 1, sphere_x, 3), IA);
  REFUSED(demfem_particles_view(NULL, DEMFEM_FIELD_POSITION, &view), IA);
  REFUSED(demfem_fe_node_count(NULL, &n), IA);
  REFUSED(demfem_fe_nodes_get(NULL, DEMFEM_FIELD_POSITION, 0, 1, buf, 3), IA);
  REFUSED(demfem_fe_nodes_get_ids(NULL, 0, 1, ibuf), IA);
  REFUSED(demfem_fe_nodes_view(NULL, DEMFEM_FIELD_POSITION, &view), IA);
  REFUSED(demfem_output_open(NULL, dir), IA);
  REFUSED(demfem_output_write(NULL), IA);
  REFUSED(demfem_output_close(NULL), IA);

  /* World creation itself. */
  {
    demfem_world_def def;
    demfem_world* w = NULL;
    REFUSED(demfem_world_create(NULL, NULL), IA);
    demfem_world_def_default(&def);
    def.surface_broad_phase = 7;
    REFUSED(demfem_world_create(&def, &w), IA);
    CHECK(w == NULL);
    /* A caller built against a header as old as the size field alone. */
    def.size = 8;
    CHECK_STATUS(demfem_world_create(&def, &w), OK);
    CHECK_STATUS(demfem_world_destroy(w), OK);
    demfem_world_def_default(&def);
    def.surface_broad_phase = DEMFEM_BROAD_PHASE_GRID;
    w = NULL;
    CHECK_STATUS(demfem_world_create(&def, &w), OK);
    CHECK_STATUS(demfem_world_destroy(w), OK);
  }
}

/* 3. The building phase: bad definitions and stale ids ------------------- */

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

static void other_worlds(entities* e) {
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

static demfem_world* build_main(entities* e) {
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

static void building_refusals(demfem_world* w, const entities* e) {
  const double qnan = NAN;
  demfem_id id = 0;
  g_world = w;
  g_running = 0;

  /* All ids distinct and non-zero, and part_find gives the part back. */
  {
    const demfem_id all[] = {e->material, e->part, e->curve, e->wall, e->fe_part, e->coupling, e->host};
    size_t i, j;
    for (i = 0; i < sizeof all / sizeof all[0]; ++i) {
      CHECK(all[i] != 0);
      for (j = 0; j < i; ++j) CHECK(all[i] != all[j]);
    }
    CHECK_STATUS(demfem_part_find(w, 5, &id), OK);
    CHECK(id == e->part);
  }

  /* material_add */
  {
    demfem_material_def d = valid_material();
    BIGGER(demfem_material_def, valid_material());
    REFUSED(demfem_material_add(w, NULL, &id), IA);
    REFUSED(demfem_material_add(w, &d, NULL), IA);
    REFUSED(demfem_material_add(w, &big_demfem_material_def.def, &id), IA);
    d.density = qnan;
    REFUSED(demfem_material_add(w, &d, &id), IA);
    d = valid_material();
    d.youngs = qnan;
    REFUSED(demfem_material_add(w, &d, &id), IA);
    d = valid_material();
    d.density = -2500.0;
    REFUSED(demfem_material_add(w, &d, &id), IA);
    d = valid_material();
    d.poisson = 0.5;
    REFUSED(demfem_material_add(w, &d, &id), IA);
  }

  /* part_find */
  REFUSED(demfem_part_find(w, 5, NULL), IA);
  REFUSED_ANY(demfem_part_find(w, 77, &id)); /* no such PID */

  /* part_add */
  {
    demfem_part_def d;
    demfem_part_def_default(&d);
    d.material = e->material;
    {
      BIGGER(demfem_part_def, d);
      REFUSED(demfem_part_add(w, &big_demfem_part_def.def, &id), IA);
    }
    REFUSED(demfem_part_add(w, NULL, &id), IA);
    REFUSED(demfem_part_add(w, &d, NULL), IA);
    d.material = 0;
    REFUSED(demfem_part_add(w, &d, &id), IA);
    d.material = e->part; /* wrong kind */
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->curve;
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->other_material; /* another world's */
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->dead_material; /* a destroyed world's */
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->made_up;
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->material + 1000;
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->material;
    d.id = 5; /* the PID is taken */
    REFUSED(demfem_part_add(w, &d, &id), IA);
  }

  /* particles_add */
  {
    double x[3] = {0.0, 0.02, 0.01}, r[1] = {1.0e-3}, v[3] = {0.0, 0.0, 0.0};
    const int64_t taken[1] = {1}, negative[1] = {-3};
    REFUSED(demfem_particles_add(w, 0, 1, x, r, NULL, NULL), IA);
    REFUSED(demfem_particles_add(w, e->material, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->fe_part, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->host, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->other_part, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->dead_part, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->made_up, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->part, -1, x, r, NULL, NULL), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, NULL, r, NULL, NULL), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, x, NULL, NULL, NULL), IA);
    x[1] = qnan;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    x[1] = 0.02;
    r[0] = qnan;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    r[0] = -1.0e-3;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    r[0] = 0.0;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    r[0] = 1.0e-3;
    v[2] = qnan;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, v, NULL), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, taken), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, negative), IA);
  }

  /* contact_set */
  {
    demfem_contact_def d;
    demfem_contact_def_default(&d);
    {
      BIGGER(demfem_contact_def, d);
      REFUSED(demfem_contact_set(w, &big_demfem_contact_def.def), IA);
    }
    REFUSED(demfem_contact_set(w, NULL), IA);
    d.ndamp = qnan;
    REFUSED(demfem_contact_set(w, &d), IA);
    demfem_contact_def_default(&d);
    d.fric = qnan;
    REFUSED(demfem_contact_set(w, &d), IA);
    demfem_contact_def_default(&d);
    d.normal_law = 7;
    REFUSED(demfem_contact_set(w, &d), IA);
    demfem_contact_def_default(&d);
    d.capillary = 1;
    d.gamma = qnan;
    REFUSED(demfem_contact_set(w, &d), IA);
    /* An older caller's struct, up to the friction: the rest keep their defaults. */
    demfem_contact_def_default(&d);
    d.size = (int64_t)offsetof(demfem_contact_def, fricr);
    ACCEPTED(demfem_contact_set(w, &d));
  }

  /* control_set */
  {
    demfem_control_def d = valid_control();
    BIGGER(demfem_control_def, valid_control());
    REFUSED(demfem_control_set(w, &big_demfem_control_def.def), IA);
    REFUSED(demfem_control_set(w, NULL), IA);
    d.gravity[1] = qnan;
    REFUSED(demfem_control_set(w, &d), IA);
    d = valid_control();
    d.dtinit = qnan;
    REFUSED(demfem_control_set(w, &d), IA);
    d = valid_control();
    d.end_time = qnan;
    REFUSED(demfem_control_set(w, &d), IA);
    d = valid_control();
    d.dtinit = -1.0e-5;
    REFUSED(demfem_control_set(w, &d), IA);
  }

  /* body_load_add */
  REFUSED(demfem_body_load_add(w, 3, 0, 1.0), IA);
  REFUSED(demfem_body_load_add(w, -1, 0, 1.0), IA);
  REFUSED(demfem_body_load_add(w, 0, 0, qnan), IA);
  REFUSED(demfem_body_load_add(w, 0, e->material, 1.0), STALE); /* not a curve */
  REFUSED(demfem_body_load_add(w, 0, e->made_up, 1.0), STALE);
  ACCEPTED(demfem_body_load_add(w, 0, e->curve, 0.0));

  /* domain_set */
  {
    demfem_domain_def d = valid_domain();
    BIGGER(demfem_domain_def, valid_domain());
    REFUSED(demfem_domain_set(w, &big_demfem_domain_def.def), IA);
    REFUSED(demfem_domain_set(w, NULL), IA);
    d.lo[1] = qnan;
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    d.hi[2] = qnan;
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    d.hi[0] = d.lo[0]; /* an empty box */
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    d.periodic[1] = 2;
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    ACCEPTED(demfem_domain_set(w, &d));
  }

  /* wall_add */
  {
    demfem_wall_def d = valid_wall();
    BIGGER(demfem_wall_def, valid_wall());
    REFUSED(demfem_wall_add(w, &big_demfem_wall_def.def, &id), IA);
    REFUSED(demfem_wall_add(w, NULL, &id), IA);
    REFUSED(demfem_wall_add(w, &d, NULL), IA);
    d.point[0] = qnan;
    REFUSED(demfem_wall_add(w, &d, &id), IA);
    d = valid_wall();
    d.fric = qnan;
    REFUSED(demfem_wall_add(w, &d, &id), IA);
    d = valid_wall();
    d.normal[2] = 0.0;
    REFUSED(demfem_wall_add(w, &d, &id), IA);
    /* An older caller's struct without FRIC. */
    d = valid_wall();
    d.point[2] = -1.0;
    d.size = (int64_t)offsetof(demfem_wall_def, fric);
    ACCEPTED(demfem_wall_add(w, &d, &id));
  }

  /* curve_add */
  {
    double a[2] = {0.0, 1.0}, o[2] = {1.0, 1.0};
    REFUSED(demfem_curve_add(w, -1, a, o, &id), IA);
    REFUSED(demfem_curve_add(w, 0, a, o, &id), IA);
    REFUSED(demfem_curve_add(w, 2, NULL, o, &id), IA);
    REFUSED(demfem_curve_add(w, 2, a, NULL, &id), IA);
    REFUSED(demfem_curve_add(w, 2, a, o, NULL), IA);
    o[1] = qnan;
    REFUSED(demfem_curve_add(w, 2, a, o, &id), IA);
    o[1] = 1.0;
    a[1] = qnan;
    REFUSED(demfem_curve_add(w, 2, a, o, &id), IA);
    a[1] = 0.0; /* not strictly increasing */
    REFUSED(demfem_curve_add(w, 2, a, o, &id), IA);
  }

  /* fe_part_add */
  {
    demfem_fe_part_def d = valid_fe_part();
    BIGGER(demfem_fe_part_def, valid_fe_part());
    REFUSED(demfem_fe_part_add(w, &big_demfem_fe_part_def.def, &id), IA);
    REFUSED(demfem_fe_part_add(w, NULL, &id), IA);
    REFUSED(demfem_fe_part_add(w, &d, NULL), IA);
    d.thickness = qnan;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.density = qnan;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.youngs = qnan;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.thickness = -0.01;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.material = 3;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.formulation = 99;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
  }

  /* fe_nodes_add */
  {
    int64_t ids[1] = {601};
    double x[3] = {0.0, 0.0, -0.5}, v[3] = {0.0, 0.0, 0.0};
    REFUSED(demfem_fe_nodes_add(w, -1, ids, x, NULL), IA);
    REFUSED(demfem_fe_nodes_add(w, 1, NULL, x, NULL), IA);
    REFUSED(demfem_fe_nodes_add(w, 1, ids, NULL, NULL), IA);
    x[0] = qnan;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
    x[0] = 0.0;
    v[1] = qnan;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, v), IA);
    ids[0] = 501; /* taken */
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
    ids[0] = 0;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
    ids[0] = -7;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
  }

  /* fe_shells_add */
  REFUSED(demfem_fe_shells_add(w, 0, 1, fe_shell, NULL), IA);
  REFUSED(demfem_fe_shells_add(w, e->part, 1, fe_shell, NULL), STALE); /* a sphere part */
  REFUSED(demfem_fe_shells_add(w, e->material, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->host, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->made_up, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->other_part, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->fe_part, -1, fe_shell, NULL), IA);
  REFUSED(demfem_fe_shells_add(w, e->fe_part, 1, NULL, NULL), IA);

  /* fe_spc_add */
  REFUSED(demfem_fe_spc_add(w, -1, fe_ids, 7), IA);
  REFUSED(demfem_fe_spc_add(w, 4, NULL, 7), IA);
  REFUSED(demfem_fe_spc_add(w, 4, fe_ids, 64), IA);
  REFUSED(demfem_fe_spc_add(w, 4, fe_ids, -1), IA);

  /* fe_load_add (dof 1-3 forces, 5-7 moments) */
  REFUSED(demfem_fe_load_add(w, 502, 0, 0, 1.0), IA);
  REFUSED(demfem_fe_load_add(w, 502, 4, 0, 1.0), IA);
  REFUSED(demfem_fe_load_add(w, 502, 8, 0, 1.0), IA);
  REFUSED(demfem_fe_load_add(w, 502, 1, 0, qnan), IA);
  REFUSED(demfem_fe_load_add(w, 502, 1, e->part, 1.0), STALE); /* not a curve */
  REFUSED(demfem_fe_load_add(w, 502, 1, e->made_up, 1.0), STALE);
  ACCEPTED(demfem_fe_load_add(w, 502, 3, e->curve, 0.0));

  /* fe_motion_add */
  {
    demfem_fe_motion_def d = valid_motion();
    BIGGER(demfem_fe_motion_def, valid_motion());
    REFUSED(demfem_fe_motion_add(w, &big_demfem_fe_motion_def.def), IA);
    REFUSED(demfem_fe_motion_add(w, NULL), IA);
    d.dof = 4;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.vad = 3;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.scale = qnan;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.birth = qnan;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.curve = e->wall; /* not a curve */
    REFUSED(demfem_fe_motion_add(w, &d), STALE);
    d = valid_motion();
    d.node_id = 0;
    d.part = e->part; /* a sphere part is no rigid FE part */
    REFUSED(demfem_fe_motion_add(w, &d), STALE);
    d.part = e->made_up;
    REFUSED(demfem_fe_motion_add(w, &d), STALE);
  }

  /* coupling_add */
  {
    demfem_coupling_def d, valid;
    demfem_coupling_def_default(&valid);
    valid.spheres = e->part;
    valid.surface = e->fe_part;
    {
      BIGGER(demfem_coupling_def, valid);
      REFUSED(demfem_coupling_add(w, &big_demfem_coupling_def.def, &id), IA);
    }
    d = valid;
    REFUSED(demfem_coupling_add(w, NULL, &id), IA);
    REFUSED(demfem_coupling_add(w, &d, NULL), IA);
    d.surface = 0;
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
    d.surface = e->part; /* a sphere part is no surface */
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.surface = e->host;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.surface = e->material;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.surface = e->made_up;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.spheres = e->fe_part; /* an FE part is no sphere part */
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.spheres = e->other_part;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.belt_velocity[0] = e->material; /* not a curve */
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.belt_velocity[2] = e->made_up;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.damp = qnan;
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
    d = valid;
    d.frics = qnan;
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
    d = valid;
    d.damp = 2.0; /* outside [0, 1] */
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
  }

  /* host_surface_add */
  {
    demfem_host_surface_def d = valid_host(e->part);
    int64_t bad_quad[4] = {0, 1, 2, 4};
    double bad_x[12];
    {
      BIGGER(demfem_host_surface_def, valid_host(e->part));
      REFUSED(demfem_host_surface_add(w, &big_demfem_host_surface_def.def, &id), IA);
    }
    REFUSED(demfem_host_surface_add(w, NULL, &id), IA);
    REFUSED(demfem_host_surface_add(w, &d, NULL), IA);
    d.positions = NULL;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.connectivity = NULL;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.node_count = -1;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.element_count = -1;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.nodes_per_element = 5;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d.nodes_per_element = 2;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.connectivity = bad_quad; /* row 4 of 4 */
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    bad_quad[3] = -1;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    memcpy(bad_x, plate_x, sizeof bad_x);
    bad_x[5] = qnan;
    d.positions = bad_x;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.damp = qnan;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->material);
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
    d = valid_host(e->fe_part);
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
    d = valid_host(e->dead_part);
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
    d = valid_host(e->part);
    d.belt_velocity[1] = e->part; /* not a curve */
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
  }
}

/* 4. Calls that need a running world, made before initialize ------------- */

static void before_initialize(void) {
  demfem_world* w = NULL;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_control_def control = valid_control();
  demfem_host_surface_def host;
  demfem_id material, spheres, surface;
  demfem_view view;
  double buf[12];
  int64_t n, ibuf[2];
  char dir[1024];

  check_tmp_path(dir, sizeof dir, "invalid_args_before_initialize");
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_material_add(w, &mat, &material));
  demfem_part_def_default(&part);
  part.material = material;
  REQUIRE_OK(demfem_part_add(w, &part, &spheres));
  REQUIRE_OK(demfem_particles_add(w, spheres, 2, sphere_x, sphere_r, NULL, NULL));
  REQUIRE_OK(demfem_control_set(w, &control));
  host = valid_host(spheres);
  REQUIRE_OK(demfem_host_surface_add(w, &host, &surface));

  g_world = w;
  g_running = 0;
  REFUSED(demfem_world_step(w, 1), WP);
  REFUSED(demfem_world_step_to(w, 1.0e-4, NULL), WP);
  REFUSED(demfem_world_run(w, dir), WP);
  REFUSED(demfem_world_advance(w, 1.0e-5, &n), WP);
  REFUSED(demfem_host_surface_set_state(w, surface, 4, plate_x, NULL), WP);
  REFUSED(demfem_host_surface_forces(w, surface, 4, buf, NULL), WP);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 3), WP);
  REFUSED(demfem_particles_get_ids(w, 0, 1, ibuf), WP);
  REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 1, sphere_x, 3), WP);
  REFUSED(demfem_particles_view(w, DEMFEM_FIELD_POSITION, &view), WP);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 3), WP);
  REFUSED(demfem_fe_nodes_get_ids(w, 0, 1, ibuf), WP);
  REFUSED(demfem_fe_nodes_view(w, DEMFEM_FIELD_POSITION, &view), WP);
  REFUSED(demfem_output_open(w, dir), WP);
  REFUSED(demfem_output_write(w), WP);
  /* Still building, and it builds. */
  CHECK_STATUS(demfem_world_initialize(w), OK);
  g_running = 1;
  CHECK_STATUS(demfem_world_step(w, 2), OK);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w), OK);
}

/* 5. A failed initialize leaves the world building ----------------------- */

static void failed_initialize(void) {
  demfem_world* w = NULL;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_control_def control = valid_control();
  demfem_wall_def wall = valid_wall();
  demfem_id material, spheres, id;
  const double behind[3] = {0.0, 0.0, -0.01}; /* behind the floor z = 0 */

  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_material_add(w, &mat, &material));
  demfem_part_def_default(&part);
  part.material = material;
  REQUIRE_OK(demfem_part_add(w, &part, &spheres));
  REQUIRE_OK(demfem_particles_add(w, spheres, 1, behind, sphere_r, NULL, NULL));
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_wall_add(w, &wall, &id));
  g_world = w;
  g_running = 0; /* the check after it is a building call: it must work */
  REFUSED(demfem_world_initialize(w), II);
  REFUSED(demfem_world_step(w, 1), WP);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w), OK);
}

/* 6. The running phase: building calls, bad reads and writes -------------- */

static void running_refusals(demfem_world* w, const entities* e) {
  const double qnan = NAN;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_contact_def contact;
  demfem_control_def control = valid_control();
  demfem_wall_def wall = valid_wall();
  demfem_fe_part_def fe = valid_fe_part();
  demfem_coupling_def coupling;
  demfem_host_surface_def host = valid_host(e->part);
  demfem_domain_def domain = valid_domain();
  demfem_fe_motion_def motion = valid_motion();
  demfem_view view;
  demfem_id id;
  double buf[64], t;
  int64_t n = -1, ibuf[8], fe_count = -1;
  const int64_t new_fe[1] = {601};
  const double new_x[3] = {0.0, 0.03, 0.01};

  g_world = w;
  g_running = 1;

  /* Refused adds added nothing: the two spheres of the build. */
  CHECK_STATUS(demfem_particle_count(w, &n), OK);
  CHECK_EQ_I64(n, 2);
  CHECK_STATUS(demfem_fe_node_count(w, &fe_count), OK);
  CHECK(fe_count >= 4);

  /* Building calls. */
  demfem_part_def_default(&part);
  part.material = e->material;
  demfem_contact_def_default(&contact);
  demfem_coupling_def_default(&coupling);
  coupling.spheres = e->part;
  coupling.surface = e->fe_part;
  REFUSED(demfem_world_load_deck(w, DEMFEM_SOURCE_DIR "/examples/box_fill/box_fill.k"), WP);
  REFUSED(demfem_world_load_deck_text(w, small_deck, "x.k"), WP);
  REFUSED(demfem_material_add(w, &mat, &id), WP);
  REFUSED(demfem_part_add(w, &part, &id), WP);
  REFUSED(demfem_particles_add(w, e->part, 1, new_x, sphere_r, NULL, NULL), WP);
  REFUSED(demfem_contact_set(w, &contact), WP);
  REFUSED(demfem_control_set(w, &control), WP);
  REFUSED(demfem_body_load_add(w, 2, 0, 1.0), WP);
  REFUSED(demfem_domain_set(w, &domain), WP);
  REFUSED(demfem_wall_add(w, &wall, &id), WP);
  REFUSED(demfem_curve_add(w, 2, a2, o2, &id), WP);
  REFUSED(demfem_fe_part_add(w, &fe, &id), WP);
  REFUSED(demfem_fe_nodes_add(w, 1, new_fe, new_x, NULL), WP);
  REFUSED(demfem_fe_shells_add(w, e->fe_part, 1, fe_shell, NULL), WP);
  REFUSED(demfem_fe_spc_add(w, 4, fe_ids, 7), WP);
  REFUSED(demfem_fe_load_add(w, 502, 1, 0, 1.0), WP);
  REFUSED(demfem_fe_motion_add(w, &motion), WP);
  REFUSED(demfem_coupling_add(w, &coupling, &id), WP);
  REFUSED(demfem_host_surface_add(w, &host, &id), WP);
  REFUSED(demfem_world_initialize(w), WP);

  /* Stepping. */
  REFUSED(demfem_world_step(w, -1), IA);
  REFUSED(demfem_world_step_to(w, qnan, NULL), IA);
  REFUSED(demfem_world_run(w, NULL), IA);
  REFUSED(demfem_world_advance(w, 0.0, &n), IA);
  REFUSED(demfem_world_advance(w, -1.0e-5, &n), IA);
  REFUSED(demfem_world_advance(w, qnan, &n), IA);
  REFUSED(demfem_world_advance(w, INFINITY, &n), IA);

  /* Scalars. */
  REFUSED(demfem_world_time(w, NULL), IA);
  REFUSED(demfem_world_time_step(w, NULL), IA);
  REFUSED(demfem_world_steps(w, NULL), IA);
  REFUSED(demfem_particle_count(w, NULL), IA);
  REFUSED(demfem_fe_node_count(w, NULL), IA);
  {
    demfem_stats stats;
    memset(&stats, 0, sizeof stats);
    REFUSED(demfem_world_stats(w, NULL), IA);
    stats.size = 0;
    REFUSED(demfem_world_stats(w, &stats), IA);
    stats.size = 4;
    REFUSED(demfem_world_stats(w, &stats), IA);
    /* An older caller's struct, up to the time: only that is written. */
    {
      const unsigned char* bytes = (const unsigned char*)&stats;
      size_t k, untouched = 0;
      memset(&stats, 0xab, sizeof stats);
      stats.size = (int64_t)offsetof(demfem_stats, steps);
      CHECK_STATUS(demfem_world_stats(w, &stats), OK);
      CHECK_STATUS(demfem_world_time(w, &t), OK);
      CHECK(stats.time == t);
      for (k = offsetof(demfem_stats, steps); k < sizeof stats; ++k) untouched += bytes[k] == 0xab;
      CHECK_EQ_I64(untouched, sizeof stats - offsetof(demfem_stats, steps));
    }
  }

  /* The host surface. */
  {
    double x[12], v[12];
    memcpy(x, plate_x, sizeof x);
    memset(v, 0, sizeof v);
    REFUSED(demfem_host_surface_set_state(w, 0, 4, x, v), IA);
    REFUSED(demfem_host_surface_set_state(w, e->fe_part, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->part, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->coupling, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->made_up, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->host, 3, x, v), IA);
    REFUSED(demfem_host_surface_set_state(w, e->host, -1, x, v), IA);
    REFUSED(demfem_host_surface_set_state(w, e->host, 4, NULL, v), IA);
    x[4] = qnan;
    REFUSED(demfem_host_surface_set_state(w, e->host, 4, x, v), IA);
    x[4] = plate_x[4];
    v[7] = qnan;
    REFUSED(demfem_host_surface_set_state(w, e->host, 4, x, v), IA);
    v[7] = 0.0;
    ACCEPTED(demfem_host_surface_set_state(w, e->host, 4, x, NULL));
    REFUSED(demfem_host_surface_forces(w, 0, 4, buf, NULL), IA);
    REFUSED(demfem_host_surface_forces(w, e->fe_part, 4, buf, NULL), STALE);
    REFUSED(demfem_host_surface_forces(w, e->made_up, 4, buf, NULL), STALE);
    REFUSED(demfem_host_surface_forces(w, e->host, 5, buf, NULL), IA);
    REFUSED(demfem_host_surface_forces(w, e->host, 4, NULL, buf), IA);
    ACCEPTED(demfem_host_surface_forces(w, e->host, 4, buf, buf + 12));
  }

  /* Sphere arrays (2 spheres). */
  REFUSED(demfem_particles_get(w, 99, 0, 2, buf, 3), IA);
  REFUSED(demfem_particles_get(w, -1, 0, 2, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_ID, 0, 2, buf, 1), IA); /* through get_ids */
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, -1, 1, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, -1, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 1, 2, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 3, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, NULL, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, buf, 2), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_RADIUS, 0, 2, buf, 0), IA);
  ACCEPTED(demfem_particles_get(w, DEMFEM_FIELD_RADIUS, 0, 2, buf, 1));
  REFUSED(demfem_particles_get_ids(w, 0, 2, NULL), IA);
  REFUSED(demfem_particles_get_ids(w, -1, 1, ibuf), IA);
  REFUSED(demfem_particles_get_ids(w, 0, 3, ibuf), IA);
  {
    double x[6];
    ACCEPTED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3));
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_RADIUS, 0, 2, buf, 1), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_MASS, 0, 2, buf, 1), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_FORCE, 0, 2, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_ID, 0, 2, buf, 1), IA);
    REFUSED(demfem_particles_set(w, 99, 0, 2, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 1, 2, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, -1, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 2, NULL, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 2, x, 2), IA);
    x[4] = qnan;
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3), IA);
    /* A refused set wrote nothing: no NaN came in. */
    ACCEPTED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3));
    CHECK(isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]) && isfinite(x[3]) && isfinite(x[4]) &&
          isfinite(x[5]));
  }
  REFUSED(demfem_particles_view(w, DEMFEM_FIELD_POSITION, NULL), IA);
  REFUSED(demfem_particles_view(w, 99, &view), IA);
  REFUSED(demfem_particles_view(w, DEMFEM_FIELD_MASS, &view), IA); /* by copy only */

  /* FE node arrays. */
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_RADIUS, 0, 1, buf, 1), IA);           /* spheres only */
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_ANGULAR_VELOCITY, 0, 1, buf, 3), IA); /* spheres only */
  REFUSED(demfem_fe_nodes_get(w, 99, 0, 1, buf, 3), IA);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, NULL, 3), IA);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 2), IA);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, -1, 1, buf, 3), IA);
  if (fe_count >= 0 && fe_count < 20)
    REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, fe_count + 1, buf, 3), IA);
  ACCEPTED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 3));
  REFUSED(demfem_fe_nodes_get_ids(w, 0, 1, NULL), IA);
  REFUSED(demfem_fe_nodes_get_ids(w, -1, 1, ibuf), IA);
  if (fe_count >= 0 && fe_count < 8) REFUSED(demfem_fe_nodes_get_ids(w, 0, fe_count + 1, ibuf), IA);
  /* FE nodes keep the order they were defined in: 501..504 first, and
   * they are fixed (SPC on every dof), so exactly where they started. */
  if (fe_count >= 4) {
    int64_t k;
    ACCEPTED(demfem_fe_nodes_get_ids(w, 0, 4, ibuf));
    ACCEPTED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 4, buf, 3));
    for (k = 0; k < 4; ++k) CHECK_EQ_I64(ibuf[k], fe_ids[k]);
    for (k = 0; k < 12; ++k) CHECK(buf[k] == fe_x[k]);
  }
  REFUSED(demfem_fe_nodes_view(w, DEMFEM_FIELD_RADIUS, &view), IA);
  REFUSED(demfem_fe_nodes_view(w, DEMFEM_FIELD_POSITION, NULL), IA);

  /* Output. */
  REFUSED(demfem_output_open(w, NULL), IA);
  REFUSED_ANY(demfem_output_write(w)); /* nothing is open */

  /* Callbacks: a NULL one is a removal, accepted. */
  ACCEPTED(demfem_world_set_host_callback(w, NULL, NULL));
}

int main(void) {
  entities e, e2;
  demfem_world *w, *w2;
  double t0 = -1.0, t1 = -1.0;
  int64_t steps = -1;

  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  def_inits();
  null_world();
  memset(&e, 0, sizeof e);
  w = build_main(&e);
  other_worlds(&e);
  building_refusals(w, &e);
  before_initialize();
  failed_initialize();

  /* The world of the building refusals survived all of them: nothing
   * refused was half added, so it initializes and runs. */
  g_world = w;
  g_running = 0;
  CHECK_STATUS(demfem_world_initialize(w), OK);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w), OK);

  /* The running refusals on a fresh copy of the model, so that a building
   * refusal wrongly accepted above cannot spoil them. */
  memset(&e2, 0, sizeof e2);
  w2 = build_main(&e2);
  REQUIRE_OK(demfem_world_initialize(w2));
  CHECK_STATUS(demfem_world_time(w2, &t0), OK);
  running_refusals(w2, &e2);
  CHECK_STATUS(demfem_world_step(w2, 10), OK);
  CHECK_STATUS(demfem_world_time(w2, &t1), OK);
  CHECK(t1 > t0);
  CHECK_STATUS(demfem_world_steps(w2, &steps), OK);
  CHECK(steps >= 10);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w2), OK);
  CHECK_STATUS(demfem_world_destroy(e.other_world), OK);
  return check_summary();
}
