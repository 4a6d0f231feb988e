// Checks io/src/fem_keywords.cpp and fem_build.cpp: the FE sets, constraints,
// loads, prescribed motions, initial velocities, *DEMFEM_RIGID_SHAPE and a
// complete deck, with the errors naming file, line, keyword and id.
#include <gtest/gtest.h>

#include "io/deck_fem_support.hpp"

namespace demfem::io {
namespace {

// --- sets, constraints, loads -----------------------------------------------------

TEST(DeckFem, BoundarySpcNodeAndSet) {
  const fem::Model m =
      parse(with({"*SET_NODE_LIST", "4", "1,4", "*BOUNDARY_SPC_NODE", "2,0,1,0,1,0,0,1", "*BOUNDARY_SPC_SET",
                  "4,0,1,1,1", "*BOUNDARY_SPC_NODE", "4,0,0,0,0,1,1,1"}))
          .fem;
  ASSERT_EQ(m.constraints.size(), 3u);  // merged per node, in node order
  EXPECT_EQ(m.constraints[0].node, 0);
  EXPECT_EQ(m.constraints[0].fixed, 07u);
  EXPECT_EQ(m.constraints[1].node, 1);
  EXPECT_EQ(m.constraints[1].fixed, 1u | 4u | 32u);  // x, z, rz
  EXPECT_EQ(m.constraints[2].node, 3);
  EXPECT_EQ(m.constraints[2].fixed, 077u);
}

TEST(DeckFemErrors, SpcLocalAxesAndNonShellNode) {
  Lines lines = with({"*BOUNDARY_SPC_NODE", "2,3,1,1,1"});
  std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "2,3,1,1,1", "BOUNDARY_SPC_NODE"))) << msg;
  EXPECT_TRUE(contains(msg, "CID")) << msg;
  lines = with({"*NODE", "30,5,5,5", "*BOUNDARY_SPC_NODE", "30,0,1,1,1"});
  msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "30,0,1,1,1", "BOUNDARY_SPC_NODE"))) << msg;
  EXPECT_TRUE(contains(msg, "node 30 is not a shell node")) << msg;
  lines = with({"*BOUNDARY_SPC_SET", "9,0,1,1,1"});
  EXPECT_TRUE(contains(error_of(lines), "node set 9 is not defined")) << error_of(lines);
}

TEST(DeckFemErrors, SpcOnARigidNode) {
  const Lines lines = with({"*BOUNDARY_SPC_NODE", "12,0,1,1,1"}, rigid_plate());
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, "node 12 belongs to rigid part 2")) << msg;
}

TEST(DeckFem, LoadNodePointAndSet) {
  const world::WorldModel d =
      parse(with({"*DEFINE_CURVE", "5", "0,0", "1,1", "*SET_NODE_LIST", "4", "3,5", "*LOAD_NODE_POINT",
                  "2,3,5,-2.5", "4,6", "*LOAD_NODE_SET", "4,1,0,3.0"}));
  const fem::Model& m = d.fem;
  ASSERT_EQ(m.point_loads.size(), 4u);
  EXPECT_EQ(m.point_loads[0].node, 1);
  EXPECT_EQ(m.point_loads[0].dof, 3);
  EXPECT_EQ(m.point_loads[0].curve, 0);
  EXPECT_DOUBLE_EQ(m.point_loads[0].scale, -2.5);
  EXPECT_EQ(m.point_loads[1].node, 3);
  EXPECT_EQ(m.point_loads[1].dof, 6);
  EXPECT_EQ(m.point_loads[1].curve, -1);  // LCID 0: constant 1
  EXPECT_DOUBLE_EQ(m.point_loads[1].scale, 1.0);
  EXPECT_EQ(m.point_loads[2].node, 2);
  EXPECT_EQ(m.point_loads[3].node, 4);
  EXPECT_EQ(m.point_loads[3].dof, 1);
  EXPECT_DOUBLE_EQ(m.point_loads[3].scale, 3.0);
  ASSERT_EQ(d.loading.curves.size(), 1u);  // the deck's curves, same indices
  EXPECT_EQ(d.loading.curves[0].id, 5);
}

