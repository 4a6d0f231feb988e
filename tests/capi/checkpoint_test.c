/*
 * checkpoint_test.c - demfem_world_save and demfem_world_load, as a host
 * that checkpoints itself uses them: a world stepped 2N steps, and a world
 * stepped N steps and saved, a third built the same way that loads the file
 * and steps N more: the same positions and velocities, bit for bit. The
 * same with a host surface that the host moves through the push cycle (its
 * interval, force sums and work in the checkpoint): the same spheres and the
 * same forces handed back. A missing or foreign file is refused and changes
 * nothing; the calls refuse NULL and the building phase.
 */
#include "check.h"

#ifndef DEMFEM_TEST_TMP
#error "DEMFEM_TEST_TMP must be defined (tests/capi/CMakeLists.txt)"
#endif

#define SPHERES 27
#define HALF 400

/* 27 spheres in a loose 3 x 3 x 3 lattice falling on a floor, friction and
 * rolling resistance on: contacts with history at the checkpoint. */
static void make_deck(char* text, size_t size) {
  size_t n = 0;
  int i, j, k, id;
#define PUT(...) (n += (size_t)snprintf(text + n, n < size ? size - n : 0, __VA_ARGS__))
  PUT("*KEYWORD\n*CONTROL_TERMINATION\n1.0\n*CONTROL_TIMESTEP\n1.0e-5,0.9\n");
  PUT("*CONTROL_DISCRETE_ELEMENT\n0.3,0.3,0.4,0.05,0.01\n");
  PUT("*MAT_ELASTIC\n1,2500.0,1.0e7,0.3\n*PART\ngrains\n1,1,1\n*SECTION_SOLID\n1,1\n*NODE\n");
  for (id = 1, k = 0; k < 3; ++k)
    for (j = 0; j < 3; ++j)
      for (i = 0; i < 3; ++i, ++id)
        PUT("%d,%.6e,%.6e,%.6e\n", id, i * 2.1e-3 + 1.0e-4 * k, j * 2.1e-3, 1.05e-3 + k * 2.2e-3);
  PUT("*ELEMENT_DISCRETE_SPHERE\n");
  for (id = 1; id <= SPHERES; ++id) PUT("%d,1,0,0,1.0e-3\n", id);
  PUT("*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,1,0.3\n*LOAD_BODY_Z\n0,50.0\n*END\n");
#undef PUT
  REQUIRE_OK(n < size ? DEMFEM_STATUS_OK : DEMFEM_STATUS_OUT_OF_MEMORY);
}

static demfem_world* built(const char* deck) {
  demfem_world* w = NULL;
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_world_load_deck_text(w, deck, "checkpoint_test.k"));
  REQUIRE_OK(demfem_world_initialize(w));
  return w;
}

static void state(const demfem_world* w, double* x, double* v) {
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, SPHERES, x, 3), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_VELOCITY, 0, SPHERES, v, 3), DEMFEM_STATUS_OK);
}

/* The host's plate: 3 x 3 quads of pitch 2 mm under the lattice, at height
 * z(t) = -0.3 mm + 0.4 mm sin(2 pi 20 t), tilted by 0.05 in x: below the
 * floor at first, it comes up through it and lifts the bottom spheres. */
#define PLATE_NODES 16
#define HOST_STEP 3.5e-5 /* 3.5 of the world's steps: sub-steps of 1e-5 */
static void plate_at(double t, double* x, double* v) {
  const double w = 2.0 * 3.14159265358979323846 * 20.0;
  int i, j;
  for (j = 0; j < 4; ++j)
    for (i = 0; i < 4; ++i) {
      double* p = x + 3 * (4 * j + i);
      p[0] = -1.0e-3 + 2.0e-3 * i;
      p[1] = -1.0e-3 + 2.0e-3 * j;
      p[2] = -3.0e-4 + 4.0e-4 * sin(w * t) + 0.05 * p[0];
      v[3 * (4 * j + i)] = v[3 * (4 * j + i) + 1] = 0.0;
      v[3 * (4 * j + i) + 2] = 4.0e-4 * w * cos(w * t);
    }
}

static demfem_world* built_with_plate(const char* deck, demfem_id* surface) {
  demfem_world* w = NULL;
  demfem_host_surface_def def;
  double x[3 * PLATE_NODES], v[3 * PLATE_NODES];
  int64_t quads[4 * 9];
  int i, j;
  plate_at(0.0, x, v);
  for (j = 0; j < 3; ++j)
    for (i = 0; i < 3; ++i) {
      int64_t* q = quads + 4 * (3 * j + i);
      q[0] = 4 * j + i;
      q[1] = 4 * j + i + 1;
      q[2] = 4 * j + i + 5;
      q[3] = 4 * j + i + 4;
    }
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_world_load_deck_text(w, deck, "checkpoint_test.k"));
  REQUIRE_OK(demfem_host_surface_def_default(&def));
  def.node_count = PLATE_NODES;
  def.positions = x;
  def.element_count = 9;
  def.nodes_per_element = 4;
  def.connectivity = quads;
  def.frics = 0.4;
  def.fricd = 0.05;
  def.damp = 0.3;
  def.bsort = 7;
  REQUIRE_OK(demfem_host_surface_add(w, &def, surface));
  REQUIRE_OK(demfem_world_initialize(w));
  return w;
}

