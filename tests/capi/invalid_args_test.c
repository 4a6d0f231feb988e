/*
 * invalid_args_test.c - every function refuses what the header says it
 * refuses, says why, and leaves the world usable.
 *
 * The header's rules:
 *   NULL, a wrong count or size, a NaN        DEMFEM_STATUS_INVALID_ARGUMENT
 *   an id of another kind, world or a
 *   destroyed world (and one never issued)    DEMFEM_STATUS_STALE_ID
 *   a building call while running, or the
 *   reverse                                   DEMFEM_STATUS_WRONG_PHASE
 * After each refusal the world's message (demfem_world_last_error) is
 * non-empty and the same as the thread's (demfem_last_error), and a valid
 * call on the same world succeeds: a building one (a curve) in the building
 * phase, a step while running.
 *
 * Where the header leaves the code open, a check accepts two codes and says
 * so: a value out of its range (a negative radius, a zero normal) is
 * INVALID_ARGUMENT or INVALID_INPUT ("the model is invalid (definition
 * values)"), and a 0 id where one is required (0 means "none") is
 * INVALID_ARGUMENT or STALE_ID.
 */
#include "invalid_args.h"

/* 3. The building phase: bad definitions and stale ids ------------------- */

static void building_dem_refusals(demfem_world* w, const entities* e) {
  const double qnan = NAN;
  demfem_id id = 0;
  g_world = w;
  g_running = 0;

  /* All ids distinct and non-zero, and part_find gives the part back. */
  {
    const demfem_id all[] = {e->material, e->part, e->curve, e->wall, e->fe_part, e->coupling, e->host};
    size_t i, j;
    for (i = 0; i < sizeof all / sizeof all[0]; ++i) {
      CHECK(all[i] != 0);
      for (j = 0; j < i; ++j) CHECK(all[i] != all[j]);
    }
    CHECK_STATUS(demfem_part_find(w, 5, &id), OK);
    CHECK(id == e->part);
  }

  /* material_add */
  {
    demfem_material_def d = valid_material();
    BIGGER(demfem_material_def, valid_material());
    REFUSED(demfem_material_add(w, NULL, &id), IA);
    REFUSED(demfem_material_add(w, &d, NULL), IA);
    REFUSED(demfem_material_add(w, &big_demfem_material_def.def, &id), IA);
    d.density = qnan;
    REFUSED(demfem_material_add(w, &d, &id), IA);
    d = valid_material();
    d.youngs = qnan;
    REFUSED(demfem_material_add(w, &d, &id), IA);
    d = valid_material();
    d.density = -2500.0;
    REFUSED(demfem_material_add(w, &d, &id), IA);
    d = valid_material();
    d.poisson = 0.5;
    REFUSED(demfem_material_add(w, &d, &id), IA);
  }

  /* part_find */
  REFUSED(demfem_part_find(w, 5, NULL), IA);
  REFUSED_ANY(demfem_part_find(w, 77, &id)); /* no such PID */

  /* part_add */
  {
    demfem_part_def d;
    demfem_part_def_default(&d);
    d.material = e->material;
    {
      BIGGER(demfem_part_def, d);
      REFUSED(demfem_part_add(w, &big_demfem_part_def.def, &id), IA);
    }
    REFUSED(demfem_part_add(w, NULL, &id), IA);
    REFUSED(demfem_part_add(w, &d, NULL), IA);
    d.material = 0;
    REFUSED(demfem_part_add(w, &d, &id), IA);
    d.material = e->part; /* wrong kind */
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->curve;
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->other_material; /* another world's */
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->dead_material; /* a destroyed world's */
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->made_up;
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->material + 1000;
    REFUSED(demfem_part_add(w, &d, &id), STALE);
    d.material = e->material;
    d.id = 5; /* the PID is taken */
    REFUSED(demfem_part_add(w, &d, &id), IA);
  }

  /* particles_add */
  {
    double x[3] = {0.0, 0.02, 0.01}, r[1] = {1.0e-3}, v[3] = {0.0, 0.0, 0.0};
    const int64_t taken[1] = {1}, negative[1] = {-3};
    REFUSED(demfem_particles_add(w, 0, 1, x, r, NULL, NULL), IA);
    REFUSED(demfem_particles_add(w, e->material, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->fe_part, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->host, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->other_part, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->dead_part, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->made_up, 1, x, r, NULL, NULL), STALE);
    REFUSED(demfem_particles_add(w, e->part, -1, x, r, NULL, NULL), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, NULL, r, NULL, NULL), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, x, NULL, NULL, NULL), IA);
    x[1] = qnan;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    x[1] = 0.02;
    r[0] = qnan;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    r[0] = -1.0e-3;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    r[0] = 0.0;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, NULL), IA);
    r[0] = 1.0e-3;
    v[2] = qnan;
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, v, NULL), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, taken), IA);
    REFUSED(demfem_particles_add(w, e->part, 1, x, r, NULL, negative), IA);
  }

  /* contact_set */
  {
    demfem_contact_def d;
    demfem_contact_def_default(&d);
    {
      BIGGER(demfem_contact_def, d);
      REFUSED(demfem_contact_set(w, &big_demfem_contact_def.def), IA);
    }
    REFUSED(demfem_contact_set(w, NULL), IA);
    d.ndamp = qnan;
    REFUSED(demfem_contact_set(w, &d), IA);
    demfem_contact_def_default(&d);
    d.fric = qnan;
    REFUSED(demfem_contact_set(w, &d), IA);
    demfem_contact_def_default(&d);
    d.normal_law = 7;
    REFUSED(demfem_contact_set(w, &d), IA);
    demfem_contact_def_default(&d);
    d.capillary = 1;
    d.gamma = qnan;
    REFUSED(demfem_contact_set(w, &d), IA);
    /* An older caller's struct, up to the friction: the rest keep their defaults. */
    demfem_contact_def_default(&d);
    d.size = (int64_t)offsetof(demfem_contact_def, fricr);
    ACCEPTED(demfem_contact_set(w, &d));
  }

  /* control_set */
  {
    demfem_control_def d = valid_control();
    BIGGER(demfem_control_def, valid_control());
    REFUSED(demfem_control_set(w, &big_demfem_control_def.def), IA);
    REFUSED(demfem_control_set(w, NULL), IA);
    d.gravity[1] = qnan;
    REFUSED(demfem_control_set(w, &d), IA);
    d = valid_control();
    d.dtinit = qnan;
    REFUSED(demfem_control_set(w, &d), IA);
    d = valid_control();
    d.end_time = qnan;
    REFUSED(demfem_control_set(w, &d), IA);
    d = valid_control();
    d.dtinit = -1.0e-5;
    REFUSED(demfem_control_set(w, &d), IA);
  }

  /* body_load_add */
  REFUSED(demfem_body_load_add(w, 3, 0, 1.0), IA);
  REFUSED(demfem_body_load_add(w, -1, 0, 1.0), IA);
  REFUSED(demfem_body_load_add(w, 0, 0, qnan), IA);
  REFUSED(demfem_body_load_add(w, 0, e->material, 1.0), STALE); /* not a curve */
  REFUSED(demfem_body_load_add(w, 0, e->made_up, 1.0), STALE);
  ACCEPTED(demfem_body_load_add(w, 0, e->curve, 0.0));

  /* domain_set */
  {
    demfem_domain_def d = valid_domain();
    BIGGER(demfem_domain_def, valid_domain());
    REFUSED(demfem_domain_set(w, &big_demfem_domain_def.def), IA);
    REFUSED(demfem_domain_set(w, NULL), IA);
    d.lo[1] = qnan;
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    d.hi[2] = qnan;
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    d.hi[0] = d.lo[0]; /* an empty box */
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    d.periodic[1] = 2;
    REFUSED(demfem_domain_set(w, &d), IA);
    d = valid_domain();
    ACCEPTED(demfem_domain_set(w, &d));
  }

  /* wall_add */
  {
    demfem_wall_def d = valid_wall();
    BIGGER(demfem_wall_def, valid_wall());
    REFUSED(demfem_wall_add(w, &big_demfem_wall_def.def, &id), IA);
    REFUSED(demfem_wall_add(w, NULL, &id), IA);
    REFUSED(demfem_wall_add(w, &d, NULL), IA);
    d.point[0] = qnan;
    REFUSED(demfem_wall_add(w, &d, &id), IA);
    d = valid_wall();
    d.fric = qnan;
    REFUSED(demfem_wall_add(w, &d, &id), IA);
    d = valid_wall();
    d.normal[2] = 0.0;
    REFUSED(demfem_wall_add(w, &d, &id), IA);
    /* An older caller's struct without FRIC. */
    d = valid_wall();
    d.point[2] = -1.0;
    d.size = (int64_t)offsetof(demfem_wall_def, fric);
    ACCEPTED(demfem_wall_add(w, &d, &id));
  }

  /* curve_add */
  {
    double a[2] = {0.0, 1.0}, o[2] = {1.0, 1.0};
    REFUSED(demfem_curve_add(w, -1, a, o, &id), IA);
    REFUSED(demfem_curve_add(w, 0, a, o, &id), IA);
    REFUSED(demfem_curve_add(w, 2, NULL, o, &id), IA);
    REFUSED(demfem_curve_add(w, 2, a, NULL, &id), IA);
    REFUSED(demfem_curve_add(w, 2, a, o, NULL), IA);
    o[1] = qnan;
    REFUSED(demfem_curve_add(w, 2, a, o, &id), IA);
    o[1] = 1.0;
    a[1] = qnan;
    REFUSED(demfem_curve_add(w, 2, a, o, &id), IA);
    a[1] = 0.0; /* not strictly increasing */
    REFUSED(demfem_curve_add(w, 2, a, o, &id), IA);
  }
}

