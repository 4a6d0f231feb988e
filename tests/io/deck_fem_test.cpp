// Checks the FE keywords of io/src/deck.cpp (fem_keywords.cpp, fem_build.cpp):
// each keyword's fields land in Deck::fem, and the errors name file, line,
// keyword and id.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/io/deck.hpp"
#include "support/deck_text.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

// A membrane-free shell deck: a quad and a triangle of part 1.
Lines base() {
  return {
      "*KEYWORD",              // 1
      "*CONTROL_TERMINATION",  // 2
      "1.0",                   // 3
      "*MAT_ELASTIC",          // 4
      "1,1000,1e6,0.3",        // 5
      "*SECTION_SHELL",        // 6
      "1,2,,3",                // 7: SECID 1, ELFORM 2, SHRF blank, NIP 3
      "0.01",                  // 8: T1
      "*PART",                 // 9
      "sheet",                 // 10
      "1,1,1",                 // 11
      "*NODE",                 // 12
      "1,0,0,0",               // 13
      "2,1,0,0",               // 14
      "3,1,1,0",               // 15
      "4,0,1,0",               // 16
      "5,2,0,0",               // 17
      "*ELEMENT_SHELL",        // 18
      "1,1,1,2,3,4",           // 19
      "2,1,2,5,3",             // 20: a triangle (N4 blank)
      "*END",                  // 21
  };
}

// `extra` inserted before *END.
Lines with(Lines extra, Lines lines = base()) {
  lines.insert(lines.end() - 1, extra.begin(), extra.end());
  return lines;
}
Lines replaced(int line, const std::string& text, Lines lines = base()) {
  lines.at(static_cast<size_t>(line - 1)) = text;
  return lines;
}

world::WorldModel parse(const Lines& lines) { return parse_deck(join(lines), "fe.k"); }

// 1-based line of the first line equal to `text`.
int line_of(const Lines& lines, const std::string& text) {
  for (size_t k = 0; k < lines.size(); ++k)
    if (lines[k] == text) return static_cast<int>(k + 1);
  ADD_FAILURE() << "no line '" << text << "'";
  return 0;
}

std::string at(const Lines& lines, const std::string& text, const std::string& keyword) {
  return "bad.k:" + std::to_string(line_of(lines, text)) + ": *" + keyword;
}

// --- shells, sections, parts ----------------------------------------------

TEST(DeckFem, ShellDeckParsesIntoTheFeModel) {
  const world::WorldModel d = parse(base());
  const fem::Model& m = d.fem;
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(d.spheres.size(), 0u);  // no spheres: still a valid deck
  EXPECT_TRUE(d.dem.parts.empty());
  EXPECT_EQ(m.node_id, (std::vector<int64_t>{1, 2, 3, 4, 5}));
  EXPECT_DOUBLE_EQ(m.x0[4].x, 2.0);
  EXPECT_DOUBLE_EQ(m.x0[2].y, 1.0);
  ASSERT_EQ(m.v0.size(), 5u);
  ASSERT_EQ(m.w0.size(), 5u);
  ASSERT_EQ(m.parts.size(), 1u);
  const fem::Part& p = m.parts[0];
  EXPECT_EQ(p.id, 1);
  EXPECT_EQ(p.title, "sheet");
  EXPECT_EQ(p.formulation, fem::Formulation::BelytschkoTsay);
  EXPECT_EQ(p.section.nip, 3);
  EXPECT_DOUBLE_EQ(p.section.shear_factor, 5.0 / 6.0);  // SHRF blank
  EXPECT_EQ(p.hourglass.ihq, 4);                        // no HGID: demfem's default
  EXPECT_DOUBLE_EQ(p.hourglass.qm, 0.1);
  EXPECT_FALSE(p.given_inertia);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].kind, fem::MaterialKind::Elastic);
  EXPECT_EQ(m.materials[0].id, 1);
  EXPECT_DOUBLE_EQ(m.materials[0].density, 1000.0);
  EXPECT_DOUBLE_EQ(m.materials[0].youngs, 1e6);
  EXPECT_DOUBLE_EQ(m.materials[0].poisson, 0.3);
  EXPECT_EQ(p.material, 0);
  ASSERT_EQ(m.blocks.size(), 1u);
  const fem::ElementBlock& b = m.blocks[0];
  EXPECT_EQ(b.part, 0);
  EXPECT_EQ(b.id, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(b.node[0], (std::array<int32_t, 4>{0, 1, 2, 3}));
  EXPECT_EQ(b.node[1], (std::array<int32_t, 4>{1, 4, 2, 2}));  // triangle: n4 == n3
  EXPECT_TRUE(b.triangle(1));
  EXPECT_FALSE(b.triangle(0));
  EXPECT_DOUBLE_EQ(b.thickness[0], 0.01);  // T2..T4 blank: T1
  EXPECT_DOUBLE_EQ(d.time.tssfac, 0.9);
  EXPECT_TRUE(m.constraints.empty());
  EXPECT_TRUE(d.loading.body_loads.empty());
}