TEST(DeckFemErrors, LoadNodeUnsupportedDofAndCurve) {
  Lines lines = with({"*LOAD_NODE_POINT", "2,4,0,1.0"});
  std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "2,4,0,1.0", "LOAD_NODE_POINT"))) << msg;
  EXPECT_TRUE(contains(msg, "DOF 4 is not supported")) << msg;
  lines = with({"*LOAD_NODE_POINT", "2,1,7,1.0"});
  msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "2,1,7,1.0", "LOAD_NODE_POINT"))) << msg;
  EXPECT_TRUE(contains(msg, "curve 7 is not defined")) << msg;
}

TEST(DeckFem, LoadSegmentAndSegmentSet) {
  const fem::Model m =
      parse(with({"*DEFINE_CURVE", "2", "0,0", "1,1", "*LOAD_SEGMENT", "2,1e3,0.1,1,2,3,4",
                  "*SET_SEGMENT_TITLE", "top", "8", "2,5,3", "1,2,3,4", "*LOAD_SEGMENT_SET", "8,0,-50"}))
          .fem;
  ASSERT_EQ(m.pressures.size(), 3u);
  EXPECT_EQ(m.pressures[0].node, (std::array<int32_t, 4>{0, 1, 2, 3}));
  EXPECT_EQ(m.pressures[0].curve, 0);
  EXPECT_DOUBLE_EQ(m.pressures[0].scale, 1e3);
  EXPECT_DOUBLE_EQ(m.pressures[0].arrival, 0.1);
  EXPECT_EQ(m.pressures[1].node, (std::array<int32_t, 4>{1, 4, 2, 2}));  // triangle
  EXPECT_EQ(m.pressures[1].curve, -1);
  EXPECT_DOUBLE_EQ(m.pressures[1].scale, -50.0);
  EXPECT_DOUBLE_EQ(m.pressures[1].arrival, 0.0);
  EXPECT_EQ(m.pressures[2].node, (std::array<int32_t, 4>{0, 1, 2, 3}));
}

TEST(DeckFemErrors, LoadSegmentUndefinedSet) {
  const Lines lines = with({"*LOAD_SEGMENT_SET", "8,0,1"});
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "8,0,1", "LOAD_SEGMENT_SET"))) << msg;
  EXPECT_TRUE(contains(msg, "segment set 8 is not defined")) << msg;
}

TEST(DeckFem, PrescribedMotionNodeSetAndRigid) {
  const Lines lines =
      with({"*DEFINE_CURVE", "3", "0,1", "*SET_NODE_LIST", "6", "1,4", "*BOUNDARY_PRESCRIBED_MOTION_NODE",
            "2,3,2,3,0.5,0,2.0,0.5", "*BOUNDARY_PRESCRIBED_MOTION_SET", "6,1,0,3",
            "*BOUNDARY_PRESCRIBED_MOTION_RIGID", "2,7,1,3,-1.0"},
           rigid_plate());
  const fem::Model m = parse(lines).fem;
  ASSERT_EQ(m.motions.size(), 4u);
  const fem::PrescribedMotion& a = m.motions[0];
  EXPECT_EQ(a.node, 1);
  EXPECT_EQ(a.rigid_part, -1);
  EXPECT_EQ(a.dof, 3);
  EXPECT_EQ(a.vad, 2);
  EXPECT_EQ(a.curve, 0);
  EXPECT_DOUBLE_EQ(a.scale, 0.5);
  EXPECT_DOUBLE_EQ(a.death, 2.0);
  EXPECT_DOUBLE_EQ(a.birth, 0.5);
  EXPECT_EQ(m.motions[1].node, 0);
  EXPECT_EQ(m.motions[2].node, 3);
  EXPECT_DOUBLE_EQ(m.motions[1].scale, 1.0);
  EXPECT_DOUBLE_EQ(m.motions[1].death, 1e28);  // DEATH blank
  EXPECT_EQ(m.motions[1].vad, 0);
  const fem::PrescribedMotion& r = m.motions[3];
  EXPECT_EQ(r.rigid_part, 1);
  EXPECT_EQ(r.node, -1);
  EXPECT_EQ(r.dof, 7);
  EXPECT_EQ(r.vad, 1);
  EXPECT_DOUBLE_EQ(r.scale, -1.0);
}