/* The refusals of the FE, coupling and host surface calls. */
static void building_fe_refusals(demfem_world* w, const entities* e) {
  const double qnan = NAN;
  demfem_id id = 0;
  g_world = w;
  g_running = 0;

  /* fe_part_add */
  {
    demfem_fe_part_def d = valid_fe_part();
    BIGGER(demfem_fe_part_def, valid_fe_part());
    REFUSED(demfem_fe_part_add(w, &big_demfem_fe_part_def.def, &id), IA);
    REFUSED(demfem_fe_part_add(w, NULL, &id), IA);
    REFUSED(demfem_fe_part_add(w, &d, NULL), IA);
    d.thickness = qnan;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.density = qnan;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.youngs = qnan;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.thickness = -0.01;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.material = 3;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
    d = valid_fe_part();
    d.formulation = 99;
    REFUSED(demfem_fe_part_add(w, &d, &id), IA);
  }

  /* fe_nodes_add */
  {
    int64_t ids[1] = {601};
    double x[3] = {0.0, 0.0, -0.5}, v[3] = {0.0, 0.0, 0.0};
    REFUSED(demfem_fe_nodes_add(w, -1, ids, x, NULL), IA);
    REFUSED(demfem_fe_nodes_add(w, 1, NULL, x, NULL), IA);
    REFUSED(demfem_fe_nodes_add(w, 1, ids, NULL, NULL), IA);
    x[0] = qnan;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
    x[0] = 0.0;
    v[1] = qnan;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, v), IA);
    ids[0] = 501; /* taken */
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
    ids[0] = 0;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
    ids[0] = -7;
    REFUSED(demfem_fe_nodes_add(w, 1, ids, x, NULL), IA);
  }

  /* fe_shells_add */
  REFUSED(demfem_fe_shells_add(w, 0, 1, fe_shell, NULL), IA);
  REFUSED(demfem_fe_shells_add(w, e->part, 1, fe_shell, NULL), STALE); /* a sphere part */
  REFUSED(demfem_fe_shells_add(w, e->material, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->host, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->made_up, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->other_part, 1, fe_shell, NULL), STALE);
  REFUSED(demfem_fe_shells_add(w, e->fe_part, -1, fe_shell, NULL), IA);
  REFUSED(demfem_fe_shells_add(w, e->fe_part, 1, NULL, NULL), IA);

  /* fe_spc_add */
  REFUSED(demfem_fe_spc_add(w, -1, fe_ids, 7), IA);
  REFUSED(demfem_fe_spc_add(w, 4, NULL, 7), IA);
  REFUSED(demfem_fe_spc_add(w, 4, fe_ids, 64), IA);
  REFUSED(demfem_fe_spc_add(w, 4, fe_ids, -1), IA);

  /* fe_load_add (dof 1-3 forces, 5-7 moments) */
  REFUSED(demfem_fe_load_add(w, 502, 0, 0, 1.0), IA);
  REFUSED(demfem_fe_load_add(w, 502, 4, 0, 1.0), IA);
  REFUSED(demfem_fe_load_add(w, 502, 8, 0, 1.0), IA);
  REFUSED(demfem_fe_load_add(w, 502, 1, 0, qnan), IA);
  REFUSED(demfem_fe_load_add(w, 502, 1, e->part, 1.0), STALE); /* not a curve */
  REFUSED(demfem_fe_load_add(w, 502, 1, e->made_up, 1.0), STALE);
  ACCEPTED(demfem_fe_load_add(w, 502, 3, e->curve, 0.0));

  /* fe_motion_add */
  {
    demfem_fe_motion_def d = valid_motion();
    BIGGER(demfem_fe_motion_def, valid_motion());
    REFUSED(demfem_fe_motion_add(w, &big_demfem_fe_motion_def.def), IA);
    REFUSED(demfem_fe_motion_add(w, NULL), IA);
    d.dof = 4;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.vad = 3;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.scale = qnan;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.birth = qnan;
    REFUSED(demfem_fe_motion_add(w, &d), IA);
    d = valid_motion();
    d.curve = e->wall; /* not a curve */
    REFUSED(demfem_fe_motion_add(w, &d), STALE);
    d = valid_motion();
    d.node_id = 0;
    d.part = e->part; /* a sphere part is no rigid FE part */
    REFUSED(demfem_fe_motion_add(w, &d), STALE);
    d.part = e->made_up;
    REFUSED(demfem_fe_motion_add(w, &d), STALE);
  }

  /* coupling_add */
  {
    demfem_coupling_def d, valid;
    demfem_coupling_def_default(&valid);
    valid.spheres = e->part;
    valid.surface = e->fe_part;
    {
      BIGGER(demfem_coupling_def, valid);
      REFUSED(demfem_coupling_add(w, &big_demfem_coupling_def.def, &id), IA);
    }
    d = valid;
    REFUSED(demfem_coupling_add(w, NULL, &id), IA);
    REFUSED(demfem_coupling_add(w, &d, NULL), IA);
    d.surface = 0;
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
    d.surface = e->part; /* a sphere part is no surface */
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.surface = e->host;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.surface = e->material;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.surface = e->made_up;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.spheres = e->fe_part; /* an FE part is no sphere part */
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d.spheres = e->other_part;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.belt_velocity[0] = e->material; /* not a curve */
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.belt_velocity[2] = e->made_up;
    REFUSED(demfem_coupling_add(w, &d, &id), STALE);
    d = valid;
    d.damp = qnan;
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
    d = valid;
    d.frics = qnan;
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
    d = valid;
    d.damp = 2.0; /* outside [0, 1] */
    REFUSED(demfem_coupling_add(w, &d, &id), IA);
  }

  /* host_surface_add */
  {
    demfem_host_surface_def d = valid_host(e->part);
    int64_t bad_quad[4] = {0, 1, 2, 4};
    double bad_x[12];
    {
      BIGGER(demfem_host_surface_def, valid_host(e->part));
      REFUSED(demfem_host_surface_add(w, &big_demfem_host_surface_def.def, &id), IA);
    }
    REFUSED(demfem_host_surface_add(w, NULL, &id), IA);
    REFUSED(demfem_host_surface_add(w, &d, NULL), IA);
    d.positions = NULL;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.connectivity = NULL;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.node_count = -1;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.element_count = -1;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.nodes_per_element = 5;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d.nodes_per_element = 2;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.connectivity = bad_quad; /* row 4 of 4 */
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    bad_quad[3] = -1;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    memcpy(bad_x, plate_x, sizeof bad_x);
    bad_x[5] = qnan;
    d.positions = bad_x;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->part);
    d.damp = qnan;
    REFUSED(demfem_host_surface_add(w, &d, &id), IA);
    d = valid_host(e->material);
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
    d = valid_host(e->fe_part);
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
    d = valid_host(e->dead_part);
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
    d = valid_host(e->part);
    d.belt_velocity[1] = e->part; /* not a curve */
    REFUSED(demfem_host_surface_add(w, &d, &id), STALE);
  }
}