TEST(DeckFem, SphereOnlyDeckLeavesTheFeModelEmpty) {
  const world::WorldModel d = parse(
      {"*KEYWORD", "*CONTROL_TERMINATION", "1.0", "*MAT_ELASTIC", "1,2500,1e7,0.3", "*PART", "p", "1,0,1",
       "*NODE", "1,0,0,0", "*ELEMENT_DISCRETE_SPHERE", "1,1,0,0,0.01", "*LOAD_BODY_Z", "0,9.81", "*END"});
  EXPECT_EQ(d.spheres.size(), 1u);
  EXPECT_EQ(d.fem.nodes(), 0u);
  EXPECT_TRUE(d.fem.parts.empty());
  EXPECT_TRUE(d.fem.materials.empty());
}

TEST(DeckFem, ElementShellFixedAndFreeFormat) {
  const Lines lines =
      replaced(20, fixed_card({{"2", 8}, {"1", 8}, {"2", 8}, {"5", 8}, {"3", 8}, {"3", 8}}),
               replaced(19, fixed_card({{"1", 8}, {"1", 8}, {"1", 8}, {"2", 8}, {"3", 8}, {"4", 8}})));
  const fem::Model m = parse(lines).fem;
  const fem::Model free = parse(base()).fem;
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].node, free.blocks[0].node);  // N3 == N4 is a triangle, as N4 blank
  EXPECT_EQ(m.blocks[0].id, free.blocks[0].id);
  EXPECT_EQ(m.node_id, free.node_id);
}

TEST(DeckFem, SectionShellDefaultsAndMeanThickness) {
  Lines lines = base();
  lines[6] = "1,0,0.9,0";            // ELFORM 0 -> 2, SHRF 0.9, NIP 0 -> 2
  lines[7] = "0.01,0.02,0.03,0.02";  // mean 0.02
  const fem::Model m = parse(lines).fem;
  EXPECT_EQ(m.parts[0].formulation, fem::Formulation::BelytschkoTsay);
  EXPECT_DOUBLE_EQ(m.parts[0].section.shear_factor, 0.9);
  EXPECT_EQ(m.parts[0].section.nip, 2);
  EXPECT_DOUBLE_EQ(m.blocks[0].thickness[0], 0.02);
  EXPECT_DOUBLE_EQ(m.blocks[0].thickness[1], 0.02);
}

TEST(DeckFem, SectionShellTitleAndMembrane) {
  for (const char* elform : {"5", "9"}) {
    Lines lines = base();
    lines[5] = "*SECTION_SHELL_TITLE";
    lines.insert(lines.begin() + 6, "membrane section");
    lines[6 + 1] = std::string("1,") + elform;
    const fem::Model m = parse(lines).fem;
    EXPECT_EQ(m.parts[0].formulation, fem::Formulation::Membrane) << elform;
    EXPECT_EQ(m.parts[0].section.nip, 2);
  }
}

TEST(DeckFem, ElementShellThicknessSixteenCharacterFields) {
  Lines lines = base();
  lines[17] = "*ELEMENT_SHELL_THICKNESS";
  lines.insert(lines.begin() + 19, fixed_card({{"0.02", 16}, {"0.04", 16}, {"0.02", 16}, {"0.04", 16}}));
  lines.insert(lines.begin() + 21, fixed_card({{"0.0", 16}, {"0.03", 16}, {"0.0", 16}}));  // zeros: section's
  const fem::Model m = parse(lines).fem;
  ASSERT_EQ(m.blocks[0].size(), 2u);
  EXPECT_DOUBLE_EQ(m.blocks[0].thickness[0], 0.03);
  EXPECT_DOUBLE_EQ(m.blocks[0].thickness[1], (0.01 + 0.03 + 0.01 + 0.01) / 4);
  EXPECT_TRUE(m.blocks[0].triangle(1));
}