TEST(DeckFemErrors, PrescribedMotionChecks) {
  const Lines curve = {"*DEFINE_CURVE", "3", "0,1"};
  auto err = [&](const std::string& keyword, const std::string& card) {
    Lines extra = curve;
    extra.push_back("*" + keyword);
    extra.push_back(card);
    const Lines lines = with(extra, rigid_plate());
    const std::string msg = error_of(lines);
    EXPECT_TRUE(contains(msg, at(lines, card, keyword))) << msg;
    return msg;
  };
  EXPECT_TRUE(contains(err("BOUNDARY_PRESCRIBED_MOTION_NODE", "2,4,0,3"), "DOF 4 is not supported"));
  EXPECT_TRUE(contains(err("BOUNDARY_PRESCRIBED_MOTION_NODE", "2,1,3,3"), "VAD 3 is not supported"));
  EXPECT_TRUE(contains(err("BOUNDARY_PRESCRIBED_MOTION_NODE", "2,1,0"), "LCID is required"));
  EXPECT_TRUE(contains(err("BOUNDARY_PRESCRIBED_MOTION_NODE", "2,1,0,9"), "curve 9 is not defined"));
  EXPECT_TRUE(
      contains(err("BOUNDARY_PRESCRIBED_MOTION_RIGID", "1,3,0,3"), "part 1 is not a *MAT_RIGID part"));
  EXPECT_TRUE(
      contains(err("BOUNDARY_PRESCRIBED_MOTION_NODE", "12,3,0,3"), "node 12 belongs to rigid part 2"));
}

TEST(DeckFem, BodyLoadsReachTheFeParts) {
  const world::WorldModel d =
      parse(with({"*DEFINE_CURVE", "1", "0,1", "*LOAD_BODY_Z", "1,9.81", "*LOAD_BODY_X", "0,2.0"}));
  ASSERT_EQ(d.loading.body_loads.size(), 2u);
  EXPECT_EQ(d.loading.body_loads[0].axis, 2);
  EXPECT_EQ(d.loading.body_loads[0].curve, 0);
  EXPECT_DOUBLE_EQ(d.loading.body_loads[0].scale, 9.81);
  EXPECT_EQ(d.loading.body_loads[1].axis, 0);
  EXPECT_EQ(d.loading.body_loads[1].curve, -1);
  const Vec3 g = d.loading.body_acceleration(0.0);  // LS-DYNA's sign, for the DEM and the FE parts alike
  const Vec3 g_dem = d.loading.body_acceleration(0.0);
  EXPECT_DOUBLE_EQ(g.z, -9.81);
  EXPECT_DOUBLE_EQ(g.x, -2.0);
  EXPECT_DOUBLE_EQ(g.z, g_dem.z);
}

TEST(DeckFem, DampingGlobalAndTimestep) {
  const world::WorldModel d = parse(
      with({"*DEFINE_CURVE", "4", "0,1", "*DAMPING_GLOBAL", "4,0.5,1.0", "*CONTROL_TIMESTEP", "0,0.6"}));
  EXPECT_EQ(d.fem.damping.curve, 0);
  EXPECT_DOUBLE_EQ(d.fem.damping.value, 0.5);
  EXPECT_DOUBLE_EQ(d.time.tssfac, 0.6);
  ASSERT_EQ(d.warnings.size(), 1u);  // STX is ignored
  EXPECT_TRUE(contains(d.warnings[0], "*DAMPING_GLOBAL")) << d.warnings[0];
  EXPECT_TRUE(contains(d.warnings[0], "STX")) << d.warnings[0];
  const world::WorldModel plain = parse(with({"*DAMPING_GLOBAL", "0,2.0"}));
  EXPECT_EQ(plain.fem.damping.curve, -1);
  EXPECT_DOUBLE_EQ(plain.fem.damping.value, 2.0);
  EXPECT_TRUE(plain.warnings.empty());
}

