/*
 * invalid_args_running_test.c - the running phase's refusals (the rules of
 * invalid_args_test.c): every running call refuses NULL, wrong counts and
 * sizes, NaNs, stale ids and building calls, says why, and leaves the world
 * stepping.
 */
#include "invalid_args.h"

/* 6. The running phase: building calls, bad reads and writes -------------- */

static void running_refusals(demfem_world* w, const entities* e) {
  const double qnan = NAN;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_contact_def contact;
  demfem_contact_pair_def pair;
  demfem_control_def control = valid_control();
  demfem_wall_def wall = valid_wall();
  demfem_fe_part_def fe = valid_fe_part();
  demfem_coupling_def coupling;
  demfem_host_surface_def host = valid_host(e->part);
  demfem_domain_def domain = valid_domain();
  demfem_fe_motion_def motion = valid_motion();
  demfem_view view;
  demfem_id id;
  double buf[64], t;
  int64_t n = -1, ibuf[8], fe_count = -1;
  const int64_t new_fe[1] = {601};
  const double new_x[3] = {0.0, 0.03, 0.01};

  g_world = w;
  g_running = 1;

  /* Refused adds added nothing: the two spheres of the build. */
  CHECK_STATUS(demfem_particle_count(w, &n), OK);
  CHECK_EQ_I64(n, 2);
  CHECK_STATUS(demfem_fe_node_count(w, &fe_count), OK);
  CHECK(fe_count >= 4);

  /* Building calls. */
  demfem_part_def_default(&part);
  part.material = e->material;
  demfem_contact_def_default(&contact);
  demfem_contact_pair_def_default(&pair);
  demfem_coupling_def_default(&coupling);
  coupling.spheres = e->part;
  coupling.surface = e->fe_part;
  REFUSED(demfem_world_load_deck(w, DEMFEM_SOURCE_DIR "/examples/box_fill/box_fill.k"), WP);
  REFUSED(demfem_world_load_deck_text(w, small_deck, "x.k"), WP);
  REFUSED(demfem_material_add(w, &mat, &id), WP);
  REFUSED(demfem_part_add(w, &part, &id), WP);
  REFUSED(demfem_particles_add(w, e->part, 1, new_x, sphere_r, NULL, NULL), WP);
  REFUSED(demfem_contact_set(w, &contact), WP);
  REFUSED(demfem_contact_pair_add(w, &pair), WP);
  REFUSED(demfem_control_set(w, &control), WP);
  REFUSED(demfem_body_load_add(w, 2, 0, 1.0), WP);
  REFUSED(demfem_domain_set(w, &domain), WP);
  REFUSED(demfem_wall_add(w, &wall, &id), WP);
  REFUSED(demfem_curve_add(w, 2, a2, o2, &id), WP);
  REFUSED(demfem_fe_part_add(w, &fe, &id), WP);
  REFUSED(demfem_fe_nodes_add(w, 1, new_fe, new_x, NULL), WP);
  REFUSED(demfem_fe_shells_add(w, e->fe_part, 1, fe_shell, NULL), WP);
  REFUSED(demfem_fe_spc_add(w, 4, fe_ids, 7), WP);
  REFUSED(demfem_fe_load_add(w, 502, 1, 0, 1.0), WP);
  REFUSED(demfem_fe_motion_add(w, &motion), WP);
  REFUSED(demfem_coupling_add(w, &coupling, &id), WP);
  REFUSED(demfem_host_surface_add(w, &host, &id), WP);
  REFUSED(demfem_world_initialize(w), WP);

  /* Stepping. */
  REFUSED(demfem_world_step(w, -1), IA);
  REFUSED(demfem_world_step_to(w, qnan, NULL), IA);
  REFUSED(demfem_world_run(w, NULL), IA);
  REFUSED(demfem_world_advance(w, 0.0, &n), IA);
  REFUSED(demfem_world_advance(w, -1.0e-5, &n), IA);
  REFUSED(demfem_world_advance(w, qnan, &n), IA);
  REFUSED(demfem_world_advance(w, INFINITY, &n), IA);

  /* Scalars. */
  REFUSED(demfem_world_time(w, NULL), IA);
  REFUSED(demfem_world_time_step(w, NULL), IA);
  REFUSED(demfem_world_steps(w, NULL), IA);
  REFUSED(demfem_particle_count(w, NULL), IA);
  REFUSED(demfem_fe_node_count(w, NULL), IA);
  {
    demfem_stats stats;
    memset(&stats, 0, sizeof stats);
    REFUSED(demfem_world_stats(w, NULL), IA);
    stats.size = 0;
    REFUSED(demfem_world_stats(w, &stats), IA);
    stats.size = 4;
    REFUSED(demfem_world_stats(w, &stats), IA);
    /* An older caller's struct, up to the time: only that is written. */
    {
      const unsigned char* bytes = (const unsigned char*)&stats;
      size_t k, untouched = 0;
      memset(&stats, 0xab, sizeof stats);
      stats.size = (int64_t)offsetof(demfem_stats, steps);
      CHECK_STATUS(demfem_world_stats(w, &stats), OK);
      CHECK_STATUS(demfem_world_time(w, &t), OK);
      CHECK(stats.time == t);
      for (k = offsetof(demfem_stats, steps); k < sizeof stats; ++k) untouched += bytes[k] == 0xab;
      CHECK_EQ_I64(untouched, sizeof stats - offsetof(demfem_stats, steps));
    }
  }

  /* The host surface. */
  {
    double x[12], v[12];
    memcpy(x, plate_x, sizeof x);
    memset(v, 0, sizeof v);
    REFUSED(demfem_host_surface_set_state(w, 0, 4, x, v), IA);
    REFUSED(demfem_host_surface_set_state(w, e->fe_part, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->part, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->coupling, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->made_up, 4, x, v), STALE);
    REFUSED(demfem_host_surface_set_state(w, e->host, 3, x, v), IA);
    REFUSED(demfem_host_surface_set_state(w, e->host, -1, x, v), IA);
    REFUSED(demfem_host_surface_set_state(w, e->host, 4, NULL, v), IA);
    x[4] = qnan;
    REFUSED(demfem_host_surface_set_state(w, e->host, 4, x, v), IA);
    x[4] = plate_x[4];
    v[7] = qnan;
    REFUSED(demfem_host_surface_set_state(w, e->host, 4, x, v), IA);
    v[7] = 0.0;
    ACCEPTED(demfem_host_surface_set_state(w, e->host, 4, x, NULL));
    REFUSED(demfem_host_surface_forces(w, 0, 4, buf, NULL), IA);
    REFUSED(demfem_host_surface_forces(w, e->fe_part, 4, buf, NULL), STALE);
    REFUSED(demfem_host_surface_forces(w, e->made_up, 4, buf, NULL), STALE);
    REFUSED(demfem_host_surface_forces(w, e->host, 5, buf, NULL), IA);
    REFUSED(demfem_host_surface_forces(w, e->host, 4, NULL, buf), IA);
    ACCEPTED(demfem_host_surface_forces(w, e->host, 4, buf, buf + 12));
  }

  /* Sphere arrays (2 spheres). */
  REFUSED(demfem_particles_get(w, 99, 0, 2, buf, 3), IA);
  REFUSED(demfem_particles_get(w, -1, 0, 2, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_ID, 0, 2, buf, 1), IA); /* through get_ids */
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, -1, 1, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, -1, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 1, 2, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 3, buf, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, NULL, 3), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, buf, 2), IA);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_RADIUS, 0, 2, buf, 0), IA);
  ACCEPTED(demfem_particles_get(w, DEMFEM_FIELD_RADIUS, 0, 2, buf, 1));
  REFUSED(demfem_particles_get_ids(w, 0, 2, NULL), IA);
  REFUSED(demfem_particles_get_ids(w, -1, 1, ibuf), IA);
  REFUSED(demfem_particles_get_ids(w, 0, 3, ibuf), IA);
  {
    double x[6];
    ACCEPTED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3));
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_RADIUS, 0, 2, buf, 1), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_MASS, 0, 2, buf, 1), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_FORCE, 0, 2, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_ID, 0, 2, buf, 1), IA);
    REFUSED(demfem_particles_set(w, 99, 0, 2, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 1, 2, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, -1, x, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 2, NULL, 3), IA);
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 2, x, 2), IA);
    x[4] = qnan;
    REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3), IA);
    /* A refused set wrote nothing: no NaN came in. */
    ACCEPTED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 2, x, 3));
    CHECK(isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]) && isfinite(x[3]) && isfinite(x[4]) &&
          isfinite(x[5]));
  }
  REFUSED(demfem_particles_view(w, DEMFEM_FIELD_POSITION, NULL), IA);
  REFUSED(demfem_particles_view(w, 99, &view), IA);
  REFUSED(demfem_particles_view(w, DEMFEM_FIELD_MASS, &view), IA); /* by copy only */

  /* FE node arrays. */
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_RADIUS, 0, 1, buf, 1), IA);           /* spheres only */
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_ANGULAR_VELOCITY, 0, 1, buf, 3), IA); /* spheres only */
  REFUSED(demfem_fe_nodes_get(w, 99, 0, 1, buf, 3), IA);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, NULL, 3), IA);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 2), IA);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, -1, 1, buf, 3), IA);
  if (fe_count >= 0 && fe_count < 20)
    REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, fe_count + 1, buf, 3), IA);
  ACCEPTED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 3));
  REFUSED(demfem_fe_nodes_get_ids(w, 0, 1, NULL), IA);
  REFUSED(demfem_fe_nodes_get_ids(w, -1, 1, ibuf), IA);
  if (fe_count >= 0 && fe_count < 8) REFUSED(demfem_fe_nodes_get_ids(w, 0, fe_count + 1, ibuf), IA);
  /* FE nodes keep the order they were defined in: 501..504 first, and
   * they are fixed (SPC on every dof), so exactly where they started. */
  if (fe_count >= 4) {
    int64_t k;
    ACCEPTED(demfem_fe_nodes_get_ids(w, 0, 4, ibuf));
    ACCEPTED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 4, buf, 3));
    for (k = 0; k < 4; ++k) CHECK_EQ_I64(ibuf[k], fe_ids[k]);
    for (k = 0; k < 12; ++k) CHECK(buf[k] == fe_x[k]);
  }
  REFUSED(demfem_fe_nodes_view(w, DEMFEM_FIELD_RADIUS, &view), IA);
  REFUSED(demfem_fe_nodes_view(w, DEMFEM_FIELD_POSITION, NULL), IA);

  /* Output. */
  REFUSED(demfem_output_open(w, NULL), IA);
  REFUSED_ANY(demfem_output_write(w)); /* nothing is open */

  /* Callbacks: a NULL one is a removal, accepted. */
  ACCEPTED(demfem_world_set_host_callback(w, NULL, NULL));
}

int main(void) {
  entities e;
  demfem_world* w;
  double t0 = -1.0, t1 = -1.0;
  int64_t steps = -1;

  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  /* The running refusals on the model of the building tests, whose stale
   * ids come from a second world and a destroyed one. */
  memset(&e, 0, sizeof e);
  w = build_main(&e);
  other_worlds(&e);
  REQUIRE_OK(demfem_world_initialize(w));
  CHECK_STATUS(demfem_world_time(w, &t0), OK);
  running_refusals(w, &e);
  CHECK_STATUS(demfem_world_step(w, 10), OK);
  CHECK_STATUS(demfem_world_time(w, &t1), OK);
  CHECK(t1 > t0);
  CHECK_STATUS(demfem_world_steps(w, &steps), OK);
  CHECK(steps >= 10);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w), OK);
  CHECK_STATUS(demfem_world_destroy(e.other_world), OK);
  return check_summary();
}