/* `cycles` host steps of the push cycle from the world's time. */
static void push(demfem_world* w, demfem_id surface, int cycles) {
  double t, x[3 * PLATE_NODES], v[3 * PLATE_NODES];
  int64_t substeps;
  int c;
  for (c = 0; c < cycles; ++c) {
    REQUIRE_OK(demfem_world_time(w, &t));
    plate_at(t + HOST_STEP, x, v);
    REQUIRE_OK(demfem_host_surface_set_state(w, surface, PLATE_NODES, x, c % 2 ? v : NULL));
    REQUIRE_OK(demfem_world_advance(w, HOST_STEP, &substeps));
  }
}

/* The plate's run: 2N host steps against N, save, a world built the same
 * way that loads and pushes N more. */
static void host_surface_resumes(const char* deck, const char* path) {
  demfem_id s_whole, s_first, s_resumed;
  double fa[3 * PLATE_NODES], fb[3 * PLATE_NODES], xa[3 * SPHERES], va[3 * SPHERES], xb[3 * SPHERES],
      vb[3 * SPHERES], touching = 0.0;
  demfem_stats ea, eb;
  demfem_world *whole = built_with_plate(deck, &s_whole), *first = built_with_plate(deck, &s_first), *resumed;
  int k;
  push(whole, s_whole, 2 * HALF);
  push(first, s_first, HALF);
  /* Spheres on the plate at the checkpoint: forces on its nodes. */
  CHECK_STATUS(demfem_host_surface_forces(first, s_first, PLATE_NODES, fa, NULL), DEMFEM_STATUS_OK);
  for (k = 0; k < PLATE_NODES; ++k) touching += fabs(fa[3 * k + 2]);
  CHECK(touching > 0.0);
  CHECK_STATUS(demfem_world_save(first, path), DEMFEM_STATUS_OK);
  resumed = built_with_plate(deck, &s_resumed);
  CHECK_STATUS(demfem_world_load(resumed, path), DEMFEM_STATUS_OK);
  push(resumed, s_resumed, HALF);
  state(whole, xa, va);
  state(resumed, xb, vb);
  CHECK(memcmp(xa, xb, sizeof xa) == 0);
  CHECK(memcmp(va, vb, sizeof va) == 0);
  CHECK_STATUS(demfem_host_surface_forces(whole, s_whole, PLATE_NODES, fa, NULL), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_host_surface_forces(resumed, s_resumed, PLATE_NODES, fb, NULL), DEMFEM_STATUS_OK);
  CHECK(memcmp(fa, fb, sizeof fa) == 0);
  /* The energy balance with the plate's work on the spheres. */
  ea.size = eb.size = (int64_t)sizeof ea;
  CHECK_STATUS(demfem_world_stats(whole, &ea), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_stats(resumed, &eb), DEMFEM_STATUS_OK);
  CHECK(ea.external_work != 0.0);
  CHECK(ea.external_work == eb.external_work && ea.total_energy == eb.total_energy);
  CHECK(ea.surface_contacts == eb.surface_contacts && ea.contacts == eb.contacts);
  demfem_world_destroy(resumed);
  demfem_world_destroy(first);
  demfem_world_destroy(whole);
}

int main(void) {
  static char deck[16384];
  char path[1024], other[1024];
  double xa[3 * SPHERES], va[3 * SPHERES], xb[3 * SPHERES], vb[3 * SPHERES], x0[3 * SPHERES], v0[3 * SPHERES];
  demfem_world *whole, *first, *resumed, *building = NULL;
  FILE* f;
  make_deck(deck, sizeof deck);
  snprintf(path, sizeof path, "%s/capi_checkpoint.h5", DEMFEM_TEST_TMP);
  snprintf(other, sizeof other, "%s/capi_not_a_checkpoint.h5", DEMFEM_TEST_TMP);

  whole = built(deck);
  REQUIRE_OK(demfem_world_step(whole, 2 * HALF));
  first = built(deck);
  REQUIRE_OK(demfem_world_step(first, HALF));
  CHECK_STATUS(demfem_world_save(first, path), DEMFEM_STATUS_OK);

  resumed = built(deck);
  state(resumed, x0, v0);
  /* Refusals first: they change nothing. */
  CHECK_STATUS(demfem_world_load(resumed, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_world_load(resumed, "/nonexistent/checkpoint.h5"), DEMFEM_STATUS_IO_ERROR);
  CHECK(strstr(demfem_last_error(), "/nonexistent/checkpoint.h5") != NULL);
  f = fopen(other, "wb");
  if (f) {
    fputs("not a checkpoint", f);
    fclose(f);
  }
  CHECK_STATUS(demfem_world_load(resumed, other), DEMFEM_STATUS_IO_ERROR);
  state(resumed, xa, va);
  CHECK(memcmp(xa, x0, sizeof xa) == 0 && memcmp(va, v0, sizeof va) == 0);

  CHECK_STATUS(demfem_world_load(resumed, path), DEMFEM_STATUS_OK);
  REQUIRE_OK(demfem_world_step(resumed, HALF));
  state(whole, xa, va);
  state(resumed, xb, vb);
  CHECK(memcmp(xa, xb, sizeof xa) == 0);
  CHECK(memcmp(va, vb, sizeof va) == 0);

  host_surface_resumes(deck, path);

  /* The building phase has no state to save or load. */
  REQUIRE_OK(demfem_world_create(NULL, &building));
  CHECK_STATUS(demfem_world_save(building, path), DEMFEM_STATUS_WRONG_PHASE);
  CHECK_STATUS(demfem_world_load(building, path), DEMFEM_STATUS_WRONG_PHASE);
  CHECK_STATUS(demfem_world_save(NULL, path), DEMFEM_STATUS_INVALID_ARGUMENT);

  demfem_world_destroy(building);
  demfem_world_destroy(resumed);
  demfem_world_destroy(first);
  demfem_world_destroy(whole);
  remove(path);
  remove(other);
  return check_summary();
}
