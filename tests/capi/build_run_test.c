/*
 * build_run_test.c - a model built by calls, stepped, and read back.
 *
 * Spheres falling freely from rest under gravity: the leapfrog scheme is exact
 * for a constant acceleration (x_n = x_0 + g (n dt)^2 / 2 algebraically), so
 * positions and velocities are compared with the closed form to round-off.
 * A sphere resting on a wall with damping settles until the wall carries its
 * weight. Views are checked against copies.
 */
#include "check.h"

#define PI 3.14159265358979323846
#define RHO 2500.0
#define YOUNGS 1.0e7
#define POISSON 0.3
#define RADIUS 1.0e-3
#define GRAVITY 9.81
#define DT 1.0e-5

/* Ids of what a world holds, to check they are distinct. */
typedef struct model_ids {
  demfem_id material, part, wall, curve;
} model_ids;

/* A world of `count` spheres of radius RADIUS at rest at `x` [3 count] with
 * node ids `ids` (NULL: the library's), a floor at z = 0, gravity -z, a
 * fixed step DT, linear contact with normal damping `ndamp`. Initialized. */
static demfem_world* make_world(int64_t count, const double* x, const int64_t* ids, double ndamp,
                                model_ids* out) {
  demfem_world* w = NULL;
  demfem_contact_def contact;
  demfem_control_def control;
  demfem_wall_def wall;
  double radii[16];
  const double abscissa[2] = {0.0, 1.0}, ordinate[2] = {1.0, 1.0};
  int64_t k;
  model_ids m;

  REQUIRE_OK(count <= 16 ? DEMFEM_STATUS_OK : DEMFEM_STATUS_INVALID_ARGUMENT);
  for (k = 0; k < count; ++k) radii[k] = RADIUS;

  REQUIRE_OK(demfem_world_create(NULL, &w));
  m.part = check_sphere_part(w, RHO, YOUNGS, POISSON, &m.material);
  REQUIRE_OK(demfem_particles_add(w, m.part, count, x, radii, NULL, ids));

  REQUIRE_OK(demfem_contact_def_default(&contact));
  contact.normal_law = DEMFEM_NORMAL_LINEAR;
  contact.ndamp = ndamp;
  REQUIRE_OK(demfem_contact_set(w, &contact));

  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = 1.0;
  control.dtinit = DT;
  control.gravity[0] = 0.0;
  control.gravity[1] = 0.0;
  control.gravity[2] = -GRAVITY;
  REQUIRE_OK(demfem_control_set(w, &control));

  REQUIRE_OK(demfem_wall_def_default(&wall));
  wall.point[0] = wall.point[1] = wall.point[2] = 0.0;
  wall.normal[0] = 0.0;
  wall.normal[1] = 0.0;
  wall.normal[2] = 2.0; /* need not be unit */
  REQUIRE_OK(demfem_wall_add(w, &wall, &m.wall));
  /* A curve nothing uses: adding one is part of building by calls. */
  REQUIRE_OK(demfem_curve_add(w, 2, abscissa, ordinate, &m.curve));

  REQUIRE_OK(demfem_world_initialize(w));
  if (out) *out = m;
  return w;
}

/* Row of node id `id` in a copy of the ids, or -1. */
static int64_t row_of(const int64_t* ids, int64_t n, int64_t id) {
  int64_t k;
  for (k = 0; k < n; ++k)
    if (ids[k] == id) return k;
  return -1;
}

/* Checks every sphere of a free fall that started at rest at z0 (by id) at
 * time t0: z = z0 - g s^2 / 2, v = -g s with s = t - t0; x and y unmoved. */
