/*
 * host_coupling.c - a small host FE program that drives demfem through its C
 * API: a rigid plate (the host's surface mesh, 4 x 4 quads) is pushed at
 * constant speed into a bed of spheres, with the push cycle
 *   set_state(x(t+H), v(t+H)) -> advance(H) -> forces
 * each host step H, and prints the plate's displacement against the contact
 * force on it (the force-displacement curve of a plate-load test).
 *
 * Plain C99 against the installed library only:
 *   cc host_coupling.c $(pkg-config --cflags --libs demfem) -o host_coupling
 * Usage: host_coupling [output.csv]   (the curve also goes to stdout)
 */
#include <demfem/demfem.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Stops the program with the library's message on any failure. */
#define CALL(world, call)                                                                          \
  do {                                                                                             \
    demfem_status status_ = (call);                                                                \
    if (status_ != DEMFEM_STATUS_OK) {                                                             \
      fprintf(stderr, "host_coupling: %s failed: %s: %s\n", #call, demfem_status_message(status_), \
              demfem_world_last_error(world));                                                     \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

enum { NX = 10, NY = 10, NZ = 4, SPHERES = NX * NY * NZ, PLATE_N = 5, PLATE_NODES = PLATE_N * PLATE_N };

static const double radius = 0.002;     /* m */
static const double box = 0.044;        /* the bed's square box side, m */
static const double plate_side = 0.036; /* m */
static const double plate_speed = 0.05; /* m/s, downward */
static const double settle_time = 0.15; /* s: the bed comes to rest before the plate moves */
static const double push_depth = 0.003; /* m below first contact */

/* A reproducible jitter so the bed is not a perfect lattice. */
static double jitter(unsigned* state) {
  *state = *state * 1103515245u + 12345u;
  return ((*state >> 8) & 0xffff) / 65535.0 - 0.5;
}

int main(int argc, char** argv) {
  FILE* csv = argc > 1 ? fopen(argv[1], "w") : NULL;
  if (argc > 1 && !csv) {
    fprintf(stderr, "host_coupling: cannot write %s\n", argv[1]);
    return 1;
  }
  if (DEMFEM_CHECK_VERSION() != DEMFEM_STATUS_OK) {
    fprintf(stderr, "host_coupling: %s\n", demfem_last_error());
    return 1;
  }
  demfem_world* world = NULL;
  CALL(NULL, demfem_world_create(NULL, &world));

  /* The spheres: glass beads, 4 layers in a box of planar walls. */
  demfem_material_def mat;
  demfem_material_def_default(&mat);
  mat.density = 2500.0;
  mat.youngs = 1.0e8;
  mat.poisson = 0.25;
  demfem_id material, part;
  CALL(world, demfem_material_add(world, &mat, &material));
  demfem_part_def pd;
  demfem_part_def_default(&pd);
  pd.material = material;
  CALL(world, demfem_part_add(world, &pd, &part));

  static double x[3 * SPHERES], r[SPHERES];
  unsigned seed = 12345u;
  const double pitch = box / NX;
  for (int k = 0, i = 0; k < NZ; ++k)
    for (int j = 0; j < NY; ++j)
      for (int l = 0; l < NX; ++l, ++i) {
        x[3 * i] = (l + 0.5) * pitch + 0.1 * radius * jitter(&seed);
        x[3 * i + 1] = (j + 0.5) * pitch + 0.1 * radius * jitter(&seed);
        x[3 * i + 2] = radius + k * 2.2 * radius;
        r[i] = radius * (1.0 + 0.05 * jitter(&seed));
      }
  CALL(world, demfem_particles_add(world, part, SPHERES, x, r, NULL, NULL));

  demfem_contact_def contact;
  demfem_contact_def_default(&contact);
  contact.ndamp = 0.3;
  contact.tdamp = 0.3;
  contact.fric = 0.4;
  CALL(world, demfem_contact_set(world, &contact));

  demfem_control_def control;
  demfem_control_def_default(&control);
  control.gravity[2] = -9.81;
  CALL(world, demfem_control_set(world, &control));

  const double walls[5][6] = {{0, 0, 0, 0, 0, 1},
                              {0, 0, 0, 1, 0, 0},
                              {box, 0, 0, -1, 0, 0},
                              {0, 0, 0, 0, 1, 0},
                              {0, box, 0, 0, -1, 0}};
  for (int k = 0; k < 5; ++k) {
    demfem_wall_def wd;
    demfem_wall_def_default(&wd);
    for (int c = 0; c < 3; ++c) {
      wd.point[c] = walls[k][c];
      wd.normal[c] = walls[k][3 + c];
    }
    wd.fric = 0.4;
    demfem_id wall;
    CALL(world, demfem_wall_add(world, &wd, &wall));
  }

  /* The host's plate: 5 x 5 nodes, 4 x 4 quads, starting above the bed. */
  const double z_start = 2.0 * radius + (NZ - 1) * 2.2 * radius + 0.5 * radius;
  static double plate_x[3 * PLATE_NODES], plate_v[3 * PLATE_NODES], plate_f[3 * PLATE_NODES];
  int64_t quads[4 * (PLATE_N - 1) * (PLATE_N - 1)];
  for (int j = 0; j < PLATE_N; ++j)
    for (int i = 0; i < PLATE_N; ++i) {
      const int n = j * PLATE_N + i;
      plate_x[3 * n] = 0.5 * (box - plate_side) + plate_side * i / (PLATE_N - 1);
      plate_x[3 * n + 1] = 0.5 * (box - plate_side) + plate_side * j / (PLATE_N - 1);
      plate_x[3 * n + 2] = z_start;
    }
  for (int j = 0, e = 0; j < PLATE_N - 1; ++j)
    for (int i = 0; i < PLATE_N - 1; ++i, ++e) {
      const int64_t n0 = j * PLATE_N + i;
      quads[4 * e] = n0; /* counter-clockwise seen from above */
      quads[4 * e + 1] = n0 + 1;
      quads[4 * e + 2] = n0 + 1 + PLATE_N;
      quads[4 * e + 3] = n0 + PLATE_N;
    }
  demfem_host_surface_def sd;
  demfem_host_surface_def_default(&sd);
  sd.node_count = PLATE_NODES;
  sd.positions = plate_x;
  sd.element_count = (PLATE_N - 1) * (PLATE_N - 1);
  sd.nodes_per_element = 4;
  sd.connectivity = quads;
  sd.frics = 0.4;
  sd.damp = 0.3;
  demfem_id plate;
  CALL(world, demfem_host_surface_add(world, &sd, &plate));

  CALL(world, demfem_world_initialize(world));
  double dt;
  CALL(world, demfem_world_time_step(world, &dt));
  /* The host's own step: 5.5 demfem steps, so demfem sub-cycles 6. */
  const double host_dt = 5.5 * dt;

  /* The bed settles with the plate held still above it. */
  CALL(world, demfem_world_step_to(world, settle_time, NULL));

  printf("# demfem %s, %d spheres, host step %.3e s (demfem step %.3e s)\n", demfem_version(), SPHERES,
         host_dt, dt);
  printf("# displacement_mm force_N substeps\n");
  if (csv) fprintf(csv, "displacement_m,force_N\n");
  double displacement = 0.0, force = 0.0, touch = -1.0;
  for (int64_t step = 0; touch < 0.0 || displacement < touch + push_depth; ++step) {
    displacement = plate_speed * host_dt * (double)(step + 1);
    for (int n = 0; n < PLATE_NODES; ++n) {
      plate_x[3 * n + 2] = z_start - displacement;
      plate_v[3 * n] = plate_v[3 * n + 1] = 0.0;
      plate_v[3 * n + 2] = -plate_speed;
    }
    int64_t substeps = 0;
    CALL(world, demfem_host_surface_set_state(world, plate, PLATE_NODES, plate_x, plate_v));
    CALL(world, demfem_world_advance(world, host_dt, &substeps));
    CALL(world, demfem_host_surface_forces(world, plate, PLATE_NODES, plate_f, NULL));
    /* The spheres push the plate up: the reaction the host's press feels. */
    force = 0.0;
    for (int n = 0; n < PLATE_NODES; ++n) force += plate_f[3 * n + 2];
    if (touch < 0.0 && force > 0.0) touch = displacement;
    if (step % 20 == 0) {
      printf("%10.4f %12.6f %3lld\n", 1e3 * displacement, force, (long long)substeps);
      if (csv) fprintf(csv, "%.9e,%.9e\n", displacement, force);
    }
  }
  printf("# first contact at %.4f mm, force %.6f N at %.4f mm\n", 1e3 * touch, force, 1e3 * displacement);
  if (csv) fclose(csv);
  CALL(world, demfem_world_destroy(world));
  /* A press that felt nothing means the coupling did not work. */
  return force > 0.0 ? 0 : 2;
}