TEST(DeckFem, ControlSubcycle) {
  EXPECT_EQ(parse(with({})).fem.subcycle.ratio, 1);                           // none: every step
  EXPECT_EQ(parse(with({"*CONTROL_SUBCYCLE"})).fem.subcycle.ratio, 16);       // no card: LS-DYNA's K
  EXPECT_EQ(parse(with({"*CONTROL_SUBCYCLE", "0"})).fem.subcycle.ratio, 16);  // 0: the default
  EXPECT_EQ(parse(with({"*CONTROL_SUBCYCLE", "4"})).fem.subcycle.ratio, 4);
  Lines lines = with({"*CONTROL_SUBCYCLE", "2000"});
  std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "2000", "CONTROL_SUBCYCLE"))) << msg;
  EXPECT_TRUE(contains(msg, "field K must lie in [1, 1024]")) << msg;
  lines = with({"*CONTROL_SUBCYCLE", "-3"});
  EXPECT_TRUE(contains(error_of(lines), "field K must lie in [1, 1024]")) << error_of(lines);
  lines = with({"*CONTROL_SUBCYCLE", "16,4"});
  msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "16,4", "CONTROL_SUBCYCLE"))) << msg;
  EXPECT_TRUE(contains(msg, "field L")) << msg;
  lines = with({"*CONTROL_SUBCYCLE", "8", "*CONTROL_SUBCYCLE", "8"});
  EXPECT_TRUE(contains(error_of(lines), "*CONTROL_SUBCYCLE is given twice")) << error_of(lines);
  lines = with({"*CONTROL_SUBCYCLE", "8", "9"});
  EXPECT_TRUE(contains(error_of(lines), "unexpected extra card")) << error_of(lines);
}

TEST(DeckFem, ControlBulkViscosity) {
  const fem::BulkViscosity none = parse(with({})).fem.bulk_viscosity;
  EXPECT_FALSE(none.shells);  // none: shells have no bulk viscosity, as LS-DYNA's TYPE 1
  const world::WorldModel shells = parse(with({"*CONTROL_BULK_VISCOSITY", ",,-2"}));
  EXPECT_TRUE(shells.fem.bulk_viscosity.shells);
  EXPECT_EQ(shells.fem.bulk_viscosity.q1, 1.5);  // blank: LS-DYNA's defaults
  EXPECT_EQ(shells.fem.bulk_viscosity.q2, 0.06);
  EXPECT_TRUE(shells.warnings.empty());
  const world::WorldModel own = parse(with({"*CONTROL_BULK_VISCOSITY", "1.2,0.1,-2"}));
  EXPECT_EQ(own.fem.bulk_viscosity.q1, 1.2);
  EXPECT_EQ(own.fem.bulk_viscosity.q2, 0.1);
  // TYPE 1 is LS-DYNA's solids-only viscosity: read, no effect, said so.
  const world::WorldModel solids = parse(with({"*CONTROL_BULK_VISCOSITY", "1.5,0.06,1"}));
  EXPECT_FALSE(solids.fem.bulk_viscosity.shells);
  ASSERT_EQ(solids.warnings.size(), 1u);
  EXPECT_TRUE(contains(solids.warnings[0], "TYPE 1")) << solids.warnings[0];
  Lines lines = with({"*CONTROL_BULK_VISCOSITY", "-1.5,0.06,-2"});
  std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "-1.5,0.06,-2", "CONTROL_BULK_VISCOSITY"))) << msg;
  EXPECT_TRUE(contains(msg, "field Q1 must be a finite number >= 0")) << msg;
  lines = with({"*CONTROL_BULK_VISCOSITY", "1.5,0.06,3"});
  EXPECT_TRUE(contains(error_of(lines), "field TYPE must be 1 or -1")) << error_of(lines);
  lines = with({"*CONTROL_BULK_VISCOSITY", ",,-2", "*CONTROL_BULK_VISCOSITY", ",,-2"});
  EXPECT_TRUE(contains(error_of(lines), "*CONTROL_BULK_VISCOSITY is given twice")) << error_of(lines);
}

