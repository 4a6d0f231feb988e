/*
 * deck_test.c - a keyword deck through the API and through `demfem run`.
 *
 * The API is a second door to the same engine: a deck run by
 * demfem_world_run must write the very bytes of glstat.csv that the command
 * writes, and stepping a second world to the end time by hand must reach the
 * very positions the run reached. Deck errors come back as
 * DEMFEM_STATUS_INVALID_INPUT with the file and line in the message.
 */
#include "check.h"

#ifndef DEMFEM_BINARY
#error "DEMFEM_BINARY must be defined (tests/capi/CMakeLists.txt)"
#endif

#define END_TIME 2.0e-3
#define DT 1.0e-5
#define GLSTAT_DT 2.0e-4
#define LAYER 4
#define SPHERES (2 * LAYER * LAYER)

/* 32 spheres in two touching layers on a floor, eight of them thrown
 * sideways, friction and damping on: 200 steps with contacts. */
static void make_deck(char* text, size_t size) {
  size_t n = 0;
  int i, j, k, id;
#define PUT(...) (n += (size_t)snprintf(text + n, n < size ? size - n : 0, __VA_ARGS__))
  PUT("*KEYWORD\n*TITLE\ncapi deck test: 32 spheres on a floor\n");
  /* Cards of one field without a comma are read in fixed columns of 10:
   * short numbers (%g) fit. */
  PUT("*CONTROL_TERMINATION\n%g\n", END_TIME);
  PUT("*CONTROL_TIMESTEP\n%g,0.9\n", DT);
  PUT("*CONTROL_DISCRETE_ELEMENT\n$ NDAMP,TDAMP,FRIC,FRICR,NORMK\n0.3,0.3,0.4,0.01,0.01\n");
  PUT("*DATABASE_GLSTAT\n%g\n", GLSTAT_DT);
  PUT("*DATABASE_BINARY_D3PLOT\n1.0e-3\n");
  PUT("*MAT_ELASTIC\n1,2500.0,1.0e7,0.3\n");
  PUT("*PART\ngrains\n1,1,1\n*SECTION_SOLID\n1,1\n");
  PUT("*NODE\n");
  for (id = 1, k = 0; k < 2; ++k)
    for (j = 0; j < LAYER; ++j)
      for (i = 0; i < LAYER; ++i, ++id)
        PUT("%d,%.6e,%.6e,%.6e\n", id, (i - 1.5) * 2.0e-3, (j - 1.5) * 2.0e-3, 1.0e-3 + k * 2.0e-3);
  PUT("*ELEMENT_DISCRETE_SPHERE\n");
  for (id = 1; id <= SPHERES; ++id) PUT("%d,1,0,0,1.0e-3\n", id);
  PUT("*INITIAL_VELOCITY_NODE\n");
  for (id = 17; id <= 24; ++id) PUT("%d,%.3f,%.3f,0.0\n", id, 0.02 * (id - 20), -0.1 + 0.01 * id);
  PUT("*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,1,0.3\n");
  PUT("*LOAD_BODY_Z\n7,9.81\n*DEFINE_CURVE\n7\n0.0,1.0\n1.0,1.0\n");
  PUT("*END\n");
#undef PUT
  REQUIRE_OK(n < size ? DEMFEM_STATUS_OK : DEMFEM_STATUS_OUT_OF_MEMORY);
}

/* The whole file, NUL-terminated (NULL if it cannot be read); *size its length. */
static char* slurp(const char* path, long* size) {
  FILE* f = fopen(path, "rb");
  char* data;
  long n;
  *size = -1;
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fseek(f, 0, SEEK_SET);
  data = (char*)malloc((size_t)n + 1);
  if (data && fread(data, 1, (size_t)n, f) != (size_t)n) {
    free(data);
    data = NULL;
  }
  fclose(f);
  if (data) {
    data[n] = '\0';
    *size = n;
  }
  return data;
}

/* dir/name into path (the buffers are far longer than the paths used). */
static const char* join(char* path, size_t size, const char* dir, const char* name) {
  snprintf(path, size, "%s/%s", dir, name);
  return path;
}

static int file_exists(const char* path) {
  FILE* f = fopen(path, "rb");
  if (f) fclose(f);
  return f != NULL;
}