/* 4. Calls that need a running world, made before initialize ------------- */

static void before_initialize(void) {
  demfem_world* w = NULL;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_control_def control = valid_control();
  demfem_host_surface_def host;
  demfem_id material, spheres, surface;
  demfem_view view;
  double buf[12];
  int64_t n, ibuf[2];
  char dir[1024];

  check_tmp_path(dir, sizeof dir, "invalid_args_before_initialize");
  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_material_add(w, &mat, &material));
  demfem_part_def_default(&part);
  part.material = material;
  REQUIRE_OK(demfem_part_add(w, &part, &spheres));
  REQUIRE_OK(demfem_particles_add(w, spheres, 2, sphere_x, sphere_r, NULL, NULL));
  REQUIRE_OK(demfem_control_set(w, &control));
  host = valid_host(spheres);
  REQUIRE_OK(demfem_host_surface_add(w, &host, &surface));

  g_world = w;
  g_running = 0;
  REFUSED(demfem_world_step(w, 1), WP);
  REFUSED(demfem_world_step_to(w, 1.0e-4, NULL), WP);
  REFUSED(demfem_world_run(w, dir), WP);
  REFUSED(demfem_world_advance(w, 1.0e-5, &n), WP);
  REFUSED(demfem_host_surface_set_state(w, surface, 4, plate_x, NULL), WP);
  REFUSED(demfem_host_surface_forces(w, surface, 4, buf, NULL), WP);
  REFUSED(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 3), WP);
  REFUSED(demfem_particles_get_ids(w, 0, 1, ibuf), WP);
  REFUSED(demfem_particles_set(w, DEMFEM_FIELD_POSITION, 0, 1, sphere_x, 3), WP);
  REFUSED(demfem_particles_view(w, DEMFEM_FIELD_POSITION, &view), WP);
  REFUSED(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 1, buf, 3), WP);
  REFUSED(demfem_fe_nodes_get_ids(w, 0, 1, ibuf), WP);
  REFUSED(demfem_fe_nodes_view(w, DEMFEM_FIELD_POSITION, &view), WP);
  REFUSED(demfem_output_open(w, dir), WP);
  REFUSED(demfem_output_write(w), WP);
  /* Still building, and it builds. */
  CHECK_STATUS(demfem_world_initialize(w), OK);
  g_running = 1;
  CHECK_STATUS(demfem_world_step(w, 2), OK);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w), OK);
}