// --- initial velocities ---------------------------------------------------------------

TEST(DeckFem, InitialVelocityOfASetAllNodesAndExemptions) {
  const Lines spheres = {"*SECTION_SOLID", "2",     "*PART",    "balls",
                         "2,2,1",          "*NODE", "10,0,0,1", "*ELEMENT_DISCRETE_SPHERE",
                         "10,2,0,0,0.05"};
  Lines extra = spheres;
  extra.insert(extra.end(), {"*SET_NODE_LIST", "1", "2,3", "*SET_NODE_LIST", "2", "3", "*INITIAL_VELOCITY",
                             "1,2", "1,2,3,0,0,4", "-1,0,0", "*INITIAL_VELOCITY", "0", "0,0,-5"});
  // the second card (all nodes) first sets every node, later cards win: order in the deck
  const world::WorldModel d = parse(with(extra));
  const fem::Model& m = d.fem;
  for (size_t i = 0; i < m.nodes(); ++i) EXPECT_DOUBLE_EQ(m.v0[i].z, -5.0) << i;
  EXPECT_DOUBLE_EQ(d.spheres.v[0].z, -5.0);  // spheres too
  // a set with exemptions alone
  extra = spheres;
  extra.insert(extra.end(), {"*SET_NODE_LIST", "1", "2,3,10", "*SET_NODE_LIST", "2", "3", "*INITIAL_VELOCITY",
                             "1,2", "1,2,3,0,0,4", "-1,0,0"});
  const world::WorldModel e = parse(with(extra));
  EXPECT_DOUBLE_EQ(e.fem.v0[1].x, 1.0);
  EXPECT_DOUBLE_EQ(e.fem.v0[1].z, 3.0);
  EXPECT_DOUBLE_EQ(e.fem.w0[1].z, 4.0);
  EXPECT_DOUBLE_EQ(e.fem.v0[2].x, -1.0);  // node 3: exempted, card 3
  EXPECT_EQ(norm2(e.fem.w0[2]), 0.0);
  EXPECT_EQ(norm2(e.fem.v0[0]), 0.0);
  EXPECT_DOUBLE_EQ(e.spheres.v[0].y, 2.0);
}

TEST(DeckFem, InitialVelocityNodeOfAnFeNode) {
  const fem::Model m = parse(with({"*INITIAL_VELOCITY_NODE", "5,1,2,3,0.1,0.2,0.3"})).fem;
  EXPECT_DOUBLE_EQ(m.v0[4].x, 1.0);
  EXPECT_DOUBLE_EQ(m.v0[4].z, 3.0);
  EXPECT_DOUBLE_EQ(m.w0[4].y, 0.2);
  EXPECT_EQ(norm2(m.v0[3]), 0.0);
}

TEST(DeckFemErrors, InitialVelocityNodeOfAFreeNode) {
  const Lines lines = with({"*NODE", "30,5,5,5", "*INITIAL_VELOCITY_NODE", "30,1,0,0"});
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "30,1,0,0", "INITIAL_VELOCITY_NODE"))) << msg;
  EXPECT_TRUE(contains(msg, "node 30 is neither a discrete sphere nor a shell node")) << msg;
}