TEST(DeckFem, HourglassOfAPart) {
  Lines lines = replaced(11, "1,1,1,0,3");  // HGID 3
  lines = with({"*HOURGLASS", "3,5,0.05"}, lines);
  fem::Model m = parse(lines).fem;
  EXPECT_EQ(m.parts[0].hourglass.ihq, 5);
  EXPECT_DOUBLE_EQ(m.parts[0].hourglass.qm, 0.05);
  lines = with({"*HOURGLASS_TITLE", "hg", "3"}, replaced(11, "1,1,1,0,3"));
  m = parse(lines).fem;
  EXPECT_EQ(m.parts[0].hourglass.ihq, 4);  // IHQ, QM blank: demfem's defaults
  EXPECT_DOUBLE_EQ(m.parts[0].hourglass.qm, 0.1);
}

TEST(DeckFem, SpheresAndShellsSideBySide) {
  const Lines lines = with({"*SECTION_SOLID", "2", "*PART", "balls", "2,2,1", "*NODE", "10,0,0,1",
                            "*ELEMENT_DISCRETE_SPHERE", "10,2,0,0,0.05"});
  const world::WorldModel d = parse(lines);
  ASSERT_EQ(d.dem.parts.size(), 1u);
  EXPECT_EQ(d.dem.parts[0].id, 2);
  EXPECT_EQ(d.spheres.size(), 1u);
  EXPECT_EQ(d.spheres.part[0], 0);
  ASSERT_EQ(d.fem.parts.size(), 1u);
  EXPECT_EQ(d.fem.parts[0].id, 1);
  EXPECT_EQ(d.fem.nodes(), 5u);  // node 10 is a sphere, not an FE node
}

// --- materials ------------------------------------------------------------

TEST(DeckFem, MatRigidWithGlobalConstraints) {
  const Lines lines =
      with({"*MAT_RIGID_TITLE", "steel", "2,7800,2e11,0.3", "1,4,7", "0,0,0,1,0,0"}, replaced(11, "1,1,2"));
  const fem::Model m = parse(lines).fem;
  ASSERT_EQ(m.materials.size(), 1u);
  const fem::Material& r = m.materials[0];
  EXPECT_EQ(r.kind, fem::MaterialKind::Rigid);
  EXPECT_EQ(r.id, 2);
  EXPECT_DOUBLE_EQ(r.density, 7800.0);
  EXPECT_DOUBLE_EQ(r.youngs, 2e11);
  EXPECT_DOUBLE_EQ(r.poisson, 0.3);
  EXPECT_EQ(r.cmo, 1);
  EXPECT_EQ(r.con1, 4);
  EXPECT_EQ(r.con2, 7);
}

TEST(DeckFem, MatRigidCmoZeroIgnoresConstraints) {
  const fem::Model m = parse(with({"*MAT_020", "2,7800,2e11,0.3", "0,4,7"}, replaced(11, "1,1,2"))).fem;
  EXPECT_EQ(m.materials[0].cmo, 0);
  EXPECT_EQ(m.materials[0].con1, 0);
  EXPECT_EQ(m.materials[0].con2, 0);
}

TEST(DeckFem, MatRigidLocalAxesRefused) {
  const Lines lines = with({"*MAT_RIGID", "2,7800,2e11,0.3", "-1,4,7"}, replaced(11, "1,1,2"));
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "-1,4,7", "MAT_RIGID"))) << msg;
  EXPECT_TRUE(contains(msg, "material 2")) << msg;
  EXPECT_TRUE(contains(msg, "CMO")) << msg;
}

TEST(DeckFem, MatViscoelasticShortTimeModuli) {
  const fem::Model m = parse(with({"*MAT_VISCOELASTIC", "3,1100,2e9,1e6,2e5,10"}, replaced(11, "1,1,3"))).fem;
  const fem::Material& v = m.materials[0];
  EXPECT_EQ(v.kind, fem::MaterialKind::Viscoelastic);
  EXPECT_DOUBLE_EQ(v.bulk, 2e9);
  EXPECT_DOUBLE_EQ(v.g0, 1e6);
  EXPECT_DOUBLE_EQ(v.gi, 2e5);
  EXPECT_DOUBLE_EQ(v.beta, 10.0);
  const double k = 2e9, g = 1e6;
  EXPECT_DOUBLE_EQ(v.youngs, 9 * k * g / (3 * k + g));
  EXPECT_DOUBLE_EQ(v.poisson, (3 * k - 2 * g) / (6 * k + 2 * g));
  EXPECT_NEAR(v.shear_modulus(), g, 1e-6 * g);
}

