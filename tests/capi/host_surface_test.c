/*
 * host_surface_test.c - a surface whose motion the host owns.
 *
 * A 2x2 plate of quads (9 nodes) under one sphere resting on it with gravity.
 * At rest the spheres push the plate down with their weight, so the forces
 * demfem hands back sum to -m g along z. Both forms of the coupling are
 * exercised: the push cycle (set_state, advance, forces) with its sub-step
 * count, and the callback form with its call count, its failure path and the
 * lock during the callback.
 */
#include "check.h"

#define PI 3.14159265358979323846
#define RHO 2500.0
#define RADIUS 1.0e-3
#define GRAVITY 9.81
#define DT 1.0e-5
#define NODES 9

static const double sphere_mass = 4.0 / 3.0 * PI * RADIUS * RADIUS * RADIUS * RHO;

/* The plate's nodes: a 3x3 grid of pitch 1 cm centred on the z axis at
 * height z; quads counter-clockwise seen from +z. */
static void plate(double z, double* x, int64_t* quads) {
  int i, j;
  for (j = 0; j < 3; ++j)
    for (i = 0; i < 3; ++i) {
      double* p = x + 3 * (3 * j + i);
      p[0] = -0.01 + 0.01 * i;
      p[1] = -0.01 + 0.01 * j;
      p[2] = z;
    }
  for (j = 0; j < 2; ++j)
    for (i = 0; i < 2; ++i) {
      int64_t* q = quads + 4 * (2 * j + i);
      const int64_t n0 = 3 * j + i;
      q[0] = n0;
      q[1] = n0 + 1;
      q[2] = n0 + 4;
      q[3] = n0 + 3;
    }
}

/* One sphere at rest touching a plate at z = 0 (inside one quad, off its
 * edges), gravity -z, fixed step DT, `surfaces` plates (the second one far
 * below, touched by nothing) coupled with damping 0.5, ENDTIM end_time.
 * Initialized. */
static demfem_world* make_world(int surfaces, demfem_id* surface_ids, demfem_id* part_id, double end_time) {
  demfem_world* w = NULL;
  demfem_control_def control;
  demfem_id spheres;
  const double x0[3] = {0.003, 0.002, RADIUS}, r[1] = {RADIUS};
  int s;

  REQUIRE_OK(demfem_world_create(NULL, &w));
  spheres = check_sphere_part(w, RHO, 1.0e7, 0.3, NULL);
  REQUIRE_OK(demfem_particles_add(w, spheres, 1, x0, r, NULL, NULL));
  if (part_id) *part_id = spheres;
  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = end_time;
  control.dtinit = DT;
  control.gravity[2] = -GRAVITY;
  REQUIRE_OK(demfem_control_set(w, &control));

  for (s = 0; s < surfaces; ++s) {
    double x[3 * NODES];
    int64_t quads[16];
    demfem_host_surface_def def;
    plate(s == 0 ? 0.0 : -1.0, x, quads);
    REQUIRE_OK(demfem_host_surface_def_default(&def));
    def.spheres = spheres;
    def.node_count = NODES;
    def.positions = x;
    def.element_count = 4;
    def.nodes_per_element = 4;
    def.connectivity = quads;
    def.damp = 0.5;
    REQUIRE_OK(demfem_host_surface_add(w, &def, &surface_ids[s]));
    /* The arrays are copied: scribbling over them now changes nothing. */
    memset(x, 0xff, sizeof x);
    memset(quads, 0xff, sizeof quads);
  }
  REQUIRE_OK(demfem_world_initialize(w));
  return w;
}

static double sum_z(const double* f) {
  double s = 0.0;
  int k;
  for (k = 0; k < NODES; ++k) s += f[3 * k + 2];
  return s;
}