static int count_lines(const char* s) {
  int n = 0;
  for (; *s; ++s) n += *s == '\n';
  return n;
}

/* Line `k` (0-based) of a text, its first `fields` comma-separated fields
 * (all: -1), into out. */
static void line_prefix(const char* s, int k, int fields, char* out, size_t size) {
  size_t n = 0;
  int commas = 0;
  for (; *s && k > 0; ++s) k -= *s == '\n';
  for (; *s && *s != '\n' && n + 1 < size; ++s) {
    if (*s == ',' && fields >= 0 && ++commas > fields - 1) break;
    out[n++] = *s;
  }
  out[n] = '\0';
}

/* Positions [3 n] sorted by node id, and the ids sorted. */
typedef struct sphere_row {
  int64_t id;
  double x[3];
} sphere_row;

static int by_id(const void* a, const void* b) {
  const int64_t ia = ((const sphere_row*)a)->id, ib = ((const sphere_row*)b)->id;
  return (ia > ib) - (ia < ib);
}

static void sorted_state(demfem_world* w, sphere_row* rows, int64_t n) {
  int64_t ids[SPHERES], k;
  double x[3 * SPHERES];
  memset(rows, 0, (size_t)n * sizeof *rows);
  CHECK_STATUS(demfem_particles_get_ids(w, 0, n, ids), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, n, x, 3), DEMFEM_STATUS_OK);
  for (k = 0; k < n; ++k) {
    rows[k].id = ids[k];
    memcpy(rows[k].x, x + 3 * k, sizeof rows[k].x);
  }
  qsort(rows, (size_t)n, sizeof *rows, by_id);
}

static void remove_outputs(const char* dir) {
  static const char* names[] = {"glstat.csv", "states.h5", "states.xdmf", "summary.json", "run.log"};
  char path[2048];
  size_t k;
  for (k = 0; k < sizeof names / sizeof names[0]; ++k) {
    remove(join(path, sizeof path, dir, names[k]));
  }
}

static char deck_text[16384];