TEST(DeckFem, MatViscoelasticLongTimeAboveShortTimeRefused) {
  const Lines lines = with({"*MAT_006_TITLE", "rubber", "3,1100,2e9,1e6,2e6,10"}, replaced(11, "1,1,3"));
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "3,1100,2e9,1e6,2e6,10", "MAT_006_TITLE"))) << msg;
  EXPECT_TRUE(contains(msg, "material 3")) << msg;
  EXPECT_TRUE(contains(msg, "GI")) << msg;
}

TEST(DeckFem, NonPositiveModulusNamesTheMaterial) {
  Lines lines = with({"*MAT_RIGID", "2,7800,0,0.3"}, replaced(11, "1,1,2"));
  std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "2,7800,0,0.3", "MAT_RIGID"))) << msg;
  EXPECT_TRUE(contains(msg, "material 2: field E")) << msg;
  lines = with({"*MAT_VISCOELASTIC", "3,-1,2e9,1e6"});
  msg = error_of(lines);
  EXPECT_TRUE(contains(msg, "material 3: field RO")) << msg;
  lines = replaced(5, "1,1000,-1e6,0.3");
  msg = error_of(lines);
  EXPECT_TRUE(contains(msg, "bad.k:5: *MAT_ELASTIC")) << msg;
  EXPECT_TRUE(contains(msg, "material 1: field E")) << msg;
}

TEST(DeckFem, RigidMaterialOnSpheresRefused) {
  const Lines lines = with({"*MAT_RIGID", "2,7800,2e11,0.3", "*PART", "balls", "2,0,2", "*NODE", "10,0,0,1",
                            "*ELEMENT_DISCRETE_SPHERE", "10,2,0,0,0.05"});
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "2,0,2", "PART"))) << msg;
  EXPECT_TRUE(contains(msg, "material 2 of part 2 is a *MAT_RIGID")) << msg;
  const Lines visco = with({"*MAT_VISCOELASTIC", "3,1100,2e9,1e6", "*PART", "balls", "2,0,3"});
  EXPECT_TRUE(contains(error_of(visco), "*MAT_VISCOELASTIC")) << error_of(visco);
}

// --- *PART_INERTIA ----------------------------------------------------------

Lines rigid_plate() {
  return with({"*MAT_RIGID", "2,7800,2e11,0.3", "*PART_INERTIA", "plate", "2,1,2", "0.5,0.5,1.0,3.0",
               "0.1,0.01,0.0,0.2,0.0,0.3", "1.0,0.0,0.0,0.0,0.0,2.0", "*NODE", "11,0,0,1", "12,1,0,1",
               "13,1,1,1", "14,0,1,1", "*ELEMENT_SHELL", "7,2,11,12,13,14"});
}

TEST(DeckFem, PartInertiaOfARigidPart) {
  const fem::Model m = parse(rigid_plate()).fem;
  ASSERT_EQ(m.parts.size(), 2u);
  const fem::Part& p = m.parts[1];
  EXPECT_EQ(p.id, 2);
  EXPECT_EQ(p.title, "plate");
  EXPECT_EQ(m.materials[static_cast<size_t>(p.material)].kind, fem::MaterialKind::Rigid);
  EXPECT_TRUE(p.given_inertia);
  EXPECT_DOUBLE_EQ(p.mass, 3.0);
  EXPECT_DOUBLE_EQ(p.centre.x, 0.5);
  EXPECT_DOUBLE_EQ(p.centre.z, 1.0);
  EXPECT_DOUBLE_EQ(p.inertia[0].x, 0.1);
  EXPECT_DOUBLE_EQ(p.inertia[0].y, 0.01);
  EXPECT_DOUBLE_EQ(p.inertia[1].x, 0.01);  // symmetric
  EXPECT_DOUBLE_EQ(p.inertia[1].y, 0.2);
  EXPECT_DOUBLE_EQ(p.inertia[2].z, 0.3);
  // v = VT + VR x (x - c): node 12 at (1, 0, 1), c = (0.5, 0.5, 1), VR = (0, 0, 2)
  const size_t n12 = static_cast<size_t>(m.node_index(12));
  ASSERT_EQ(m.node_id[n12], 12);
  EXPECT_DOUBLE_EQ(m.v0[n12].x, 1.0 + 1.0);  // 1 + (-2 * (-0.5))
  EXPECT_DOUBLE_EQ(m.v0[n12].y, 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(m.w0[n12].z, 2.0);
  EXPECT_EQ(norm2(m.v0[0]), 0.0);  // node 1 is not rigid
  EXPECT_EQ(m.blocks.size(), 2u);
}

TEST(DeckFem, PartInertiaOfADeformablePartRefused) {
  Lines lines = rigid_plate();
  lines[static_cast<size_t>(line_of(lines, "2,1,2") - 1)] = "2,1,1";  // elastic
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "2,1,1", "PART_INERTIA"))) << msg;
  EXPECT_TRUE(contains(msg, "part 2 is not rigid")) << msg;
}