TEST(DeckFem, InitialVelocityGenerationSpinsARigidPart) {
  // part 2 (rigid) spins about z through (0.5, 0.5, 1) at OMEGA = 4, and drifts along x
  const Lines lines =
      with({"*INITIAL_VELOCITY_GENERATION", "2,2,4.0,1.0", "0.5,0.5,1.0,0,0,2.0,0,1"}, rigid_plate());
  const fem::Model m = parse(lines).fem;
  const size_t n11 = static_cast<size_t>(m.node_index(11));  // at (0, 0, 1): r = (-0.5, -0.5, 0)
  EXPECT_DOUBLE_EQ(m.v0[n11].x, 1.0 + 4.0 * 0.5);            // (w x r).x = -wz ry
  EXPECT_DOUBLE_EQ(m.v0[n11].y, -4.0 * 0.5);                 // (w x r).y = wz rx
  EXPECT_DOUBLE_EQ(m.w0[n11].z, 4.0);                        // OMEGA n: the body's spin
  EXPECT_EQ(norm2(m.v0[0]), 0.0);                            // part 1 untouched
  // IRIGID = 1 overwrote *PART_INERTIA's velocities; with IRIGID = 0 they win
  const Lines kept =
      with({"*INITIAL_VELOCITY_GENERATION", "2,2,4.0,1.0", "0.5,0.5,1.0,0,0,1.0"}, rigid_plate());
  const fem::Model k = parse(kept).fem;
  EXPECT_DOUBLE_EQ(k.w0[n11].z, 2.0);
}

TEST(DeckFem, InitialVelocityGenerationOfAPartSetAndNodeSet) {
  const Lines lines =
      with({"*SET_PART_LIST", "5", "1", "*SET_NODE_LIST", "6", "3", "*INITIAL_VELOCITY_GENERATION",
            "5,1,0.0,0,0,-1", "0,0,0,0,0,1", "6,3,0,7", "0,0,0,0,0,0"});
  const fem::Model m = parse(lines).fem;
  EXPECT_DOUBLE_EQ(m.v0[0].z, -1.0);
  EXPECT_DOUBLE_EQ(m.v0[4].z, -1.0);
  EXPECT_DOUBLE_EQ(m.v0[2].x, 7.0);  // node 3, the later entry
  EXPECT_DOUBLE_EQ(m.v0[2].z, 0.0);
}

TEST(DeckFemErrors, InitialVelocityGenerationChecks) {
  Lines lines = with({"*INITIAL_VELOCITY_GENERATION", "5,1,1.0", "0,0,0,0,0,1"});
  std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "5,1,1.0", "INITIAL_VELOCITY_GENERATION"))) << msg;
  EXPECT_TRUE(contains(msg, "part set 5 is not defined")) << msg;
  lines = with({"*INITIAL_VELOCITY_GENERATION", "1,2,1.0", "0,0,0,0,0,0"});
  msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "0,0,0,0,0,0", "INITIAL_VELOCITY_GENERATION"))) << msg;
  EXPECT_TRUE(contains(msg, "zero length")) << msg;
}

// --- a complete deck ---------------------------------------------------------------------

