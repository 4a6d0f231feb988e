/*
 * errors_test.c - status messages, versions and the thread's last error.
 *
 * What a host checks before anything else: that the library it loaded is the
 * one its header describes, and that a failure before any world exists still
 * leaves a message somewhere (demfem_last_error()).
 */
#include "check.h"

/* The version the build gave the project (CMake's PROJECT_VERSION), so that
 * the generated header is compared with its source, not with itself. */
#ifndef DEMFEM_PROJECT_VERSION
#error "DEMFEM_PROJECT_VERSION must be defined (tests/capi/CMakeLists.txt)"
#endif

/* Must run first: nothing has failed on this thread yet, so the message is
 * "" as the header promises. */
static void last_error_starts_empty(void) {
  const char* msg = demfem_last_error();
  CHECK(msg != NULL);
  CHECK_STR_EQ(msg, "");
  CHECK(demfem_world_last_error(NULL) != NULL);
  CHECK_STR_EQ(demfem_world_last_error(NULL), "");
}

static void status_messages(void) {
  const char* seen[DEMFEM_STATUS_COUNT];
  demfem_status s;
  CHECK(DEMFEM_STATUS_OK == 0);
  /* Every code has its own message: a host can log it without a table. */
  for (s = 0; s < DEMFEM_STATUS_COUNT; ++s) {
    demfem_status t;
    const char* msg = demfem_status_message(s);
    seen[s] = msg;
    if (!CHECK(msg != NULL)) continue;
    CHECK(msg[0] != '\0');
    CHECK(strcmp(msg, "unknown status") != 0);
    for (t = 0; t < s; ++t)
      if (seen[t] != NULL && strcmp(seen[t], msg) == 0) {
        fprintf(stderr, "    statuses %d and %d share the message \"%s\"\n", (int)t, (int)s, msg);
        CHECK(!"distinct status messages");
      }
  }
  /* Outside the list (either side, and far off) the documented fallback. */
  CHECK_STR_EQ(demfem_status_message(DEMFEM_STATUS_COUNT), "unknown status");
  CHECK_STR_EQ(demfem_status_message(-1), "unknown status");
  CHECK_STR_EQ(demfem_status_message(1000), "unknown status");
  CHECK_STR_EQ(demfem_status_message(INT32_MIN), "unknown status");
  CHECK_STR_EQ(demfem_status_message(INT32_MAX), "unknown status");
}

static void versions(void) {
  char expected[64];
  snprintf(expected, sizeof expected, "%d.%d.%d", DEMFEM_VERSION_MAJOR, DEMFEM_VERSION_MINOR,
           DEMFEM_VERSION_PATCH);
  /* The generated header agrees with itself and with the CMake project. */
  CHECK_STR_EQ(DEMFEM_VERSION_STRING, expected);
  CHECK_STR_EQ(DEMFEM_VERSION_STRING, DEMFEM_PROJECT_VERSION);
  /* The library agrees with the header it was built with. */
  CHECK(demfem_version() != NULL);
  CHECK_STR_EQ(demfem_version(), DEMFEM_VERSION_STRING);
  CHECK_EQ_I64(demfem_abi_version(), DEMFEM_ABI_VERSION);
  CHECK(DEMFEM_ABI_VERSION >= 1);

  CHECK_STATUS(DEMFEM_CHECK_VERSION(), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_check_version(DEMFEM_ABI_VERSION), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_check_version(DEMFEM_ABI_VERSION + 1), DEMFEM_STATUS_VERSION_MISMATCH);
  CHECK_STATUS(demfem_check_version(DEMFEM_ABI_VERSION - 1), DEMFEM_STATUS_VERSION_MISMATCH);
  CHECK_STATUS(demfem_check_version(0), DEMFEM_STATUS_VERSION_MISMATCH);
  CHECK_STATUS(demfem_check_version(-1), DEMFEM_STATUS_VERSION_MISMATCH);
  /* A mismatch is a failing call: it says why. */
  demfem_check_version(DEMFEM_ABI_VERSION + 1);
  CHECK(demfem_last_error()[0] != '\0');
}

/* Before any world exists the only place for a message is the thread's. */
static void last_error_without_world(void) {
  char first[1024];
  demfem_world_def def;
  demfem_world* world = NULL;

  CHECK_STATUS(demfem_world_create(NULL, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(demfem_last_error()[0] != '\0');
  /* demfem_world_last_error(NULL) is documented as the thread's. */
  CHECK_STR_EQ(demfem_world_last_error(NULL), demfem_last_error());
  snprintf(first, sizeof first, "%s", demfem_last_error());

  /* A successful call does not touch it: it is the last *failing* call's. */
  CHECK_STATUS(demfem_world_def_default(&def), DEMFEM_STATUS_OK);
  CHECK(demfem_version() != NULL);
  CHECK_STR_EQ(demfem_last_error(), first);

  /* A different failure replaces it. A def that claims to be bigger than the
   * library's struct is refused (a caller built against a newer header). */
  {
    struct {
      demfem_world_def def;
      unsigned char newer_fields[32];
    } big;
    memset(&big, 0, sizeof big);
    big.def.size = (int64_t)sizeof big;
    CHECK_STATUS(demfem_world_create(&big.def, &world), DEMFEM_STATUS_INVALID_ARGUMENT);
    CHECK(world == NULL);
    CHECK(demfem_last_error()[0] != '\0');
  }

  /* And a world made afterwards works; destroying NULL is accepted. */
  CHECK_STATUS(demfem_world_create(&def, &world), DEMFEM_STATUS_OK);
  CHECK(world != NULL);
  if (world) CHECK_STR_EQ(demfem_world_last_error(world), "");
  CHECK_STATUS(demfem_world_destroy(world), DEMFEM_STATUS_OK);
  CHECK_STATUS(demfem_world_destroy(NULL), DEMFEM_STATUS_OK);
}

int main(void) {
  last_error_starts_empty();
  status_messages();
  versions();
  last_error_without_world();
  return check_summary();
}