static void check_free_fall(demfem_world* w, int64_t n, const int64_t* ids0, const double* x0, double t0) {
  int64_t ids[16];
  double x[48], v[48], t, s;
  int64_t k;
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  s = t - t0;
  CHECK_STATUS(demfem_particles_get_ids(w, 0, n, ids), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, n, x, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_VELOCITY, 0, n, v, 3), DEMFEM_STATUS_OK);
  for (k = 0; k < n; ++k) {
    const int64_t j = row_of(ids0, n, ids[k]);
    if (!CHECK(j >= 0)) continue;
    CHECK(x[3 * k] == x0[3 * j]);
    CHECK(x[3 * k + 1] == x0[3 * j + 1]);
    CHECK_NEAR(x[3 * k + 2], x0[3 * j + 2] - 0.5 * GRAVITY * s * s, 1e-9);
    CHECK(v[3 * k] == 0.0);
    CHECK(v[3 * k + 1] == 0.0);
    CHECK_NEAR(v[3 * k + 2], -GRAVITY * s, 1e-9);
  }
}

static void free_fall(void) {
  /* Three spheres far apart (1 cm >> 2 r), 5 cm and more above the floor:
   * after 0.05 s they have fallen 12 mm, nowhere near it. */
  const double x0[9] = {0.0, 0.0, 0.05, 0.01, 0.0, 0.06, 0.0, 0.01, 0.07};
  const int64_t ids0[3] = {101, 102, 103};
  const int64_t n = 3;
  model_ids m;
  demfem_world* w = make_world(n, x0, ids0, 0.0, &m);
  double dt = 0.0, t = -1.0;
  int64_t steps = -1, taken = -1, count = -1, k;
  demfem_stats stats;

  /* Entities are distinct, non-zero ids. */
  CHECK(m.material != 0 && m.part != 0 && m.wall != 0 && m.curve != 0);
  CHECK(m.material != m.part && m.material != m.wall && m.material != m.curve);
  CHECK(m.part != m.wall && m.part != m.curve && m.wall != m.curve);

  /* The state at initialization: t = 0, the fixed step. */
  CHECK_STATUS(demfem_world_time_step(w, &dt), DEMFEM_STATUS_OK);
  CHECK_NEAR(dt, DT, 1e-14);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK(t == 0.0);
  CHECK_STATUS(demfem_world_steps(w, &steps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(steps, 0);
  CHECK_STATUS(demfem_particle_count(w, &count), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(count, n);
  check_free_fall(w, n, ids0, x0, 0.0);

  /* Mass 4/3 pi r^3 RO and the radius, as documented. */
  {
    double mass[3], radius[3];
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_MASS, 0, n, mass, 1), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_RADIUS, 0, n, radius, 1), DEMFEM_STATUS_OK);
    for (k = 0; k < n; ++k) {
      CHECK_NEAR(mass[k], 4.0 / 3.0 * PI * RADIUS * RADIUS * RADIUS * RHO, 1e-12);
      CHECK(radius[k] == RADIUS);
    }
  }

  /* 2000 steps, then to 0.03 s by time: the step count follows from dt. */
  CHECK_STATUS(demfem_world_step(w, 2000), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_steps(w, &steps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(steps, 2000);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(t, 2000 * DT, 1e-12);
  check_free_fall(w, n, ids0, x0, 0.0);

  CHECK_STATUS(demfem_world_step_to(w, 0.03, &taken), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(taken, 1000);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(t, 0.03, 1e-12);
  CHECK_STATUS(demfem_world_step_to(w, 0.035, NULL), DEMFEM_STATUS_OK); /* steps_taken may be NULL */
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(t, 0.035, 1e-12);
  check_free_fall(w, n, ids0, x0, 0.0);

  /* Stats agree with the other readers and with the closed form. */
  memset(&stats, 0, sizeof stats);
  stats.size = (int64_t)sizeof stats;
  CHECK_STATUS(demfem_world_stats(w, &stats), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_steps(w, &steps), DEMFEM_STATUS_OK);
  CHECK(stats.size == (int64_t)sizeof stats);
  CHECK(stats.time == t);
  CHECK_EQ_I64(stats.steps, steps);
  CHECK_EQ_I64(stats.steps, 3500);
  CHECK_EQ_I64(stats.particles, n);
  CHECK_EQ_I64(stats.contacts, 0);
  CHECK_EQ_I64(stats.wall_contacts, 0);
  CHECK_EQ_I64(stats.surface_contacts, 0);
  CHECK_EQ_I64(stats.removed, 0);
  {
    const double mass = 4.0 / 3.0 * PI * RADIUS * RADIUS * RADIUS * RHO;
    const double v = GRAVITY * t;
    CHECK_NEAR(stats.kinetic_energy, n * 0.5 * mass * v * v, 1e-9);
  }
  CHECK(stats.rotational_energy == 0.0);
  CHECK(stats.elastic_energy == 0.0);
  /* Free fall: the weight's work is the kinetic energy, nothing is lost. */
  CHECK_NEAR(stats.total_energy, stats.kinetic_energy, 1e-15);
  CHECK_NEAR(stats.external_work, stats.kinetic_energy, 1e-9);
  CHECK(fabs(stats.dissipated_energy) <= 1e-9 * stats.kinetic_energy);

  /* Views ------------------------------------------------------------------ */
  {
    demfem_view pos, pos_again, idv, vel;
    double copy[9];
    int64_t ids[3];
    const char* base;
    CHECK_STATUS(demfem_particles_view(w, DEMFEM_FIELD_POSITION, &pos), DEMFEM_STATUS_OK);
    CHECK(pos.data != NULL);
    CHECK_EQ_I64(pos.count, n);
    CHECK_EQ_I64(pos.components, 3);
    CHECK_EQ_I64(pos.type, DEMFEM_TYPE_DOUBLE);
    CHECK(pos.stride_bytes >= 3 * (int64_t)sizeof(double));
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, n, copy, 3), DEMFEM_STATUS_OK);
    base = (const char*)pos.data;
    for (k = 0; k < n && pos.data; ++k) {
      int c;
      for (c = 0; c < 3; ++c) {
        double value;
        memcpy(&value, base + k * pos.stride_bytes + c * (int64_t)sizeof(double), sizeof value);
        CHECK(value == copy[3 * k + c]);
      }
    }
    /* Reading calls leave the view where it was. */
    memset(&stats, 0, sizeof stats);
    stats.size = (int64_t)sizeof stats;
    CHECK_STATUS(demfem_world_stats(w, &stats), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_particles_get_ids(w, 0, n, ids), DEMFEM_STATUS_OK);

    CHECK_STATUS(demfem_particles_view(w, DEMFEM_FIELD_ID, &idv), DEMFEM_STATUS_OK);
    CHECK(idv.data != NULL);
    CHECK_EQ_I64(idv.count, n);
    CHECK_EQ_I64(idv.components, 1);
    CHECK_EQ_I64(idv.type, DEMFEM_TYPE_INT64);
    CHECK(idv.stride_bytes >= (int64_t)sizeof(int64_t));
    for (k = 0; k < n && idv.data; ++k) {
      int64_t value;
      memcpy(&value, (const char*)idv.data + k * idv.stride_bytes, sizeof value);
      CHECK_EQ_I64(value, ids[k]);
    }

    CHECK_STATUS(demfem_particles_view(w, DEMFEM_FIELD_POSITION, &pos_again), DEMFEM_STATUS_OK);
    CHECK(pos_again.data == pos.data);
    CHECK_EQ_I64(pos_again.stride_bytes, pos.stride_bytes);

    /* The velocity view is the leapfrog half-step one, v(t - dt/2) =
     * -g (t - dt/2); the copy is v(t) (checked above). */
    CHECK_STATUS(demfem_particles_view(w, DEMFEM_FIELD_VELOCITY, &vel), DEMFEM_STATUS_OK);
    CHECK_EQ_I64(vel.components, 3);
    CHECK_EQ_I64(vel.type, DEMFEM_TYPE_DOUBLE);
    for (k = 0; k < n && vel.data; ++k) {
      double vz;
      memcpy(&vz, (const char*)vel.data + k * vel.stride_bytes + 2 * (int64_t)sizeof(double), sizeof vz);
      CHECK_NEAR(vz, -GRAVITY * (t - 0.5 * DT), 1e-9);
    }
  }

  /* Copies with a stride wider than the field, and of a sub-range. */
  {
    double full[9], wide[12], part[6];
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, n, full, 3), DEMFEM_STATUS_OK);
    for (k = 0; k < 12; ++k) wide[k] = -12345.0;
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, n, wide, 4), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 1, 2, part, 3), DEMFEM_STATUS_OK);
    for (k = 0; k < n; ++k) {
      int c;
      for (c = 0; c < 3; ++c) CHECK(wide[4 * k + c] == full[3 * k + c]);
      CHECK(wide[4 * k + 3] == -12345.0); /* the padding is not written */
    }
    for (k = 0; k < 6; ++k) CHECK(part[k] == full[3 + k]);
  }

  /* Writing state between steps: put every sphere back at rest at a new
   * height; the fall starts over from there. */
  {
    int64_t ids[3];
    double x[9], v[9], t_set;
    CHECK_STATUS(demfem_particles_get_ids(w, 0, n, ids), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, n, x, 3), DEMFEM_STATUS_OK);
    for (k = 0; k < n; ++k) {
      x[3 * k + 2] = 0.04 + 0.001 * (double)k;
      v[3 * k] = v[3 * k + 1] = v[3 * k + 2] = 0.0;
    }
    CHECK_STATUS(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, n, x, 3), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_particles_set(w, DEMFEM_FIELD_VELOCITY, 0, n, v, 3), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_world_time(w, &t_set), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_world_step(w, 500), DEMFEM_STATUS_OK);
    /* x[] is in the local order of ids[] at the time of the set. */
    check_free_fall(w, n, ids, x, t_set);
  }
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