static void cli_and_api_agree(void) {
  /* path and command are long enough for any dir + name they are made of. */
  char deck[1024], cli_dir[1024], api_dir[1024], out_dir[1024], path[2048], command[4096 + 256];
  char *cli_glstat, *api_glstat, *out_glstat;
  long cli_size, api_size, out_size;
  demfem_world *wa = NULL, *wb = NULL;
  static sphere_row ra[SPHERES], rb[SPHERES];
  int64_t count = -1, steps = -1, taken = -1;
  double t = -1.0;
  FILE* f;
  int rc;

  check_tmp_path(deck, sizeof deck, "deck_test.k");
  check_tmp_path(cli_dir, sizeof cli_dir, "deck_test_cli");
  check_tmp_path(api_dir, sizeof api_dir, "deck_test_api");
  check_tmp_path(out_dir, sizeof out_dir, "deck_test_output");
  f = fopen(deck, "wb");
  REQUIRE_OK(f ? DEMFEM_STATUS_OK : DEMFEM_STATUS_IO_ERROR);
  fputs(deck_text, f);
  fclose(f);
  /* Old results must not stand in for new ones. */
  remove_outputs(cli_dir);
  remove_outputs(api_dir);
  remove_outputs(out_dir);

  /* The command. */
  snprintf(command, sizeof command, "\"%s\" run \"%s\" -o \"%s\" > \"%s/deck_test_cli.log\" 2>&1",
           DEMFEM_BINARY, deck, cli_dir, DEMFEM_TEST_TMP);
  rc = system(command);
  if (!CHECK(rc == 0)) fprintf(stderr, "    %s\n    returned %d\n", command, rc);

  /* The API: load, initialize, run. */
  REQUIRE_OK(demfem_world_create(NULL, &wa));
  CHECK_STATUS(demfem_world_load_deck(wa, deck), DEMFEM_STATUS_OK);
  REQUIRE_OK(demfem_world_initialize(wa));
  CHECK_STATUS(demfem_particle_count(wa, &count), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(count, SPHERES);
  CHECK_STATUS(demfem_world_run(wa, api_dir), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_time(wa, &t), DEMFEM_STATUS_OK);
  CHECK_NEAR(t, END_TIME, 1e-12);
  CHECK_STATUS(demfem_world_steps(wa, &steps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(steps, 200);

  /* The same bytes. */
  join(path, sizeof path, cli_dir, "glstat.csv");
  cli_glstat = slurp(path, &cli_size);
  join(path, sizeof path, api_dir, "glstat.csv");
  api_glstat = slurp(path, &api_size);
  CHECK(cli_glstat != NULL);
  CHECK(api_glstat != NULL);
  if (cli_glstat && api_glstat) {
    CHECK_EQ_I64(api_size, cli_size);
    CHECK(api_size == cli_size && memcmp(cli_glstat, api_glstat, (size_t)cli_size) == 0);
    /* A header and a row every GLSTAT_DT from 0 to the end (which is one). */
    CHECK_EQ_I64(count_lines(cli_glstat), 1 + (int)(END_TIME / GLSTAT_DT + 0.5) + 1);
  }
  join(path, sizeof path, api_dir, "states.h5");
  CHECK(file_exists(path));
  join(path, sizeof path, api_dir, "states.xdmf");
  CHECK(file_exists(path));

  /* A second world stepped to the end by hand reaches the same bits. It
   * first tries to run into a directory that cannot exist: an I/O error that
   * leaves it where it was. */
  REQUIRE_OK(demfem_world_create(NULL, &wb));
  CHECK_STATUS(demfem_world_load_deck(wb, deck), DEMFEM_STATUS_OK);
  REQUIRE_OK(demfem_world_initialize(wb));
  CHECK_STATUS(demfem_world_run(wb, "/proc/demfem-no-such-dir/out"), DEMFEM_STATUS_IO_ERROR);
  CHECK(demfem_world_last_error(wb)[0] != '\0');
  CHECK_STATUS(demfem_world_steps(wb, &steps), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(steps, 0);
  /* With the output calls: the state at 0, and at the end. */
  CHECK_STATUS(demfem_output_open(wb, out_dir), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_step_to(wb, END_TIME, &taken), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(taken, 200);
  CHECK_STATUS(demfem_output_write(wb), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_output_close(wb), DEMFEM_STATUS_OK);
  sorted_state(wa, ra, SPHERES);
  sorted_state(wb, rb, SPHERES);
  CHECK(ra[0].id == 1 && ra[SPHERES - 1].id == SPHERES);
  CHECK(memcmp(ra, rb, sizeof ra) == 0);

  /* Its glstat: a header, the row at 0 (as the run's, byte for byte), the
   * row at the end (the run's in time, step, dt, particles, contacts and
   * the energies of motion). */
  join(path, sizeof path, out_dir, "glstat.csv");
  out_glstat = slurp(path, &out_size);
  CHECK(out_glstat != NULL);
  if (out_glstat && cli_glstat) {
    char a[1024], b[1024];
    CHECK_EQ_I64(count_lines(out_glstat), 3);
    line_prefix(out_glstat, 0, -1, a, sizeof a);
    line_prefix(cli_glstat, 0, -1, b, sizeof b);
    CHECK_STR_EQ(a, b);
    line_prefix(out_glstat, 1, -1, a, sizeof a);
    line_prefix(cli_glstat, 1, -1, b, sizeof b);
    CHECK_STR_EQ(a, b);
    line_prefix(out_glstat, 2, 7, a, sizeof a);
    line_prefix(cli_glstat, count_lines(cli_glstat) - 1, 7, b, sizeof b);
    CHECK_STR_EQ(a, b);
  }
  free(cli_glstat);
  free(api_glstat);
  free(out_glstat);
  CHECK_STATUS(demfem_world_destroy(wa), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_destroy(wb), DEMFEM_STATUS_OK);
}

/* A deck, then more by calls: the deck's part takes spheres added later. */
static void deck_then_calls(void) {
  demfem_world* w = NULL;
  demfem_id part = 0, missing = 0;
  const double x[3] = {0.0, 0.0, 0.02}, r[1] = {1.5e-3};
  const int64_t id[1] = {1000};
  int64_t count = -1, ids[SPHERES + 1], k, found = 0;
  double radius[SPHERES + 1];

  REQUIRE_OK(demfem_world_create(NULL, &w));
  CHECK_STATUS(demfem_world_load_deck_text(w, deck_text, NULL), DEMFEM_STATUS_OK); /* name may be NULL */
  CHECK_STATUS(demfem_part_find(w, 1, &part), DEMFEM_STATUS_OK);
  CHECK(part != 0);
  CHECK(demfem_part_find(w, 2, &missing) != DEMFEM_STATUS_OK);
  CHECK(demfem_world_last_error(w)[0] != '\0');
  CHECK_STATUS(demfem_particles_add(w, part, 1, x, r, NULL, id), DEMFEM_STATUS_OK);
  /* A second deck into a world that already holds one is refused. */
  CHECK(demfem_world_load_deck_text(w, deck_text, "again.k") != DEMFEM_STATUS_OK);
  CHECK(demfem_world_last_error(w)[0] != '\0');
  CHECK_STATUS(demfem_world_initialize(w), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particle_count(w, &count), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(count, SPHERES + 1);
  if (count == SPHERES + 1) {
    CHECK_STATUS(demfem_particles_get_ids(w, 0, count, ids), DEMFEM_STATUS_OK);
    CHECK_STATUS(demfem_particles_get(w, DEMFEM_FIELD_RADIUS, 0, count, radius, 1), DEMFEM_STATUS_OK);
    for (k = 0; k < count; ++k)
      if (ids[k] == 1000) {
        ++found;
        CHECK(radius[k] == 1.5e-3);
      }
    CHECK_EQ_I64(found, 1);
  }
  CHECK_STATUS(demfem_world_step(w, 10), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

/* Errors of a deck: the line, the file. */
static void deck_errors(void) {
  /* Line 5 holds a negative density. */
  static const char* bad =
      "*KEYWORD\n"
      "*CONTROL_TERMINATION\n"
      "1.0\n"
      "*MAT_ELASTIC\n"
      "1,-2500,1e7,0.3\n"
      "*PART\n"
      "p\n"
      "1,0,1\n"
      "*NODE\n"
      "1,0,0,0\n"
      "*ELEMENT_DISCRETE_SPHERE\n"
      "1,1,0,0,0.01\n"
      "*END\n";
  /* Line 3 is not a number. */
  static const char* garbled = "*KEYWORD\n*CONTROL_TERMINATION\n1.0x\n*END\n";
  demfem_world* w = NULL;
  char path[1024];
  int64_t count = -1;

  REQUIRE_OK(demfem_world_create(NULL, &w));
  CHECK_STATUS(demfem_world_load_deck_text(w, bad, "bad.k"), DEMFEM_STATUS_INVALID_INPUT);
  if (!CHECK(strstr(demfem_world_last_error(w), "bad.k:5") != NULL))
    fprintf(stderr, "    message: \"%s\"\n", demfem_world_last_error(w));
  CHECK(strstr(demfem_world_last_error(w), "*MAT_ELASTIC") != NULL);
  CHECK_STR_EQ(demfem_last_error(), demfem_world_last_error(w));

  CHECK_STATUS(demfem_world_load_deck_text(w, garbled, "garbled.k"), DEMFEM_STATUS_INVALID_INPUT);
  if (!CHECK(strstr(demfem_world_last_error(w), "garbled.k:3") != NULL))
    fprintf(stderr, "    message: \"%s\"\n", demfem_world_last_error(w));

  /* A file that is not there: an I/O error naming it. */
  check_tmp_path(path, sizeof path, "deck_test_no_such_deck.k");
  remove(path);
  CHECK_STATUS(demfem_world_load_deck(w, path), DEMFEM_STATUS_IO_ERROR);
  CHECK(strstr(demfem_world_last_error(w), "deck_test_no_such_deck.k") != NULL);

  /* The failed loads left the world empty and building: a good deck loads. */
  CHECK_STATUS(demfem_world_load_deck_text(w, deck_text, "good.k"), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_initialize(w), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_particle_count(w, &count), DEMFEM_STATUS_OK);
  CHECK_EQ_I64(count, SPHERES);
  CHECK_STATUS(demfem_world_destroy(w), DEMFEM_STATUS_OK);
}

int main(void) {
  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  make_deck(deck_text, sizeof deck_text);
  cli_and_api_agree();
  deck_then_calls();
  deck_errors();
  return check_summary();
}