/* 5. A failed initialize leaves the world building ----------------------- */

static void failed_initialize(void) {
  demfem_world* w = NULL;
  demfem_material_def mat = valid_material();
  demfem_part_def part;
  demfem_control_def control = valid_control();
  demfem_wall_def wall = valid_wall();
  demfem_id material, spheres, id;
  const double behind[3] = {0.0, 0.0, -0.01}; /* behind the floor z = 0 */

  REQUIRE_OK(demfem_world_create(NULL, &w));
  REQUIRE_OK(demfem_material_add(w, &mat, &material));
  demfem_part_def_default(&part);
  part.material = material;
  REQUIRE_OK(demfem_part_add(w, &part, &spheres));
  REQUIRE_OK(demfem_particles_add(w, spheres, 1, behind, sphere_r, NULL, NULL));
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_wall_add(w, &wall, &id));
  g_world = w;
  g_running = 0; /* the check after it is a building call: it must work */
  REFUSED(demfem_world_initialize(w), II);
  REFUSED(demfem_world_step(w, 1), WP);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w), OK);
}

int main(void) {
  entities e;
  demfem_world* w;

  REQUIRE_OK(DEMFEM_CHECK_VERSION());
  memset(&e, 0, sizeof e);
  w = build_main(&e);
  other_worlds(&e);
  building_dem_refusals(w, &e);
  building_fe_refusals(w, &e);
  before_initialize();
  failed_initialize();

  /* The world of the building refusals survived all of them: nothing
   * refused was half added, so it initializes and runs. */
  g_world = w;
  g_running = 0;
  CHECK_STATUS(demfem_world_initialize(w), OK);
  g_world = NULL;
  CHECK_STATUS(demfem_world_destroy(w), OK);

  CHECK_STATUS(demfem_world_destroy(e.other_world), OK);
  return check_summary();
}