/* One sphere on the floor with damping: at rest, the wall's contact force
 * (DEMFEM_FIELD_FORCE, the contact force without gravity) carries m g, with
 * the documented linear wall stiffness Kn = k r NORMK, k = E / (3 (1 - 2 PR)). */
static void resting_on_wall(void) {
  const double x0[3] = {0.002, -0.001, RADIUS}; /* touching, at rest */
  demfem_world* w = make_world(1, x0, NULL, 0.5, NULL);
  double mass, f[3], x[3], v[3];
  const double k_bulk = YOUNGS / (3.0 * (1.0 - 2.0 * POISSON));
  const double kn = k_bulk * RADIUS * 0.01; /* NORMK's default 0.01 */
  demfem_stats stats;
  int64_t ids[1];

  /* 0.03 s: the damped oscillation (zeta 0.5, omega = sqrt(Kn / m) ~ 2800/s)
   * has decayed by e^-40. */
  CHECK_STATUS(demfem_world_step(w, 3000), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_MASS, 0, 1, &mass, 1), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_FORCE, 0, 1, f, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 1, x, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_VELOCITY, 0, 1, v, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get_ids(w, 0, 1, ids), DEMFEM_STATUS_OK);
  CHECK(ids[0] > 0); /* the library chose a node id */
  CHECK_NEAR(mass, 4.0 / 3.0 * PI * RADIUS * RADIUS * RADIUS * RHO, 1e-12);
  CHECK_NEAR(f[2], mass * GRAVITY, 1e-3);
  CHECK(fabs(f[0]) <= 1e-9 * mass * GRAVITY);
  CHECK(fabs(f[1]) <= 1e-9 * mass * GRAVITY);
  CHECK_NEAR(RADIUS - x[2], mass * GRAVITY / kn, 2e-3);
  CHECK(fabs(v[2]) < 1e-6);
  CHECK(x[0] == x0[0] && x[1] == x0[1]);

  memset(&stats, 0, sizeof stats);
  stats.size = (int64_t)sizeof stats;
  CHECK_STATUS(demfem_world_stats(w, &stats), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(stats.particles, 1);
  CHECK_EQ_I64(stats.steps, 3000);
  CHECK_NEAR(stats.time, 3000 * DT, 1e-12);
  CHECK_EQ_I64(stats.contacts, 0);
  CHECK_EQ_I64(stats.wall_contacts, 1);
  /* The spring holds 1/2 Kn delta^2 = (m g)^2 / (2 Kn). */
  CHECK_NEAR(stats.elastic_energy, mass * GRAVITY * mass * GRAVITY / (2.0 * kn), 5e-3);
  CHECK(stats.kinetic_energy < 1e-6 * stats.elastic_energy);
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

/* A sphere with no gravity but body loads by calls: a = scale * curve along
 * +axis (the header: "added to the gravity", itself the acceleration
 * vector), constant, so the leapfrog is exact again. */
static void body_loads(void) {
  demfem_world* w = NULL;
  demfem_control_def control;
  demfem_id spheres, curve;
  const double x0[3] = {0.01, -0.02, 0.03}, r[1] = {RADIUS};
  const double a[2] = {0.0, 1.0}, o[2] = {2.0, 2.0}; /* constant 2 */
  const double ax = 1.5 * 2.0, ay = -0.5 * 1.0, az = -GRAVITY;
  double x[3], v[3], t;

  REQUIRE_OK(demfem_world_create(NULL, &w));
  spheres = check_sphere_part(w, RHO, YOUNGS, POISSON, NULL);
  REQUIRE_OK(demfem_particles_add(w, spheres, 1, x0, r, NULL, NULL));
  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = 1.0;
  control.dtinit = DT;
  control.gravity[2] = -GRAVITY;
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_curve_add(w, 2, a, o, &curve));
  CHECK_STATUS(demfem_body_load_add(w, 0, curve, 1.5), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_body_load_add(w, 1, 0, -0.5), DEMFEM_STATUS_OK); /* curve 0: constant 1 */
  REQUIRE_OK(demfem_world_initialize(w));
  CHECK_STATUS(demfem_world_step(w, 1000), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 1, x, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_VELOCITY, 0, 1, v, 3), DEMFEM_STATUS_OK);
  CHECK_NEAR(x[0] - x0[0], 0.5 * ax * t * t, 1e-9);
  CHECK_NEAR(x[1] - x0[1], 0.5 * ay * t * t, 1e-9);
  CHECK_NEAR(x[2] - x0[2], 0.5 * az * t * t, 1e-9);
  CHECK_NEAR(v[0], ax * t, 1e-9);
  CHECK_NEAR(v[1], ay * t, 1e-9);
  CHECK_NEAR(v[2], az * t, 1e-9);
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

