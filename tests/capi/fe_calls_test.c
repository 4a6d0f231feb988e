/* The C API's FE calls beyond nodes and shells: rigid-part constraints
 * (CON1, CON2), segment pressures, global damping, rigid shapes and the
 * visco-elastic membrane material, with valid and invalid arguments, and
 * what they do: a fixed rigid plate stays put under gravity, a free one
 * pushed by a pressure p on area A gains p A t / m, and a sphere rests on a
 * box shape at its top face. */
#include <math.h>
#include <stdio.h>

#include "check.h"

static const double kRho = 7850.0, kT = 0.002, kG = 9.81;

/* A 0.1 x 0.1 m rigid plate of one quad (nodes 1-4) at height z. */
static demfem_id plate(demfem_world* w, int64_t first_node, double z, int32_t con) {
  demfem_fe_part_def d;
  demfem_id part = 0;
  const int64_t ids[4] = {first_node, first_node + 1, first_node + 2, first_node + 3};
  const double x[12] = {0, 0, z, 0.1, 0, z, 0.1, 0.1, z, 0, 0.1, z};
  const int64_t quad[4] = {first_node, first_node + 1, first_node + 2, first_node + 3};
  REQUIRE_OK(demfem_fe_part_def_default(&d));
  CHECK(d.ihq == 4 && d.qm == 0.1 && d.con1 == 0);
  d.material = DEMFEM_FE_RIGID;
  d.density = kRho;
  d.youngs = 2e11;
  d.thickness = kT;
  d.con1 = d.con2 = con;
  REQUIRE_OK(demfem_fe_part_add(w, &d, &part));
  REQUIRE_OK(demfem_fe_nodes_add(w, 4, ids, x, NULL));
  REQUIRE_OK(demfem_fe_shells_add(w, part, 1, quad, NULL));
  return part;
}

static void refusals(void) {
  demfem_world* w = NULL;
  demfem_fe_part_def d;
  demfem_rigid_shape_def sd;
  demfem_control_def control;
  demfem_id part, elastic, id;
  const int64_t bad_nodes[4] = {1, 2, 3, 99};
  REQUIRE_OK(demfem_world_create(NULL, &w));
  part = plate(w, 1, 0.0, 7);
  REQUIRE_OK(demfem_fe_part_def_default(&d));
  d.density = kRho;
  d.youngs = 2e11;
  d.thickness = kT;
  d.con1 = 3;
  CHECK_STATUS(demfem_fe_part_add(w, &d, &id), DEMFEM_STATUS_INVALID_ARGUMENT); /* CON1 on an elastic part */
  d.con1 = 0;
  d.ihq = 6;
  CHECK_STATUS(demfem_fe_part_add(w, &d, &id), DEMFEM_STATUS_INVALID_ARGUMENT);
  d.ihq = 4;
  REQUIRE_OK(demfem_fe_part_add(w, &d, &elastic));
  d.material = DEMFEM_FE_VISCOELASTIC;
  d.bulk = 1e6;
  d.g0 = 1e5;
  d.gi = 2e5; /* above G0 */
  d.formulation = DEMFEM_SHELL_MEMBRANE;
  CHECK_STATUS(demfem_fe_part_add(w, &d, &id), DEMFEM_STATUS_INVALID_ARGUMENT);
  d.gi = 5e4;
  d.formulation = DEMFEM_SHELL_BELYTSCHKO_TSAY;
  CHECK_STATUS(demfem_fe_part_add(w, &d, &id), DEMFEM_STATUS_INVALID_ARGUMENT);
  d.formulation = DEMFEM_SHELL_MEMBRANE;
  CHECK_STATUS(demfem_fe_part_add(w, &d, &id), DEMFEM_STATUS_OK);

  CHECK_STATUS(demfem_fe_pressure_add(w, 1, bad_nodes, 0, 1.0, 0.0), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_fe_pressure_add(w, 1, NULL, 0, 1.0, 0.0), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_fe_pressure_add(w, -1, bad_nodes, 0, 1.0, 0.0), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_fe_pressure_add(w, 1, bad_nodes, part, 1.0, 0.0), DEMFEM_STATUS_STALE_ID);
  CHECK_STATUS(demfem_fe_pressure_add(w, 0, NULL, 0, NAN, 0.0), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_fe_damping_set(w, -1.0, 0), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_fe_damping_set(NULL, 1.0, 0), DEMFEM_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(demfem_fe_damping_set(w, 1.0, 0), DEMFEM_STATUS_OK);

  REQUIRE_OK(demfem_rigid_shape_def_default(&sd));
  CHECK(sd.kind == DEMFEM_SHAPE_BOX && sd.axis_z[2] == 1.0 && sd.axis_x[0] == 1.0);
  sd.part = elastic;
  sd.lengths[0] = sd.lengths[1] = sd.lengths[2] = 0.05;
  CHECK_STATUS(demfem_rigid_shape_add(w, &sd), DEMFEM_STATUS_INVALID_ARGUMENT); /* not rigid */
  sd.part = part;
  sd.lengths[2] = 0.0;
  CHECK_STATUS(demfem_rigid_shape_add(w, &sd), DEMFEM_STATUS_INVALID_ARGUMENT);
  sd.lengths[2] = 0.05;
  sd.axis_x[0] = 0.0;
  sd.axis_x[2] = 1.0; /* along z */
  CHECK_STATUS(demfem_rigid_shape_add(w, &sd), DEMFEM_STATUS_INVALID_ARGUMENT);
  sd.axis_x[0] = 1.0;
  sd.kind = 3;
  CHECK_STATUS(demfem_rigid_shape_add(w, &sd), DEMFEM_STATUS_INVALID_ARGUMENT);
  sd.kind = DEMFEM_SHAPE_CYLINDER;
  CHECK_STATUS(demfem_rigid_shape_add(w, &sd), DEMFEM_STATUS_OK);
  /* Only rigid parts and parts without elements: nothing limits the step. */
  CHECK_STATUS(demfem_world_initialize(w), DEMFEM_STATUS_INVALID_INPUT);
  REQUIRE_OK(demfem_control_def_default(&control));
  control.dtinit = 1e-4;
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_world_initialize(w));
  CHECK_STATUS(demfem_fe_damping_set(w, 1.0, 0), DEMFEM_STATUS_WRONG_PHASE);
  CHECK_STATUS(demfem_rigid_shape_add(w, &sd), DEMFEM_STATUS_WRONG_PHASE);
  REQUIRE_OK(demfem_world_destroy(w));
}

