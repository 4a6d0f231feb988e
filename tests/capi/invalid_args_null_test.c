/*
 * invalid_args_null_test.c - the definition structs' _init functions, and every
 * function given a NULL world (the rules of invalid_args_test.c).
 */
#include "invalid_args.h"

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
  CHECK_DEF_INIT(demfem_contact_pair_def, demfem_contact_pair_def_init);
  CHECK_DEF_INIT(demfem_control_def, demfem_control_def_init);
  CHECK_DEF_INIT(demfem_wall_def, demfem_wall_def_init);
  CHECK_DEF_INIT(demfem_fe_part_def, demfem_fe_part_def_init);
  CHECK_DEF_INIT(demfem_coupling_def, demfem_coupling_def_init);
  CHECK_DEF_INIT(demfem_host_surface_def, demfem_host_surface_def_init);
  CHECK_DEF_INIT(demfem_domain_def, demfem_domain_def_init);
  CHECK_DEF_INIT(demfem_fe_motion_def, demfem_fe_motion_def_init);
  CHECK_DEF_INIT(demfem_measure_region_def, demfem_measure_region_def_init);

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
  demfem_contact_pair_def pair;
  demfem_control_def control = valid_control();
  demfem_wall_def wall = valid_wall();
  demfem_fe_part_def fe = valid_fe_part();
  demfem_coupling_def coupling;
  demfem_host_surface_def host = valid_host(0);
  demfem_domain_def domain = valid_domain();
  demfem_fe_motion_def motion = valid_motion();
  demfem_stats stats;
  demfem_measure_region_def region_def;
  demfem_measurement measurement;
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
  demfem_contact_pair_def_default(&pair);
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
  REFUSED(demfem_contact_pair_add(NULL, &pair), IA);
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
  CHECK_STATUS(demfem_measure_region_def_default(&region_def), OK);
  region_def.id = 1;
  region_def.x2 = region_def.y2 = region_def.z2 = 1.0;
  measurement.size = sizeof measurement;
  REFUSED(demfem_measure_region_add(NULL, &region_def, &id), IA);
  REFUSED(demfem_measure_region_find(NULL, 1, &id), IA);
  REFUSED(demfem_measure(NULL, 1, &measurement), IA);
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

int main(void) {
  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  def_inits();
  null_world();
  return check_summary();
}
