/*
 * contact_pair_test.c - demfem_contact_pair_add (*DEMFEM_DE_PAIR by a call).
 *
 * Two oblique sliding impacts in one world, a part-1 sphere on a part-1
 * sphere (the global FRIC 0.1) and a part-1 sphere on a part-2 sphere (the
 * pair's FRIC 0.4): the mover's tangential to normal velocity change is each
 * pair's FRIC within 1 %. The same model from a deck gives the same bits.
 * Then every refusal: a pair named twice, a stale id, bits that are no
 * DEMFEM_PAIR_*, values out of range, a NaN, NULL, the running phase.
 */
#include <math.h>

#include "check.h"

static const double kR = 1e-3, kVn = 0.1, kVt = 0.45, kDt = 2.5e-7;

static const char* kDeck =
    "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-3\n*CONTROL_TIMESTEP\n2.5e-7\n"
    "*CONTROL_DISCRETE_ELEMENT\n0.0,0.0,0.1,0.0,0.01\n"
    "*DEMFEM_DE_MODEL\n1,1.0\n*DEMFEM_DE_PAIR\n1,2,0.4\n"
    "*MAT_ELASTIC\n1,2500.0,1.0e9,0.3\n*PART\na\n1,0,1\n*PART\nb\n2,0,1\n"
    "*NODE\n1,0,0,0\n2,0.002001,0,0\n3,0,0,0.05\n4,0.002001,0,0.05\n"
    "*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,0.001\n2,1,0,0,0.001\n3,1,0,0,0.001\n4,2,0,0,0.001\n"
    "*INITIAL_VELOCITY_NODE\n2,-0.1,0.45,0\n4,-0.1,0.45,0\n*END\n";

/* The same model by calls; `pair` 0: leave the pair out. */
static demfem_world* by_calls(int pair) {
  demfem_world* w = NULL;
  demfem_material_def mat;
  demfem_part_def part;
  demfem_contact_def contact;
  demfem_contact_pair_def pd;
  demfem_control_def control;
  demfem_id material = 0, p1 = 0, p2 = 0;
  const double x[12] = {0, 0, 0, 2 * kR + 1e-6, 0, 0, 0, 0, 0.05, 2 * kR + 1e-6, 0, 0.05};
  const double v[12] = {0, 0, 0, -kVn, kVt, 0, 0, 0, 0, -kVn, kVt, 0};
  const double r[3] = {kR, kR, kR};
  const int64_t ids_1[3] = {1, 2, 3}, ids_2[1] = {4};
  double x1[9], v1[9], x2[3], v2[3];
  int k;
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_material_def_default(&mat));
  mat.id = 1;
  mat.density = 2500.0;
  mat.youngs = 1e9;
  mat.poisson = 0.3;
  REQUIRE_OK(demfem_material_add(w, &mat, &material));
  REQUIRE_OK(demfem_part_def_default(&part));
  part.material = material;
  part.id = 1;
  REQUIRE_OK(demfem_part_add(w, &part, &p1));
  part.id = 2;
  REQUIRE_OK(demfem_part_add(w, &part, &p2));
  for (k = 0; k < 9; ++k) {
    x1[k] = x[k];
    v1[k] = v[k];
  }
  for (k = 0; k < 3; ++k) {
    x2[k] = x[9 + k];
    v2[k] = v[9 + k];
  }
  REQUIRE_OK(demfem_particles_add(w, p1, 3, x1, r, v1, ids_1));
  REQUIRE_OK(demfem_particles_add(w, p2, 1, x2, r, v2, ids_2));
  REQUIRE_OK(demfem_contact_def_default(&contact));
  contact.normal_law = DEMFEM_NORMAL_HERTZ;
  contact.fric = 0.1;
  REQUIRE_OK(demfem_contact_set(w, &contact));
  if (pair) {
    REQUIRE_OK(demfem_contact_pair_def_default(&pd));
    pd.part_i = p1;
    pd.part_j = p2;
    pd.given = DEMFEM_PAIR_FRIC;
    pd.fric = 0.4;
    pd.cor = 0.2; /* not given: ignored */
    REQUIRE_OK(demfem_contact_pair_add(w, &pd));
  }
  REQUIRE_OK(demfem_control_def_default(&control));
  control.end_time = 1e-3;
  control.dtinit = kDt;
  REQUIRE_OK(demfem_control_set(w, &control));
  return w;
}

/* A field's row of node `id` now, into out[3]. */
static void row_of(const demfem_world* w, int32_t field, int64_t id, double out[3]) {
  int64_t ids[4];
  double all[12];
  int k;
  REQUIRE_OK(demfem_particles_get_ids(w, 0, 4, ids));
  REQUIRE_OK(demfem_particles_get(w, field, 0, 4, all, 3));
  for (k = 0; k < 4; ++k)
    if (ids[k] == id) {
      out[0] = all[3 * k];
      out[1] = all[3 * k + 1];
      out[2] = all[3 * k + 2];
    }
}

/* Steps through both impacts; the ratio |dv_t| / dv_n of each mover (nodes 2
 * and 4), the normal taken at the deepest overlap (the slip turns it by
 * about 0.01 rad over the contact). */