/* A box by calls: a sphere leaving a closed side is removed and counted; one
 * crossing a periodic side comes back on the other. */
static void domain(void) {
  int periodic;
  for (periodic = 0; periodic < 2; ++periodic) {
    demfem_world* w = NULL;
    demfem_control_def control;
    demfem_domain_def box;
    demfem_id spheres;
    const double x0[6] = {0.005, 0.0, 0.0, -0.005, 0.0, 0.0}, r[2] = {RADIUS, RADIUS};
    const double v0[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0}; /* the first moves at 1 m/s along +x */
    const int64_t ids[2] = {7, 8};
    demfem_stats stats;
    int64_t count = -1, got[2];
    int k;

    REQUIRE_OK(demfem_world_create(NULL, &w));
    spheres = check_sphere_part(w, RHO, YOUNGS, POISSON, NULL);
    /* The second sits at rest at x = -0.005: the first, wrapped to
     * -0.009 at the end when periodic, stays 4 mm (2 mm of gap) from it. */
    REQUIRE_OK(demfem_particles_add(w, spheres, 2, x0, r, v0, ids));
    REQUIRE_OK(demfem_control_def_default(&control));
    control.end_time = 1.0;
    control.dtinit = DT; /* no gravity */
    REQUIRE_OK(demfem_control_set(w, &control));
    REQUIRE_OK(demfem_domain_def_default(&box));
    for (k = 0; k < 3; ++k) {
      box.lo[k] = -0.01;
      box.hi[k] = 0.01;
    }
    box.periodic[0] = periodic;
    CHECK_STATUS(demfem_domain_set(w, &box), DEMFEM_STATUS_OK);
    REQUIRE_OK(demfem_world_initialize(w));
    /* 0.006 s: the mover is at x = 0.011 unwrapped, past hi = 0.01. */
    CHECK_STATUS(demfem_world_step(w, 600), DEMFEM_STATUS_OK);
    memset(&stats, 0, sizeof stats);
    stats.size = (int64_t)sizeof stats;
    CHECK_STATUS(demfem_world_stats(w, &stats), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_particle_count(w, &count), DEMFEM_STATUS_OK);
    if (!periodic) {
      CHECK_EQ_I64(stats.removed, 1);
      CHECK_EQ_I64(count, 1);
      CHECK_EQ_I64(stats.particles, 1);
      CHECK_STATUS(demfem_particles_get_ids(w, 0, 1, got), DEMFEM_STATUS_OK);
      CHECK_EQ_I64(got[0], 8); /* the one at rest stays */
    } else {
      double x[6];
      CHECK_EQ_I64(stats.removed, 0);
      CHECK_EQ_I64(count, 2);
      CHECK_STATUS(demfem_particles_get_ids(w, 0, 2, got), DEMFEM_STATUS_OK);
      CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3), DEMFEM_STATUS_OK);
      for (k = 0; k < 2; ++k)
        if (got[k] == 7) {
          /* 0.005 + 0.006 = 0.011 is -0.009 in a box of 0.02; a position
           * not yet wrapped back is the same point. */
          const double xm = x[3 * k];
          CHECK(fabs(xm - (-0.009)) < 1e-12 || fabs(xm - 0.011) < 1e-12);
        }
    }
    CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
  }
}