// A 2x2 membrane (ELFORM 9) clamped on its edge under a segment pressure,
// a rigid plate above it driven down, one sphere, gravity.
Lines complete_deck() {
  Lines l = {
      "*KEYWORD",
      "*TITLE",
      "membrane, plate and a ball",
      "*CONTROL_TERMINATION",
      "0.1",
      "*CONTROL_TIMESTEP",
      ",0.8",
      "*MAT_ELASTIC_TITLE",
      "rubber sheet",
      "1,1100,5e6,0.45",
      "*MAT_RIGID",
      "2,7800,2e11,0.3",
      "1,0,7",
      "*SECTION_SHELL_TITLE",
      "membrane",
      "$   SECID    ELFORM      SHRF       NIP     PROPT   QR/IRID     ICOMP     SETYP",
      "         1         9       0.0         1",
      "$      T1        T2        T3        T4      NLOC     MAREA      IDOF    EDGSET",
      "     0.001",
      "*SECTION_SHELL",
      "2,2",
      "0.005",
      "*SECTION_SOLID",
      "3",
      "*PART",
      "membrane",
      "1,1,1",
      "*PART",
      "plate",
      "2,2,2",
      "*PART",
      "ball",
      "3,3,1",
      "*NODE",
  };
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      l.push_back(fixed_card({{std::to_string(1 + i + 3 * j), 8},
                              {std::to_string(0.5 * i), 16},
                              {std::to_string(0.5 * j), 16},
                              {"0.0", 16}}));
  for (const char* n :
       {"11,0.2,0.2,0.3", "12,0.8,0.2,0.3", "13,0.8,0.8,0.3", "14,0.2,0.8,0.3", "20,0.5,0.5,0.1"})
    l.push_back(n);
  const Lines rest = {
      "*ELEMENT_SHELL",
      "$    EID     PID      N1      N2      N3      N4",
      fixed_card({{"1", 8}, {"1", 8}, {"1", 8}, {"2", 8}, {"5", 8}, {"4", 8}}),
      fixed_card({{"2", 8}, {"1", 8}, {"2", 8}, {"3", 8}, {"6", 8}, {"5", 8}}),
      fixed_card({{"3", 8}, {"1", 8}, {"4", 8}, {"5", 8}, {"8", 8}, {"7", 8}}),
      fixed_card({{"4", 8}, {"1", 8}, {"5", 8}, {"6", 8}, {"9", 8}, {"8", 8}}),
      "101,2,11,12,13,14",
      "*ELEMENT_DISCRETE_SPHERE",
      "20,3,0,0,0.05",
      "*SET_NODE_LIST_TITLE",
      "edge",
      "1",
      "1,2,3,4,6,7,8,9",
      "*BOUNDARY_SPC_SET",
      "1,0,1,1,1",
      "*SET_SEGMENT",
      "2",
      "1,2,5,4",
      "2,3,6,5",
      "4,5,8,7",
      "5,6,9,8",
      "*DEFINE_CURVE",
      "1",
      "0.0,0.0",
      "0.01,1.0",
      "*DEFINE_CURVE",
      "2",
      "0.0,-0.5",
      "*LOAD_SEGMENT_SET",
      "2,1,100.0",
      "*BOUNDARY_PRESCRIBED_MOTION_RIGID",
      "2,3,0,2",
      "*LOAD_BODY_Z",
      "0,9.81",
      "*DATABASE_NODOUT",
      "1e-3",
      "*END",
  };
  l.insert(l.end(), rest.begin(), rest.end());
  return l;
}

TEST(DeckFem, CompleteDeck) {
  const world::WorldModel d = parse(complete_deck());
  const fem::Model& m = d.fem;
  EXPECT_EQ(d.title, "membrane, plate and a ball");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_TRUE(contains(d.warnings[0], "ignored 1 unsupported keyword(s): *DATABASE_NODOUT")) << d.warnings[0];
  EXPECT_EQ(d.spheres.size(), 1u);
  ASSERT_EQ(d.dem.parts.size(), 1u);
  EXPECT_EQ(d.dem.parts[0].id, 3);
  EXPECT_EQ(m.nodes(), 13u);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].formulation, fem::Formulation::Membrane);
  EXPECT_EQ(m.parts[0].section.nip, 1);
  EXPECT_EQ(m.parts[1].formulation, fem::Formulation::BelytschkoTsay);
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[static_cast<size_t>(m.parts[1].material)].kind, fem::MaterialKind::Rigid);
  EXPECT_EQ(m.materials[static_cast<size_t>(m.parts[1].material)].con2, 7);
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].size(), 4u);
  EXPECT_EQ(m.blocks[1].size(), 1u);
  EXPECT_DOUBLE_EQ(m.blocks[0].thickness[3], 0.001);
  EXPECT_DOUBLE_EQ(m.blocks[1].thickness[0], 0.005);
  EXPECT_DOUBLE_EQ(m.x0[static_cast<size_t>(m.node_index(9))].x, 1.0);
  EXPECT_EQ(m.constraints.size(), 8u);
  EXPECT_EQ(m.pressures.size(), 4u);
  EXPECT_EQ(m.pressures[0].curve, 0);
  ASSERT_EQ(m.motions.size(), 1u);
  EXPECT_EQ(m.motions[0].rigid_part, 1);
  EXPECT_EQ(m.motions[0].curve, 1);
  ASSERT_EQ(d.loading.body_loads.size(), 1u);
  EXPECT_DOUBLE_EQ(d.loading.body_acceleration(0.0).z, -9.81);
  EXPECT_DOUBLE_EQ(d.time.tssfac, 0.8);
  EXPECT_EQ(d.loading.curves.size(), 2u);
  EXPECT_NO_THROW(m.validate(d.loading));
}

}  // namespace
}  // namespace demfem::io

