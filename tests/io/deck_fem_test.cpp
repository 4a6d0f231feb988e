// Checks the FE keywords of io/src/deck.cpp (fem_keywords.cpp, fem_build.cpp):
// the shells, sections, parts and materials land in WorldModel::fem, and the errors name file, line,
// keyword and id.
#include <gtest/gtest.h>

#include "io/deck_fem_support.hpp"

namespace demfem::io {
namespace {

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

TEST(DeckFem, MatMooneyRivlinRubberConstants) {
  // Card 1 MID, RO, PR, A, B, REF; card 2 (SGL, SW, ST, LCID) blank; E = 6 (A + B).
  const fem::Model m =
      parse(with({"*MAT_MOONEY-RIVLIN_RUBBER", "4,1100,0.495,2e5,5e4", ",,,"}, replaced(11, "1,1,4"))).fem;
  const fem::Material& r = m.materials[0];
  EXPECT_EQ(r.kind, fem::MaterialKind::Rubber);
  EXPECT_DOUBLE_EQ(r.density, 1100.0);
  EXPECT_DOUBLE_EQ(r.poisson, 0.495);
  EXPECT_DOUBLE_EQ(r.mooney_rivlin_a, 2e5);
  EXPECT_DOUBLE_EQ(r.mooney_rivlin_b, 5e4);
  EXPECT_DOUBLE_EQ(r.youngs, 6.0 * 2.5e5);
  // The *MAT_027 name, titled, with no card 2.
  const fem::Model t = parse(with({"*MAT_027_TITLE", "latex", "4,1100,0.5,2e5"}, replaced(11, "1,1,4"))).fem;
  EXPECT_EQ(t.materials[0].kind, fem::MaterialKind::Rubber);
  EXPECT_DOUBLE_EQ(t.materials[0].mooney_rivlin_b, 0.0);
}

TEST(DeckFem, MatMooneyRivlinRubberRefusesWhatItCannotDo) {
  struct Case {
    std::vector<std::string> cards;
    const char* says;
  };
  const Case cases[] = {
      {{"4,1100,0.3,2e5,5e4"}, "material 4: field PR must lie in [0.49, 0.5]"},
      {{"4,1100,0.49,0,0"}, "material 4: field A and B must not both be zero"},
      {{"4,1100,0.49,2e5,-1"}, "material 4: field B must not be negative"},
      {{"4,1100,0.49,2e5,0,1"}, "field REF"},
      {{"4,1100,0.49,2e5,0", "0.1,0.01,0.001,7"}, "field LCID"},
      {{"4,-1,0.49,2e5,0"}, "material 4: field RO"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> block = {"*MAT_MOONEY-RIVLIN_RUBBER"};
    block.insert(block.end(), c.cards.begin(), c.cards.end());
    const Lines lines = with(block, replaced(11, "1,1,4"));
    const std::string msg = error_of(lines);
    EXPECT_TRUE(contains(msg, c.says)) << msg;
    EXPECT_TRUE(contains(msg, "MAT_MOONEY-RIVLIN_RUBBER")) << msg;
  }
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

}  // namespace
}  // namespace demfem::io