static void impacts(demfem_world* w, double ratio[2]) {
  const int64_t target[2] = {1, 3}, mover[2] = {2, 4};
  double n[2][3] = {{1, 0, 0}, {1, 0, 0}}, deepest[2] = {0, 0};
  int s, k;
  for (s = 0; s < 400; ++s) { /* 1e-4 s: both contacts over */
    REQUIRE_OK(demfem_world_step(w, 1));
    for (k = 0; k < 2; ++k) {
      double a[3] = {0, 0, 0}, b[3] = {0, 0, 0}, d[3], len, overlap;
      row_of(w, DEMFEM_FIELD_POSITION, target[k], a);
      row_of(w, DEMFEM_FIELD_POSITION, mover[k], b);
      d[0] = b[0] - a[0];
      d[1] = b[1] - a[1];
      d[2] = b[2] - a[2];
      len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      overlap = 2 * kR - len;
      if (overlap > deepest[k]) {
        deepest[k] = overlap;
        n[k][0] = d[0] / len;
        n[k][1] = d[1] / len;
        n[k][2] = d[2] / len;
      }
    }
  }
  for (k = 0; k < 2; ++k) {
    double v[3] = {0, 0, 0}, dv[3], dvn, t2;
    row_of(w, DEMFEM_FIELD_VELOCITY, mover[k], v);
    dv[0] = v[0] + kVn;
    dv[1] = v[1] - kVt;
    dv[2] = v[2];
    dvn = dv[0] * n[k][0] + dv[1] * n[k][1] + dv[2] * n[k][2];
    t2 = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2] - dvn * dvn;
    ratio[k] = sqrt(t2 > 0 ? t2 : 0) / dvn;
  }
}

static void sliding_ratios(void) {
  demfem_world* w = by_calls(1);
  demfem_world* d = NULL;
  double ratio[2], xa[12], xd[12];
  int64_t ia[4], id[4];
  int k;
  REQUIRE_OK(demfem_world_initialize(w));
  impacts(w, ratio);
  CHECK_NEAR(ratio[0], 0.1, 0.01);
  CHECK_NEAR(ratio[1], 0.4, 0.01);
  /* The deck of the same model: the same bits. */
  REQUIRE_OK(demfem_world_create(NULL, &d));
  REQUIRE_OK(demfem_world_load_deck_text(d, kDeck, "pairs.k"));
  REQUIRE_OK(demfem_world_initialize(d));
  REQUIRE_OK(demfem_world_step(d, 400));
  REQUIRE_OK(demfem_particles_get_ids(w, 0, 4, ia));
  REQUIRE_OK(demfem_particles_get_ids(d, 0, 4, id));
  REQUIRE_OK(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 4, xa, 3));
  REQUIRE_OK(demfem_particles_get(d, DEMFEM_FIELD_POSITION, 0, 4, xd, 3));
  for (k = 0; k < 4; ++k) CHECK_EQ_I64(ia[k], id[k]);
  CHECK(memcmp(xa, xd, sizeof xa) == 0);
  demfem_world_destroy(w);
  demfem_world_destroy(d);
  /* Without the pair the part-2 impact slides at the global FRIC. */
  w = by_calls(0);
  REQUIRE_OK(demfem_world_initialize(w));
  impacts(w, ratio);
  CHECK_NEAR(ratio[1], 0.1, 0.01);
  demfem_world_destroy(w);
}

static void refusals(void) {
  demfem_world* w = by_calls(1);
  demfem_world* other = by_calls(0);
  demfem_contact_pair_def pd, big;
  demfem_id p1 = 0, p2 = 0, q1 = 0;
  REQUIRE_OK(demfem_part_find(w, 1, &p1));
  REQUIRE_OK(demfem_part_find(w, 2, &p2));
  REQUIRE_OK(demfem_part_find(other, 1, &q1));
  REQUIRE_OK(demfem_contact_pair_def_default(&pd));
  CHECK(pd.given == 0 && pd.cor == 1.0 && pd.fric == 0.0);
  pd.part_i = p2;
  pd.part_j = p1;
  pd.given = DEMFEM_PAIR_COR;
  pd.cor = 0.5;
  /* Named twice (the other way round is the same pair). */
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "named twice") != NULL);
  /* One part among itself is a pair of its own. */
  pd.part_i = pd.part_j = p2;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_OK);
  pd.part_i = pd.part_j = p1;
  pd.part_j = q1; /* a part of another world */
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_STALE_ID);
  pd.part_j = 0; /* none */
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  pd.part_j = p1;
  pd.given = 64;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  pd.given = DEMFEM_PAIR_COR;
  pd.cor = 1.5;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "def->cor") != NULL);
  pd.given = DEMFEM_PAIR_FRIC;
  pd.fric = -0.1;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK(strstr(demfem_world_last_error(w), "def->fric") != NULL);
  pd.given = DEMFEM_PAIR_NDAMP;
  pd.ndamp = NAN;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  pd.given = DEMFEM_PAIR_TDAMP;
  pd.tdamp = 1.01;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_contact_pair_add(w, NULL), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_contact_pair_add(NULL, &pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  big = pd;
  big.size = (int64_t)sizeof big + 8;
  CHECK_STATUS(demfem_contact_pair_add(w, &big), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_contact_pair_def_init(NULL, (int64_t)sizeof pd), DEMFEM_STATUS_INVALID_ARGUMENT);
  /* A valid one is still taken after all the refusals, then not when running. */
  pd.given = DEMFEM_PAIR_FRICR | DEMFEM_PAIR_FRICT;
  pd.fricr = 0.01;
  pd.frict = 0.02;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_OK);
  REQUIRE_OK(demfem_world_initialize(w));
  pd.part_i = p1;
  pd.part_j = p2;
  CHECK_STATUS(demfem_contact_pair_add(w, &pd), DEMFEM_STATUS_WRONG_PHASE);
  demfem_world_destroy(w);
  demfem_world_destroy(other);
}

int main(void) {
  sliding_ratios();
  refusals();
  return check_summary();
}