/* The push cycle: sub-step counts, the time, and the settled forces. ------ */
static void push_cycle(void) {
  demfem_id surface;
  demfem_world* w = make_world(1, &surface, NULL, 1.0);
  double x[3 * NODES], v[3 * NODES], f[3 * NODES], m[3 * NODES];
  int64_t quads[16], substeps = -1, steps = -1;
  double dt = 0.0, t = -1.0, t0, H, sphere_x[3], sphere_f[3], z_before;
  demfem_stats stats;
  int k, cycle;

  plate(0.0, x, quads);
  memset(v, 0, sizeof v);
  CHECK_STATUS(demfem_world_time_step(w, &dt), DEMFEM_STATUS_OK);
  CHECK_NEAR(dt, DT, 1e-14);
  /* Before any step, the forces of t = 0: the sphere only touches (no
   * overlap), so none. */
  CHECK_STATUS(demfem_host_surface_forces(w, surface, NODES, f, NULL), DEMFEM_STATUS_OK);
  CHECK(fabs(sum_z(f)) <= 1e-12 * sphere_mass * GRAVITY);

  /* H = 5.5 dt: ceil(5.5) = 6 sub-steps of H / 6, ending at t = H. */
  H = 5.5 * dt;
  CHECK_STATUS(demfem_host_surface_set_state(w, surface, NODES, x, v), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_advance(w, H, &substeps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(substeps, 6);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(t, H, 1e-12);
  CHECK_STATUS(demfem_world_steps(w, &steps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(steps, 6);
  CHECK_STATUS(demfem_host_surface_forces(w, surface, NODES, f, NULL), DEMFEM_STATUS_OK);

  /* A whole multiple of the step takes exactly that many (no rounding up),
   * and velocities may be left out (the secant). */
  t0 = t;
  H = 3.0 * dt;
  CHECK_STATUS(demfem_host_surface_set_state(w, surface, NODES, x, NULL), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_advance(w, H, &substeps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(substeps, 3);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(t - t0, H, 1e-12);

  /* Plain steps use the stable step again after an advance. */
  CHECK_STATUS(demfem_world_time_step(w, &t0), DEMFEM_STATUS_OK);
  CHECK(t0 == dt);
  CHECK_STATUS(demfem_world_time(w, &t0), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_step(w, 2), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(t - t0, 2.0 * dt, 1e-12);

  /* Settle: 0.03 s of host steps of 10 dt with the plate held still. */
  H = 10.0 * dt;
  for (cycle = 0; cycle < 300; ++cycle) {
    REQUIRE_OK(demfem_host_surface_set_state(w, surface, NODES, x, v));
    REQUIRE_OK(demfem_world_advance(w, H, &substeps));
    REQUIRE_OK(demfem_host_surface_forces(w, surface, NODES, f, NULL));
  }
  CHECK_EQ_I64(substeps, 10);
  /* The surface carries the sphere's weight, pushed down (-z). */
  CHECK_NEAR(sum_z(f), -sphere_mass * GRAVITY, 1e-3);
  {
    double fx = 0.0, fy = 0.0;
    for (k = 0; k < NODES; ++k) {
      fx += f[3 * k];
      fy += f[3 * k + 1];
    }
    CHECK(fabs(fx) <= 1e-6 * sphere_mass * GRAVITY);
    CHECK(fabs(fy) <= 1e-6 * sphere_mass * GRAVITY);
  }
  /* Only the quad under the sphere is loaded: the nodes of the far corner
   * (row 0, column 0) get nothing. */
  CHECK(f[2] == 0.0);
  /* Equal and opposite: the sphere's contact force holds it up. */
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_FORCE, 0, 1, sphere_f, 3), DEMFEM_STATUS_OK);
  CHECK_NEAR(sphere_f[2], sphere_mass * GRAVITY, 1e-3);
  /* The moments are optional; asking for them still gives the same forces. */
  {
    double f2[3 * NODES];
    CHECK_STATUS(demfem_host_surface_forces(w, surface, NODES, f2, m), DEMFEM_STATUS_OK);
    CHECK(memcmp(f, f2, sizeof f) == 0);
    for (k = 0; k < 3 * NODES; ++k) CHECK(isfinite(m[k]));
  }
  memset(&stats, 0, sizeof stats);
  stats.size = (int64_t)sizeof stats;
  CHECK_STATUS(demfem_world_stats(w, &stats), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(stats.surface_contacts, 1);
  CHECK_EQ_I64(stats.wall_contacts, 0);
  /* After a plain step the forces are that step's: the same weight. */
  CHECK_STATUS(demfem_world_step(w, 1), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_host_surface_forces(w, surface, NODES, f, NULL), DEMFEM_STATUS_OK);
  CHECK_NEAR(sum_z(f), -sphere_mass * GRAVITY, 1e-3);

  /* The host moves its plate: up by 1 mm over T = 0.03 s along
   * z = L (1 - cos(pi t / T)) / 2 (its deceleration, L pi^2 / (2 T^2), stays
   * below g, so the sphere never leaves it), then holds it for 0.03 s; the
   * sphere rides up and settles 1 mm higher, under the same load. */
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 1, sphere_x, 3), DEMFEM_STATUS_OK);
  z_before = sphere_x[2];
  {
    const double lift = 1.0e-3, duration = 0.03;
    const int lift_cycles = (int)(duration / H + 0.5);
    for (cycle = 0; cycle < 2 * lift_cycles; ++cycle) {
      const double s = cycle < lift_cycles ? (double)(cycle + 1) / (double)lift_cycles : 1.0;
      const double z = 0.5 * lift * (1.0 - cos(PI * s));
      const double speed = cycle < lift_cycles ? 0.5 * lift * PI / duration * sin(PI * s) : 0.0;
      for (k = 0; k < NODES; ++k) {
        x[3 * k + 2] = z;
        v[3 * k + 2] = speed;
      }
      REQUIRE_OK(demfem_host_surface_set_state(w, surface, NODES, x, v));
      REQUIRE_OK(demfem_world_advance(w, H, &substeps));
    }
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 1, sphere_x, 3), DEMFEM_STATUS_OK);
    CHECK_NEAR(sphere_x[2] - z_before, lift, 1e-3);
    CHECK_STATUS(demfem_host_surface_forces(w, surface, NODES, f, NULL), DEMFEM_STATUS_OK);
    CHECK_NEAR(sum_z(f), -sphere_mass * GRAVITY, 1e-3);
  }
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

/* The callback form. ------------------------------------------------------ */

typedef struct probe {
  demfem_world* world;
  demfem_id surface[2];
  demfem_id part; /* of the sphere */
  double x0[2][3 * NODES];
  int64_t calls[2];
  int64_t bad_calls;      /* an unknown surface, a wrong count, a time or dt not the world's */
  char bad_why[256];      /* what the first bad call was */
  demfem_id fail_surface; /* return a failure for this surface (0: never) */
  demfem_id nan_surface;  /* write a NaN position for this surface (0: never) */
  int probe_lock;         /* try the non-reading calls once, from inside */
  demfem_status locked[10];
  int locked_count;
  demfem_status reading[3];
  double last_forces[2][3 * NODES];
  double last_time[2];
} probe;

/* Counts a bad call and keeps the first one's description. */
static void bad_call(probe* p, const char* what, double a, double b) {
  if (p->bad_calls++ == 0) snprintf(p->bad_why, sizeof p->bad_why, "%s (%.17g, %.17g)", what, a, b);
}

static demfem_status callback(void* user, demfem_id surface, double time, double dt, int64_t count,
                              const double* forces, double* positions, double* velocities) {
  probe* p = (probe*)user;
  int s, k;
  double world_t = -1.0, world_dt = -1.0;
  if (surface == p->surface[0]) {
    s = 0;
  } else if (surface == p->surface[1]) {
    s = 1;
  } else {
    bad_call(p, "an unknown surface", (double)surface, 0.0);
    return DEMFEM_STATUS_INTERNAL_ERROR;
  }
  ++p->calls[s];
  /* Reading calls are allowed during the callback: the time it is given is
   * the world's (the step has not started) and so is the step. */
  if (demfem_world_time(p->world, &world_t) != DEMFEM_STATUS_OK || world_t != time)
    bad_call(p, "time is not the world's", time, world_t);
  if (demfem_world_time_step(p->world, &world_dt) != DEMFEM_STATUS_OK || world_dt != dt)
    bad_call(p, "dt is not the world's", dt, world_dt);
  if (count != NODES || forces == NULL || positions == NULL || velocities == NULL) {
    bad_call(p, "a wrong count or a NULL array", (double)count, 0.0);
    return DEMFEM_STATUS_INTERNAL_ERROR;
  }
  if (p->last_time[s] >= 0.0 && !(time > p->last_time[s]))
    bad_call(p, "a second call in one step", time, p->last_time[s]); /* once per step */
  p->last_time[s] = time;
  memcpy(p->last_forces[s], forces, sizeof p->last_forces[s]);
  /* The buffers arrive holding the nodes' current state: where the
   * callback has always put them, at rest. */
  for (k = 0; k < 3 * NODES; ++k)
    if (positions[k] != p->x0[s][k] || velocities[k] != 0.0) {
      bad_call(p, "the buffers do not hold the current state", positions[k], velocities[k]);
      break;
    }

  if (p->probe_lock) {
    /* Everything that changes the world is refused while it is locked. */
    demfem_material_def mat;
    demfem_id id;
    int64_t n = 0;
    const double one[3] = {0.0, 0.0, 0.5}, r[1] = {RADIUS};
    double buf[3];
    demfem_stats stats;
    p->probe_lock = 0;
    demfem_material_def_default(&mat);
    mat.density = RHO;
    mat.youngs = 1.0e7;
    mat.poisson = 0.3;
    p->locked[p->locked_count++] = demfem_world_step(p->world, 1);
    p->locked[p->locked_count++] = demfem_world_step_to(p->world, time + 10.0 * dt, NULL);
    p->locked[p->locked_count++] = demfem_world_advance(p->world, dt, &n);
    p->locked[p->locked_count++] = demfem_host_surface_set_state(p->world, surface, NODES, p->x0[s], NULL);
    p->locked[p->locked_count++] = demfem_particles_set(p->world, DEMFEM_FIELD_POSITION, 0, 1, one, 3);
    p->locked[p->locked_count++] = demfem_material_add(p->world, &mat, &id);
    p->locked[p->locked_count++] = demfem_particles_add(p->world, p->part, 1, one, r, NULL, NULL);
    p->locked[p->locked_count++] = demfem_world_set_host_callback(p->world, callback, user);
    p->locked[p->locked_count++] = demfem_world_initialize(p->world);
    p->reading[0] = demfem_particle_count(p->world, &n);
    p->reading[1] = demfem_particles_get(p->world, DEMFEM_FIELD_POSITION, 0, 1, buf, 3);
    memset(&stats, 0, sizeof stats);
    stats.size = (int64_t)sizeof stats;
    p->reading[2] = demfem_world_stats(p->world, &stats);
  }
  /* The plates stay where they started. */
  for (k = 0; k < 3 * NODES; ++k) {
    positions[k] = p->x0[s][k];
    velocities[k] = 0.0;
  }
  if (surface == p->nan_surface) positions[4] = NAN;
  return surface == p->fail_surface ? DEMFEM_STATUS_INVALID_INPUT : DEMFEM_STATUS_OK;
}

static void callback_form(void) {
  probe p;
  int64_t quads[16], steps_before, steps_after, k, s;
  double t, t_before, t_after;
  char number[32];
  memset(&p, 0, sizeof p);
  p.world = make_world(2, p.surface, &p.part, 1.0);
  plate(0.0, p.x0[0], quads);
  plate(-1.0, p.x0[1], quads);
  p.last_time[0] = p.last_time[1] = -1.0;
  CHECK(p.surface[0] != 0 && p.surface[1] != 0 && p.surface[0] != p.surface[1]);

  CHECK_STATUS(demfem_world_set_host_callback(p.world, callback, &p), DEMFEM_STATUS_OK);
  /* Once per step per surface, by every stepping call. */
  CHECK_STATUS(demfem_world_step(p.world, 10), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(p.calls[0], 10);
  CHECK_EQ_I64(p.calls[1], 10);
  CHECK_STATUS(demfem_world_time(p.world, &t), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_step_to(p.world, t + 5.0 * DT, NULL), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(p.calls[0], 15);
  CHECK_EQ_I64(p.calls[1], 15);
  if (!CHECK_EQ_I64(p.bad_calls, 0)) fprintf(stderr, "    first: %s\n", p.bad_why);
  /* The last call was made at the start of the last step. */
  CHECK_STATUS(demfem_world_time(p.world, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(p.last_time[0], t - DT, 1e-9);

  /* The lock: from inside, changing calls give LOCKED, reading calls work,
   * and the step that made the callback goes on. */
  p.probe_lock = 1;
  CHECK_STATUS(demfem_world_steps(p.world, &steps_before), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_step(p.world, 1), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_steps(p.world, &steps_after), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(steps_after, steps_before + 1);
  CHECK_EQ_I64(p.locked_count, 9);
  for (k = 0; k < p.locked_count; ++k) {
    if (!CHECK_STATUS(p.locked[k], DEMFEM_STATUS_LOCKED))
      fprintf(stderr,
              "    (call %d of the locked probe: step, step_to, advance, set_state, particles_set,"
              " material_add, particles_add, set_host_callback, initialize)\n",
              (int)k);
  }
  for (k = 0; k < 3; ++k) CHECK_STATUS(p.reading[k], DEMFEM_STATUS_OK);
  if (!CHECK_EQ_I64(p.bad_calls, 0)) fprintf(stderr, "    first: %s\n", p.bad_why);

  /* A failing callback, for either surface, stops the step before it
   * starts: the world stays at t. */
  for (s = 0; s < 2; ++s) {
    p.fail_surface = p.surface[s];
    /* A step retried after a failure is made again at the same time. */
    p.last_time[0] = p.last_time[1] = -1.0;
    CHECK_STATUS(demfem_world_time(p.world, &t_before), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_world_steps(p.world, &steps_before), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_world_step(p.world, 5), DEMFEM_STATUS_CALLBACK_FAILED);
    /* The message names the surface by its number (1: the first added). */
    snprintf(number, sizeof number, "surface %d", (int)s + 1);
    if (!CHECK(strstr(demfem_world_last_error(p.world), number) != NULL))
      fprintf(stderr, "    message: \"%s\" (wanted \"%s\")\n", demfem_world_last_error(p.world), number);
    CHECK_STATUS(demfem_world_time(p.world, &t_after), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_world_steps(p.world, &steps_after), DEMFEM_STATUS_OK);
    CHECK(t_after == t_before);
    CHECK_EQ_I64(steps_after, steps_before);
    p.last_time[0] = p.last_time[1] = -1.0;
    CHECK_STATUS(demfem_world_step_to(p.world, t_before + 3.0 * DT, NULL), DEMFEM_STATUS_CALLBACK_FAILED);
    CHECK_STATUS(demfem_world_time(p.world, &t_after), DEMFEM_STATUS_OK);
    CHECK(t_after == t_before);
  }
  /* A non-finite position written by the callback stops the step too, as
   * an invalid argument. */
  p.fail_surface = 0;
  p.nan_surface = p.surface[0];
  p.last_time[0] = p.last_time[1] = -1.0;
  CHECK_STATUS(demfem_world_time(p.world, &t_before), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_step(p.world, 2), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_world_time(p.world, &t_after), DEMFEM_STATUS_OK);
  CHECK(t_after == t_before);
  if (!CHECK(strstr(demfem_world_last_error(p.world), "surface 1") != NULL))
    fprintf(stderr, "    message: \"%s\"\n", demfem_world_last_error(p.world));
  p.nan_surface = 0;

  /* And the world goes on once the host recovers. */
  p.fail_surface = 0;
  p.last_time[0] = p.last_time[1] = -1.0;
  CHECK_STATUS(demfem_world_step(p.world, 1), DEMFEM_STATUS_OK);

  /* Settled through the callback, the forces it is handed carry the weight:
   * all of it on the plate under the sphere, none on the far one. */
  CHECK_STATUS(demfem_world_step(p.world, 3000), DEMFEM_STATUS_OK);
  if (!CHECK_NEAR(sum_z(p.last_forces[0]), -sphere_mass * GRAVITY, 1e-3)) {
    double x[3] = {0.0, 0.0, 0.0};
    demfem_stats stats;
    memset(&stats, 0, sizeof stats);
    stats.size = (int64_t)sizeof stats;
    demfem_particles_get(p.world, DEMFEM_FIELD_POSITION, 0, 1, x, 3);
    demfem_world_stats(p.world, &stats);
    fprintf(stderr, "    the sphere is at z = %.9g (radius %g), surface contacts %lld\n", x[2], RADIUS,
            (long long)stats.surface_contacts);
  }
  for (k = 0; k < 3 * NODES; ++k) CHECK(p.last_forces[1][k] == 0.0);
  if (!CHECK_EQ_I64(p.bad_calls, 0)) fprintf(stderr, "    first: %s\n", p.bad_why);

  /* Removing the callback: no more calls. */
  {
    const int64_t calls = p.calls[0];
    CHECK_STATUS(demfem_world_set_host_callback(p.world, NULL, NULL), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_world_step(p.world, 3), DEMFEM_STATUS_OK);
    CHECK_EQ_I64(p.calls[0], calls);
  }
  CHECK_STATUS(demfem_world_destroy(p.world), DEMFEM_STATUS_OK);
}

/* demfem_world_run steps through the callback too: once per step to ENDTIM. */
static void callback_in_run(void) {
  probe p;
  int64_t quads[16], steps = -1;
  char dir[1024];
  memset(&p, 0, sizeof p);
  p.world = make_world(2, p.surface, &p.part, 20 * DT);
  plate(0.0, p.x0[0], quads);
  plate(-1.0, p.x0[1], quads);
  p.last_time[0] = p.last_time[1] = -1.0;
  CHECK_STATUS(demfem_world_set_host_callback(p.world, callback, &p), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_run(p.world, check_tmp_path(dir, sizeof dir, "host_surface_run")),
               DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_steps(p.world, &steps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(steps, 20);
  CHECK_EQ_I64(p.calls[0], 20);
  CHECK_EQ_I64(p.calls[1], 20);
  if (!CHECK_EQ_I64(p.bad_calls, 0)) fprintf(stderr, "    first: %s\n", p.bad_why);
  CHECK_STATUS(demfem_world_destroy(p.world), DEMFEM_STATUS_OK);
}

int main(void) {
  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  push_cycle();
  callback_form();
  callback_in_run();
  return check_summary();
}
