/*
 * check.h - the tiny harness of the C API tests (tests/capi/).
 *
 * The tests are C99 programs linked only against libdemfem, so that they see
 * the library exactly as a C host code does: no GoogleTest, no C++. Each test
 * program counts its checks and failures here and ends main() with
 * `return check_summary();`, which is nonzero when any check failed.
 *
 *   CHECK(cond)                      a condition
 *   CHECK_STATUS(call, expected)     a call's status, with the call's text and
 *                                    demfem_last_error() on failure
 *   CHECK_NEAR(a, b, rel)            |a - b| <= rel |b| (both printed in full)
 *   CHECK_EQ_I64(a, b)               two integers
 *   CHECK_STR_EQ(a, b)               two strings
 *   REQUIRE_OK(call)                 a setup call that must succeed: the
 *                                    program stops (status 1) otherwise, as
 *                                    what follows would only cascade
 */
#ifndef DEMFEM_TESTS_CAPI_CHECK_H
#define DEMFEM_TESTS_CAPI_CHECK_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demfem/demfem.h"

/* One copy per test program: every program is a single translation unit. */
static int check_count_ = 0;
static int check_failures_ = 0;

/* A status code as text for the failure lines: "8 (invalid argument...)". */
static inline void check_print_status_(const char* what, demfem_status s) {
  fprintf(stderr, "    %s: %d (%s)\n", what, (int)s, demfem_status_message(s));
}

static inline int check_true_(int ok, const char* file, int line, const char* text) {
  ++check_count_;
  if (!ok) {
    ++check_failures_;
    fprintf(stderr, "%s:%d: CHECK failed: %s\n", file, line, text);
    fprintf(stderr, "    demfem_last_error(): \"%s\"\n", demfem_last_error());
  }
  return ok;
}

static inline int check_status_(demfem_status got, demfem_status expected, const char* file, int line,
                                const char* text) {
  ++check_count_;
  if (got != expected) {
    ++check_failures_;
    fprintf(stderr, "%s:%d: CHECK_STATUS failed: %s\n", file, line, text);
    check_print_status_("expected", expected);
    check_print_status_("got     ", got);
    /* After a success the thread's message is an older call's: not shown. */
    if (got != DEMFEM_STATUS_OK) fprintf(stderr, "    demfem_last_error(): \"%s\"\n", demfem_last_error());
    return 0;
  }
  return 1;
}

static inline int check_near_(double a, double b, double rel, const char* file, int line, const char* ta,
                              const char* tb) {
  /* NaN fails: the comparison is false. */
  const int ok = fabs(a - b) <= rel * fabs(b);
  ++check_count_;
  if (!ok) {
    ++check_failures_;
    fprintf(stderr, "%s:%d: CHECK_NEAR failed: %s = %.17g, %s = %.17g, relative difference %.3g > %.3g\n",
            file, line, ta, a, tb, b, b != 0.0 ? fabs(a - b) / fabs(b) : fabs(a - b), rel);
  }
  return ok;
}

static inline int check_eq_i64_(int64_t a, int64_t b, const char* file, int line, const char* ta,
                                const char* tb) {
  ++check_count_;
  if (a != b) {
    ++check_failures_;
    fprintf(stderr, "%s:%d: CHECK_EQ_I64 failed: %s = %lld, %s = %lld\n", file, line, ta, (long long)a, tb,
            (long long)b);
    return 0;
  }
  return 1;
}

static inline int check_str_eq_(const char* a, const char* b, const char* file, int line, const char* ta,
                                const char* tb) {
  const int ok = a != NULL && b != NULL && strcmp(a, b) == 0;
  ++check_count_;
  if (!ok) {
    ++check_failures_;
    fprintf(stderr, "%s:%d: CHECK_STR_EQ failed: %s = \"%s\", %s = \"%s\"\n", file, line, ta,
            a ? a : "(null)", tb, b ? b : "(null)");
  }
  return ok;
}

static inline int check_summary(void) {
  if (check_failures_ == 0) {
    printf("all %d checks passed\n", check_count_);
    return 0;
  }
  fprintf(stderr, "%d of %d checks FAILED\n", check_failures_, check_count_);
  return 1;
}

#define CHECK(cond) check_true_((cond) != 0, __FILE__, __LINE__, #cond)
#define CHECK_STATUS(call, expected) check_status_((call), (expected), __FILE__, __LINE__, #call)
#define CHECK_NEAR(a, b, rel) check_near_((a), (b), (rel), __FILE__, __LINE__, #a, #b)
#define CHECK_EQ_I64(a, b) check_eq_i64_((int64_t)(a), (int64_t)(b), __FILE__, __LINE__, #a, #b)
#define CHECK_STR_EQ(a, b) check_str_eq_((a), (b), __FILE__, __LINE__, #a, #b)
#define REQUIRE_OK(call)                                                       \
  do {                                                                         \
    if (!check_status_((call), DEMFEM_STATUS_OK, __FILE__, __LINE__, #call)) { \
      fprintf(stderr, "    (a setup call failed: stopping this program)\n");   \
      check_summary();                                                         \
      exit(1);                                                                 \
    }                                                                          \
  } while (0)

/* A sphere material (RO, E, PR) and a part of it in world w: the part's id,
 * and the material's in *material (may be NULL). */
static inline demfem_id check_sphere_part(demfem_world* w, double density, double youngs, double poisson,
                                          demfem_id* material_out) {
  demfem_material_def mat;
  demfem_part_def part;
  demfem_id material = 0, id = 0;
  REQUIRE_OK(demfem_material_def_default(&mat));
  mat.density = density;
  mat.youngs = youngs;
  mat.poisson = poisson;
  REQUIRE_OK(demfem_material_add(w, &mat, &material));
  REQUIRE_OK(demfem_part_def_default(&part));
  part.material = material;
  REQUIRE_OK(demfem_part_add(w, &part, &id));
  if (material_out) *material_out = material;
  return id;
}

/* A path under the test's binary directory (DEMFEM_TEST_TMP), for the files
 * a test writes. */
#ifndef DEMFEM_TEST_TMP
#error "DEMFEM_TEST_TMP must be defined (tests/capi/CMakeLists.txt)"
#endif
static inline const char* check_tmp_path(char* buf, size_t size, const char* name) {
  snprintf(buf, size, "%s/%s", DEMFEM_TEST_TMP, name);
  return buf;
}

#endif /* DEMFEM_TESTS_CAPI_CHECK_H */
