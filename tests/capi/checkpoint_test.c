/*
 * checkpoint_test.c - demfem_world_save and demfem_world_load, as a host
 * that checkpoints itself uses them: a world stepped 2N steps, and a world
 * stepped N steps and saved, a third built the same way that loads the file
 * and steps N more: the same positions and velocities, bit for bit. A
 * missing or foreign file is refused and changes nothing; the calls refuse
 * NULL and the building phase.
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