// --- element errors -----------------------------------------------------------

TEST(DeckFemErrors, MissingNode) {
  const Lines lines = replaced(19, "7,1,1,2,3,12");
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, "bad.k:19: *ELEMENT_SHELL: element 7: node 12 is not defined (*NODE)")) << msg;
}

TEST(DeckFemErrors, ZeroThickness) {
  const std::string msg = error_of(replaced(8, "0.0"));
  EXPECT_TRUE(contains(msg, "bad.k:8: *SECTION_SHELL")) << msg;
  EXPECT_TRUE(contains(msg, "section 1: zero thickness")) << msg;
}

TEST(DeckFemErrors, BadElform) {
  const std::string msg = error_of(replaced(7, "1,16"));
  EXPECT_TRUE(contains(msg, "bad.k:7: *SECTION_SHELL")) << msg;
  EXPECT_TRUE(contains(msg, "section 1: ELFORM 16 is not supported")) << msg;
  EXPECT_TRUE(contains(msg, "5 or 9")) << msg;
}

TEST(DeckFemErrors, NipOutOfRangeAndComposite) {
  std::string msg = error_of(replaced(7, "1,2,,11"));
  EXPECT_TRUE(contains(msg, "bad.k:7: *SECTION_SHELL: section 1: field NIP")) << msg;
  msg = error_of(replaced(7, "1,2,,2,,,1"));
  EXPECT_TRUE(contains(msg, "bad.k:7: *SECTION_SHELL: section 1: ICOMP")) << msg;
}

TEST(DeckFemErrors, DuplicateElementId) {
  const std::string msg = error_of(replaced(20, "1,1,2,5,3"));
  EXPECT_TRUE(contains(msg, "bad.k:20: *ELEMENT_SHELL")) << msg;
  EXPECT_TRUE(contains(msg, "element 1 is defined twice")) << msg;
}

TEST(DeckFemErrors, SphereNodeUsedByAShell) {
  const Lines lines = with({"*PART", "balls", "2,0,1", "*ELEMENT_DISCRETE_SPHERE", "5,2,0,0,0.05"});
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, "bad.k:20: *ELEMENT_SHELL: element 2: node 5 is a discrete sphere")) << msg;
}

TEST(DeckFemErrors, ElementOfASpherePart) {
  const Lines lines = with({"*PART", "balls", "2,0,1", "*ELEMENT_SHELL", "9,2,1,2,3,4"});
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "9,2,1,2,3,4", "ELEMENT_SHELL"))) << msg;
  EXPECT_TRUE(contains(msg, "element 9: part 2 is not a shell part")) << msg;
}

TEST(DeckFemErrors, ElementOfAnUndefinedPart) {
  const std::string msg = error_of(replaced(20, "2,8,2,5,3"));
  EXPECT_TRUE(contains(msg, "bad.k:20: *ELEMENT_SHELL: element 2: part 8 is not defined")) << msg;
}

TEST(DeckFemErrors, SpherePartOfAShellSection) {
  const Lines lines = with({"*NODE", "10,0,0,1", "*ELEMENT_DISCRETE_SPHERE", "10,1,0,0,0.05"});
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "10,1,0,0,0.05", "ELEMENT_DISCRETE_SPHERE"))) << msg;
  EXPECT_TRUE(contains(msg, "part 1 of node 10 is a shell part")) << msg;
}

TEST(DeckFemErrors, UndefinedHourglass) {
  const std::string msg = error_of(replaced(11, "1,1,1,0,4"));
  EXPECT_TRUE(contains(msg, "bad.k:11: *PART: hourglass 4 of part 1 is not defined")) << msg;
}

TEST(DeckFemErrors, UnsupportedHourglassForm) {
  const Lines lines = with({"*HOURGLASS", "4,8"}, replaced(11, "1,1,1,0,4"));
  const std::string msg = error_of(lines);
  EXPECT_TRUE(contains(msg, at(lines, "4,8", "HOURGLASS"))) << msg;
  EXPECT_TRUE(contains(msg, "hourglass 4: IHQ 8")) << msg;
}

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