namespace demfem::io {
namespace {

// --- *DEMFEM_RIGID_SHAPE ---------------------------------------------------

Lines rigid_sheet() { return replaced(5, "1,1000,1e6,0.3", replaced(4, "*MAT_RIGID", with({}, base()))); }

TEST(DeckFem, RigidShapeBoxAndCylinder) {
  const world::WorldModel d =
      parse(with({"*DEMFEM_RIGID_SHAPE", "1,1,0.5,0.5,-0.1", "0,0,1,1,0,0", "1.0,1.0,0.2",
                  "*DEMFEM_RIGID_SHAPE", "1,2,0.5,0.5,-0.5", "0,0,2", "0.3,0.8"},
                 rigid_sheet()));
  ASSERT_EQ(d.fem.shapes.size(), 2u);
  const fem::RigidShape& box = d.fem.shapes[0];
  EXPECT_EQ(box.part, 0);
  EXPECT_EQ(box.kind, fem::RigidShape::Kind::Box);
  EXPECT_DOUBLE_EQ(box.centre.z, -0.1);
  EXPECT_DOUBLE_EQ(box.size.z, 0.2);
  EXPECT_DOUBLE_EQ(box.axis_x.x, 1.0);
  const fem::RigidShape& cyl = d.fem.shapes[1];
  EXPECT_EQ(cyl.kind, fem::RigidShape::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(cyl.axis_z.z, 1.0) << "the axis is normalised";
  EXPECT_NEAR(dot(cyl.axis_x, cyl.axis_z), 0.0, 1e-15) << "a blank x axis: any normal to the axis";
  EXPECT_DOUBLE_EQ(cyl.radius, 0.3);
  EXPECT_DOUBLE_EQ(cyl.length, 0.8);
}

TEST(DeckFem, RigidShapeErrors) {
  // On a part that is not rigid.
  EXPECT_TRUE(contains(error_of(with({"*DEMFEM_RIGID_SHAPE", "1,1,0,0,0", "0,0,1", "1,1,1"})),
                       "not a *MAT_RIGID part"));
  const Lines bad_type = with({"*DEMFEM_RIGID_SHAPE", "1,3,0,0,0", "0,0,1", "1,1,1"}, rigid_sheet());
  EXPECT_TRUE(contains(error_of(bad_type), "TYPE must be 1 (box) or 2 (cylinder)"));
  const Lines bad_size = with({"*DEMFEM_RIGID_SHAPE", "1,1,0,0,0", "0,0,1", "1,0,1"}, rigid_sheet());
  EXPECT_TRUE(contains(error_of(bad_size), at(bad_size, "1,0,1", "DEMFEM_RIGID_SHAPE")));
  const Lines no_part = with({"*DEMFEM_RIGID_SHAPE", "9,2,0,0,0", "0,0,1", "1,1"}, rigid_sheet());
  EXPECT_TRUE(contains(error_of(no_part), "part 9"));
}

}  // namespace
}  // namespace demfem::io