static void fixed_and_pushed(void) {
  /* Plate 1 fixed (CON1 = CON2 = 7) under gravity; plate 2 free under
   * gravity and pushed up by a pressure 2 rho t g: net acceleration +g. */
  demfem_world* w = NULL;
  demfem_control_def control;
  const int64_t seg[4] = {5, 6, 7, 8};
  double x[3 * 8], t = 0.0;
  const double p = 2.0 * kRho * kT * kG;
  REQUIRE_OK(demfem_world_create(NULL, &w));
  plate(w, 1, 0.0, 7);
  plate(w, 5, 1.0, 0);
  REQUIRE_OK(demfem_control_def_default(&control));
  control.dtinit = 1e-4;
  control.gravity[2] = -kG;
  REQUIRE_OK(demfem_control_set(w, &control));
  /* n1 -> n2 -> n3 turns about +z: a positive pressure pushes along -z, so
   * -p pushes the plate up. */
  REQUIRE_OK(demfem_fe_pressure_add(w, 1, seg, 0, -p, 0.0));
  REQUIRE_OK(demfem_world_initialize(w));
  REQUIRE_OK(demfem_world_step(w, 1000));
  REQUIRE_OK(demfem_world_time(w, &t));
  REQUIRE_OK(demfem_fe_nodes_get(w, DEMFEM_FIELD_POSITION, 0, 8, x, 3));
  CHECK(x[2] == 0.0 && x[11] == 0.0); /* the fixed plate did not move */
  /* The free plate: z = 1 + g t^2 / 2 (leapfrog is exact for a constant acceleration). */
  CHECK_NEAR(x[3 * 4 + 2], 1.0 + 0.5 * kG * t * t, 1e-9);
  REQUIRE_OK(demfem_world_destroy(w));
}

static void sphere_on_a_box(void) {
  /* A box shape 0.02 m tall on the fixed plate's part; a damped sphere
   * dropped on it rests with its centre r above the box's top. */
  demfem_world* w = NULL;
  demfem_id plate_part, spheres, coupling;
  demfem_rigid_shape_def sd;
  demfem_coupling_def cd;
  demfem_contact_def contact;
  demfem_control_def control;
  const double r = 0.005, x0[3] = {0.05, 0.05, 0.03}, radius[1] = {0.005};
  double x[3];
  REQUIRE_OK(demfem_world_create(NULL, &w));
  plate_part = plate(w, 1, 0.0, 7);
  REQUIRE_OK(demfem_rigid_shape_def_default(&sd));
  sd.part = plate_part;
  sd.centre[0] = sd.centre[1] = 0.05;
  sd.centre[2] = 0.01;
  sd.lengths[0] = sd.lengths[1] = 0.04;
  sd.lengths[2] = 0.02;
  REQUIRE_OK(demfem_rigid_shape_add(w, &sd));
  spheres = check_sphere_part(w, 2500.0, 1e7, 0.3, NULL);
  REQUIRE_OK(demfem_particles_add(w, spheres, 1, x0, radius, NULL, NULL));
  REQUIRE_OK(demfem_contact_def_default(&contact));
  REQUIRE_OK(demfem_contact_set(w, &contact));
  REQUIRE_OK(demfem_control_def_default(&control));
  control.gravity[2] = -kG;
  REQUIRE_OK(demfem_control_set(w, &control));
  REQUIRE_OK(demfem_coupling_def_default(&cd));
  cd.surface = plate_part;
  cd.damp = 0.7;
  REQUIRE_OK(demfem_coupling_add(w, &cd, &coupling));
  REQUIRE_OK(demfem_world_initialize(w));
  REQUIRE_OK(demfem_world_step_to(w, 0.5, NULL));
  REQUIRE_OK(demfem_particles_get(w, DEMFEM_FIELD_POSITION, 0, 1, x, 3));
  /* At rest the overlap is m g / k: under 1 % of r for this stiffness. */
  CHECK(x[2] < 0.02 + r && x[2] > 0.02 + 0.99 * r);
  REQUIRE_OK(demfem_world_destroy(w));
}

int main(void) {
  refusals();
  fixed_and_pushed();
  sphere_on_a_box();
  return check_summary();
}
