/*
 * determinism_test.c - the same calls give the same bits.
 *
 * Two worlds built by identical calls (288 spheres poured into a box of five
 * walls, with friction so that rotations and tangential histories take part)
 * and stepped the same number of steps must hold bit-identical state, in the
 * same local order: a host that reruns a case gets the same answer. A third
 * world whose spheres start one ulp apart must differ, which shows that the
 * comparison can see a difference at all.
 */
#include "check.h"

#define NX 6
#define NY 6
#define NZ 8
#define N (NX * NY * NZ)
#define RADIUS 1.0e-3
#define PITCH 2.4e-3
#define STEPS 1500

/* A small linear congruential generator: the same sequence on every
 * platform, unlike rand(). */
static double next_uniform(uint64_t* state) {
  *state = *state * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(*state >> 11) * (1.0 / 9007199254740992.0); /* [0, 1) */
}

static demfem_world* make_world(int perturb) {
  demfem_world* w = NULL;
  demfem_contact_def contact;
  demfem_control_def control;
  demfem_id spheres, wall;
  static double x[3 * N], v[3 * N], r[N];
  uint64_t state = 12345;
  const double half = 0.5 * NX * PITCH + 0.5e-3; /* the side walls' half width */
  int i, j, k, n = 0;

  for (k = 0; k < NZ; ++k)
    for (j = 0; j < NY; ++j)
      for (i = 0; i < NX; ++i, ++n) {
        /* A jittered lattice with random velocities of up to 0.1 m/s: the
         * spheres collide with each other and with the walls at once. */
        x[3 * n] = (i - 0.5 * (NX - 1)) * PITCH + 0.1e-3 * (next_uniform(&state) - 0.5);
        x[3 * n + 1] = (j - 0.5 * (NY - 1)) * PITCH + 0.1e-3 * (next_uniform(&state) - 0.5);
        x[3 * n + 2] = 1.2e-3 + k * PITCH;
        v[3 * n] = 0.2 * (next_uniform(&state) - 0.5);
        v[3 * n + 1] = 0.2 * (next_uniform(&state) - 0.5);
        v[3 * n + 2] = 0.2 * (next_uniform(&state) - 0.5);
        r[n] = RADIUS * (0.9 + 0.2 * next_uniform(&state));
      }
  if (perturb) x[3 * (N / 2)] = nextafter(x[3 * (N / 2)], 1.0);

  REQUIRE_OK(demfem_world_create(NULL, &w));
  spheres = check_sphere_part(w, 2500.0, 1.0e7, 0.3, NULL);
  REQUIRE_OK(demfem_particles_add(w, spheres, N, x, r, v, NULL));

  REQUIRE_OK(demfem_contact_def_default(&contact));
  contact.ndamp = 0.3;
  contact.tdamp = 0.3;
  contact.fric = 0.4;
  contact.fricr = 0.01;
  REQUIRE_OK(demfem_contact_set(w, &contact));

  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = 1.0;
  control.dtinit = 0.0; /* the automatic step: part of what must repeat */
  control.gravity[2] = -9.81;
  REQUIRE_OK(demfem_control_set(w, &control));

  /* A floor and four side walls facing inwards. */
  for (k = 0; k < 5; ++k) {
    demfem_wall_def def;
    REQUIRE_OK(demfem_wall_def_default(&def));
    def.fric = 0.3;
    if (k == 0) {
      def.normal[2] = 1.0;
    } else {
      const int axis = (k - 1) / 2;           /* x, x, y, y */
      const double sign = k % 2 ? 1.0 : -1.0; /* the wall at -half faces +axis */
      def.point[axis] = -sign * half;
      def.normal[axis] = sign;
    }
    REQUIRE_OK(demfem_wall_add(w, &def, &wall));
  }
  REQUIRE_OK(demfem_world_initialize(w));
  REQUIRE_OK(demfem_world_step(w, STEPS));
  return w;
}

/* The state of a world in its local order. */
typedef struct state {
  int64_t ids[N];
  double x[3 * N], v[3 * N], w[3 * N];
  double time;
  int64_t steps;
} state;

static void read_state(demfem_world* w, state* s) {
  int64_t count = -1;
  memset(s, 0, sizeof *s);
  CHECK_STATUS(demfem_particle_count(w, &count), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(count, N);
  CHECK_STATUS(demfem_particles_get_ids(w, 0, N, s->ids), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, N, s->x, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_VELOCITY, 0, N, s->v, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_ANGULAR_VELOCITY, 0, N, s->w, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_time(w, &s->time), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_steps(w, &s->steps), DEMFEM_STATUS_OK);
}

int main(void) {
  static state a, b, c;
  demfem_world *wa, *wb, *wc;
  demfem_stats stats;
  int k;

  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  wa = make_world(0);
  wb = make_world(0);
  wc = make_world(1);
  read_state(wa, &a);
  read_state(wb, &b);
  read_state(wc, &c);

  /* The run did what it should to make the comparison mean something:
   * spheres touch each other and the walls, and they spin. */
  memset(&stats, 0, sizeof stats);
  stats.size = (int64_t)sizeof stats;
  CHECK_STATUS(demfem_world_stats(wa, &stats), DEMFEM_STATUS_OK);
  CHECK(stats.contacts > 0);
  CHECK(stats.wall_contacts > 0);
  CHECK(stats.rotational_energy > 0.0);
  CHECK_EQ_I64(a.steps, STEPS);
  for (k = 0; k < 3 * N; ++k) CHECK(isfinite(a.x[k]));

  /* Identical calls: identical bits, in the same order. */
  CHECK(a.time == b.time);
  CHECK_EQ_I64(a.steps, b.steps);
  CHECK(memcmp(a.ids, b.ids, sizeof a.ids) == 0);
  CHECK(memcmp(a.x, b.x, sizeof a.x) == 0);
  CHECK(memcmp(a.v, b.v, sizeof a.v) == 0);
  CHECK(memcmp(a.w, b.w, sizeof a.w) == 0);

  /* One ulp at the start has grown into a visible difference (chaos does
   * that in a granular flow): the comparison above is not vacuous. */
  CHECK(memcmp(a.x, c.x, sizeof a.x) != 0);

  CHECK_STATUS(demfem_world_destroy(wa), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_destroy(wb), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_destroy(wc), DEMFEM_STATUS_OK);
  return check_summary();
}
