// The discrete elements' keywords (io/src/fem_discrete.cpp): *SECTION_DISCRETE,
// *MAT_SPRING_ELASTIC / *MAT_DAMPER_VISCOUS / *MAT_SPRING_NONLINEAR_ELASTIC
// (and their *MAT_Snn names), *ELEMENT_DISCRETE; what they become in the
// fem::Model, and the errors that name the card. The springs' physics:
// tests/fem/discrete_test.cpp, tests/validation/pile_wave_test.cpp.
#include "demfem/fem/structure.hpp"
#include "io/deck_fem_support.hpp"

namespace demfem::io {
namespace {

// The sheet of the base deck and the rigid plate above it (rigid_plate()),
// joined by a spring from node 3 (the sheet) to node 13 (the plate).
Lines spring(const Lines& material, const std::string& element = "1,5,3,13", Lines more = {}) {
  Lines extra = {"*SECTION_DISCRETE", "5", "*PART", "cushion", "5,5,7"};
  extra.insert(extra.end(), material.begin(), material.end());
  extra.insert(extra.end(), {"*ELEMENT_DISCRETE", element});
  extra.insert(extra.end(), more.begin(), more.end());
  return with(extra, rigid_plate());
}

TEST(DeckDiscrete, SpringDamperAndCurveBecomeTheirElements) {
  const world::WorldModel d = parse(spring({"*MAT_SPRING_ELASTIC", "7,2.5e4"}));
  ASSERT_EQ(d.fem.discretes.size(), 1u);
  const fem::DiscreteElement& e = d.fem.discretes[0];
  EXPECT_EQ(e.id, 1);
  EXPECT_EQ(e.part_id, 5);
  EXPECT_EQ(d.fem.node_id[static_cast<size_t>(e.n1)], 3);
  EXPECT_EQ(d.fem.node_id[static_cast<size_t>(e.n2)], 13);
  EXPECT_EQ(e.scale, 1.0);  // S blank: 1
  EXPECT_EQ(e.offset, 0.0);
  ASSERT_EQ(d.fem.discrete_materials.size(), 1u);
  EXPECT_EQ(d.fem.discrete_materials[0].kind, fem::DiscreteMaterial::Kind::SpringElastic);
  EXPECT_EQ(d.fem.discrete_materials[0].k, 2.5e4);
  // The part of springs is not an FE shell part: the structure's parts are the deck's shell parts.
  EXPECT_EQ(d.fem.part_index(5), -1);
  // LS-DYNA's fixed columns: EID, PID, N1, N2, VID in 8, S in 16, PF in 8, OFFSET in 16.
  const world::WorldModel fixed =
      parse(spring({"*MAT_S02", "7,40.0"},
                   "       2       5       3      13       0             0.5       0          0.002"));
  ASSERT_EQ(fixed.fem.discretes.size(), 1u);
  EXPECT_EQ(fixed.fem.discretes[0].id, 2);
  EXPECT_EQ(fixed.fem.discretes[0].scale, 0.5);
  EXPECT_EQ(fixed.fem.discretes[0].offset, 0.002);
  EXPECT_EQ(fixed.fem.discrete_materials[0].kind, fem::DiscreteMaterial::Kind::DamperViscous);
  EXPECT_EQ(fixed.fem.discrete_materials[0].dc, 40.0);
  const world::WorldModel curved = parse(spring(
      {"*MAT_SPRING_NONLINEAR_ELASTIC", "7,8", "*DEFINE_CURVE", "8", "-1.0,-1e5", "0.0,0.0", "1.0,0.0"}));
  ASSERT_EQ(curved.fem.discrete_materials.size(), 1u);
  EXPECT_EQ(curved.fem.discrete_materials[0].kind, fem::DiscreteMaterial::Kind::SpringNonlinearElastic);
  ASSERT_GE(curved.fem.discrete_materials[0].curve, 0);
  EXPECT_EQ(curved.loading.curves[static_cast<size_t>(curved.fem.discrete_materials[0].curve)].id, 8);
  EXPECT_EQ(curved.fem.discrete_materials[0].rate_curve, -1);
}

TEST(DeckDiscrete, TheRunStepsTheSpring) {
  // The plate 1 above the sheet, pre-tensioned by 1 mm: the spring pulls
  // node 13 toward node 3 from the first step.
  const world::WorldModel d = parse(spring({"*MAT_SPRING_ELASTIC", "7,2.5e4"}, "1,5,3,13,0,1.0,0,0.001"));
  fem::Structure s(d.fem, d.loading);
  const double f = s.discretes().force(0, s.positions().data(), s.velocities().data());
  EXPECT_NEAR(f, 2.5e4 * 0.001, 1e-9);
  ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
}

struct Bad {
  Lines lines;
  std::string card;     // the text of the card the error names
  std::string keyword;  // its keyword
  std::string message;
};

TEST(DeckDiscrete, BadCardsAreRefusedNamingThem) {
  const Lines k = {"*MAT_SPRING_ELASTIC", "7,2.5e4"};
  const std::vector<Bad> cases = {
      {spring(k, "1,5,3,13,2"), "1,5,3,13,2", "ELEMENT_DISCRETE",
       "field VID (an orientation) is not supported"},
      {spring(k, "1,5,3,99"), "1,5,3,99", "ELEMENT_DISCRETE",
       "node 99 is not a node of a shell or rigid part"},
      {spring(k, "1,5,3"), "1,5,3", "ELEMENT_DISCRETE", "fields N1 and N2 must be positive node ids"},
      {spring(k, "1,1,3,13"), "1,1,3,13", "ELEMENT_DISCRETE", "part 1 is a shell part"},
      {spring(k, "1,6,3,13"), "1,6,3,13", "ELEMENT_DISCRETE", "part 6 is not defined (*PART)"},
      {spring(k, "1,5,3,13", {"*ELEMENT_DISCRETE", "1,5,4,13"}), "1,5,4,13", "ELEMENT_DISCRETE",
       "discrete element 1 is defined twice"},
      {spring({"*MAT_SPRING_ELASTIC", "7,-1.0"}), "7,-1.0", "MAT_SPRING_ELASTIC", "field K must be >= 0"},
      {spring({"*MAT_SPRING_NONLINEAR_ELASTIC", "7"}), "7", "MAT_SPRING_NONLINEAR_ELASTIC", "field LCD"},
      {spring({"*MAT_SPRING_NONLINEAR_ELASTIC", "7,8"}), "7,8", "MAT_SPRING_NONLINEAR_ELASTIC", "curve 8"},
      {spring({"*MAT_RIGID", "7,7800,2e11,0.3"}), "5,5,7", "PART", "a part of discrete elements needs"},
      {spring(k, "1,5,3,13", {"*PART", "cushion2", "6,5,1", "*ELEMENT_DISCRETE", "2,6,4,13"}), "6,5,1",
       "PART", "material 1 of part 6 is a *MAT_ELASTIC"},
      {spring(k, "1,5,3,13", {"*SECTION_DISCRETE", "5,0"}), "5,0", "SECTION_DISCRETE",
       "section 5 is defined twice"},
  };
  for (const Bad& c : cases) {
    const std::string msg = error_of(c.lines);
    EXPECT_TRUE(contains(msg, c.message)) << msg;
    EXPECT_TRUE(contains(msg, at(c.lines, c.card, c.keyword))) << msg;  // file, line and keyword
  }
  const Lines base_spring = spring(k);
  const int section = line_of(base_spring, "*SECTION_DISCRETE") + 1;
  const Lines dro = replaced(section, "5,1", base_spring);
  EXPECT_TRUE(contains(error_of(dro), "DRO 1 is not supported")) << error_of(dro);
  EXPECT_TRUE(contains(error_of(dro), at(dro, "5,1", "SECTION_DISCRETE"))) << error_of(dro);
  const Lines limit = replaced(section, "5,0,0,0,0.01", base_spring);
  EXPECT_TRUE(contains(error_of(limit), "field CL is not supported")) << error_of(limit);
  // A sphere part given a spring's material is told what the material is.
  Lines sphere = spring(k);
  sphere.insert(sphere.end() - 1, {"*PART", "balls", "8,0,7"});
  EXPECT_TRUE(contains(error_of(sphere), "is a *MAT_SPRING_ELASTIC")) << error_of(sphere);
}

}  // namespace
}  // namespace demfem::io