/* FE structures by calls: two free elastic plates (no gravity), one pulled
 * by point loads F/4 on each node (a rigid translation: a = F / (rho A t)),
 * the other moved by a prescribed velocity on its nodes. */
static void fe_by_calls(void) {
  demfem_world* w = NULL;
  demfem_control_def control;
  demfem_fe_part_def fe;
  demfem_id spheres, plate_a, plate_b;
  const double far[3] = {0.0, 0.0, 1.0}, r[1] = {RADIUS};
  const double rho = 1000.0, side = 0.1, thick = 0.01, load = 0.1, speed = 0.1;
  const double mass = rho * side * side * thick; /* of each plate */
  const int64_t ids[8] = {11, 12, 13, 14, 21, 22, 23, 24};
  const int64_t shell_a[4] = {11, 12, 13, 14}, shell_b[4] = {21, 22, 23, 24};
  double x0[24], x[24], v[24], f[24], m[8], t;
  int64_t count = -1, got[8];
  int k;

  for (k = 0; k < 8; ++k) {
    const int corner = k % 4;
    x0[3 * k] = corner == 1 || corner == 2 ? side : 0.0;
    x0[3 * k + 1] = corner >= 2 ? side : 0.0;
    x0[3 * k + 2] = k < 4 ? 0.0 : 0.5;
  }
  REQUIRE_OK(demfem_world_create(NULL, &w));
  /* One sphere far off: the DEM side of the world. */
  spheres = check_sphere_part(w, RHO, YOUNGS, POISSON, NULL);
  REQUIRE_OK(demfem_particles_add(w, spheres, 1, far, r, NULL, NULL));
  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = 1.0;
  control.dtinit = DT;
  REQUIRE_OK(demfem_control_set(w, &control));

  REQUIRE_OK(demfem_fe_part_def_default(&fe));
  fe.material = DEMFEM_FE_ELASTIC;
  fe.formulation = DEMFEM_SHELL_BELYTSCHKO_TSAY;
  fe.density = rho;
  fe.youngs = 1.0e7;
  fe.poisson = 0.3;
  fe.thickness = thick;
  CHECK_STATUS(demfem_fe_part_add(w, &fe, &plate_a), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_fe_part_add(w, &fe, &plate_b), DEMFEM_STATUS_OK);
  CHECK(plate_a != 0 && plate_b != 0 && plate_a != plate_b);
  CHECK_STATUS(demfem_fe_nodes_add(w, 8, ids, x0, NULL), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_fe_shells_add(w, plate_a, 1, shell_a, NULL), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_fe_shells_add(w, plate_b, 1, shell_b, NULL), DEMFEM_STATUS_OK);
  for (k = 0; k < 4; ++k) {
    demfem_fe_motion_def motion;
    CHECK_STATUS(demfem_fe_load_add(w, shell_a[k], 1, 0, load / 4.0), DEMFEM_STATUS_OK); /* x force */
    REQUIRE_OK(demfem_fe_motion_def_default(&motion));
    motion.node_id = shell_b[k];
    motion.dof = 3; /* z */
    motion.vad = DEMFEM_MOTION_VELOCITY;
    motion.scale = speed; /* curve 0: constant 1 */
    CHECK_STATUS(demfem_fe_motion_add(w, &motion), DEMFEM_STATUS_OK);
  }
  REQUIRE_OK(demfem_world_initialize(w));
  CHECK_STATUS(demfem_fe_node_count(w, &count), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(count, 8);
  /* FE nodes keep the order they were defined in. */
  CHECK_STATUS(demfem_fe_nodes_get_ids(w, 0, 8, got), DEMFEM_STATUS_OK);
  for (k = 0; k < 8; ++k) CHECK_EQ_I64(got[k], ids[k]);
  /* Lumped masses: a quarter of each square plate per node. */
  CHECK_STATUS(demfem_fe_nodes_get(w, DEMFEM_FIELD_MASS, 0, 8, m, 1), DEMFEM_STATUS_OK);
  for (k = 0; k < 8; ++k) CHECK_NEAR(m[k], mass / 4.0, 1e-12);

  CHECK_STATUS(demfem_world_step(w, 1000), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_time(w, &t), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 8, x, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_fe_nodes_get(w, DEMFEM_FIELD_VELOCITY, 0, 8, v, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_fe_nodes_get(w, DEMFEM_FIELD_FORCE, 0, 8, f, 3), DEMFEM_STATUS_OK);
  for (k = 0; k < 4; ++k) {
    const double a = load / mass;
    CHECK_NEAR(x[3 * k] - x0[3 * k], 0.5 * a * t * t, 1e-9);
    CHECK(fabs(x[3 * k + 1] - x0[3 * k + 1]) < 1e-12);
    CHECK(fabs(x[3 * k + 2] - x0[3 * k + 2]) < 1e-12);
    CHECK_NEAR(v[3 * k], a * t, 1e-9);
    CHECK_NEAR(f[3 * k], load / 4.0, 1e-12); /* the external force */
  }
  for (k = 4; k < 8; ++k) {
    CHECK_NEAR(x[3 * k + 2] - x0[3 * k + 2], speed * t, 1e-9);
    CHECK(fabs(x[3 * k] - x0[3 * k]) < 1e-12);
    CHECK(fabs(x[3 * k + 1] - x0[3 * k + 1]) < 1e-12);
    CHECK_NEAR(v[3 * k + 2], speed, 1e-9);
  }
  /* The view holds the same positions. */
  {
    demfem_view view;
    CHECK_STATUS(demfem_fe_nodes_view(w, DEMFEM_FIELD_POSITION, &view), DEMFEM_STATUS_OK);
    CHECK_EQ_I64(view.count, 8);
    CHECK_EQ_I64(view.components, 3);
    CHECK_EQ_I64(view.type, DEMFEM_TYPE_DOUBLE);
    for (k = 0; k < 8 && view.data; ++k) {
      double row[3];
      memcpy(row, (const char*)view.data + k * view.stride_bytes, sizeof row);
      CHECK(row[0] == x[3 * k] && row[1] == x[3 * k + 1] && row[2] == x[3 * k + 2]);
    }
  }
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

int main(void) {
  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  free_fall();
  resting_on_wall();
  body_loads();
  domain();
  fe_by_calls();
  return check_summary();
}
