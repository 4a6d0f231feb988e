// Checks *DEFINE_DE_TO_SURFACE_COUPLING (io/src/coupling_keywords.cpp): each
// field lands in WorldModel::couplings, the sets, parts and curves are resolved,
// and the errors name file, line, keyword and field.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/io/deck.hpp"
#include "support/deck_text.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;
using coupling::CouplingDefinition;

// Shell parts 1 (a quad) and 4 (a triangle), sphere parts 2 (nodes 10, 11)
// and 3 (nodes 12, 13), a node used by nothing (20), node set 1 of spheres,
// node set 2 with a shell node, part sets 5 (spheres) and 6 (shells), curves 7 and 8.
Lines base() {
  return {
      "*KEYWORD",                  // 1
      "*CONTROL_TERMINATION",      // 2
      "1.0",                       // 3
      "*MAT_ELASTIC",              // 4
      "1,1000,1e6,0.3",            // 5
      "*SECTION_SHELL",            // 6
      "1,2",                       // 7
      "0.01",                      // 8
      "*PART",                     // 9
      "sheet",                     // 10
      "1,1,1",                     // 11
      "*PART",                     // 12
      "balls",                     // 13
      "2,0,1",                     // 14
      "*PART",                     // 15
      "more balls",                // 16
      "3,0,1",                     // 17
      "*PART",                     // 18
      "plate",                     // 19
      "4,1,1",                     // 20
      "*NODE",                     // 21
      "1,0,0,0",                   // 22
      "2,1,0,0",                   // 23
      "3,1,1,0",                   // 24
      "4,0,1,0",                   // 25
      "5,2,0,0",                   // 26
      "10,0.5,0.5,0.1",            // 27
      "11,0.2,0.2,0.1",            // 28
      "12,0.8,0.8,0.1",            // 29
      "13,0.5,0.2,0.3",            // 30
      "20,5,5,5",                  // 31
      "*ELEMENT_SHELL",            // 32
      "1,1,1,2,3,4",               // 33
      "2,4,2,5,3",                 // 34
      "*ELEMENT_DISCRETE_SPHERE",  // 35
      "12,3,0,0,0.05",             // 36
      "10,2,0,0,0.05",             // 37
      "13,3,0,0,0.05",             // 38
      "11,2,0,0,0.05",             // 39
      "*SET_NODE_LIST",            // 40
      "1",                         // 41
      "12,10",                     // 42
      "*SET_NODE_LIST",            // 43
      "2",                         // 44
      "10,1",                      // 45
      "*SET_PART_LIST",            // 46
      "5",                         // 47
      "3,2",                       // 48
      "*SET_PART_LIST",            // 49
      "6",                         // 50
      "4,1",                       // 51
      "*DEFINE_CURVE",             // 52
      "7",                         // 53
      "0,0",                       // 54
      "1,1",                       // 55
      "*DEFINE_CURVE",             // 56
      "8",                         // 57
      "0,1",                       // 58
      "1,2",                       // 59
      "*END",                      // 60
  };
}

// The keyword line of a coupling appended by with(): its cards follow.
constexpr int kKeywordLine = 60;
constexpr int kCard1 = kKeywordLine + 1, kCard2 = kKeywordLine + 2, kCard4 = kKeywordLine + 3;

// `extra` inserted before *END.
Lines with(const Lines& extra, Lines lines = base()) {
  lines.insert(lines.end() - 1, extra.begin(), extra.end());
  return lines;
}
// A *DEFINE_DE_TO_SURFACE_COUPLING block with these cards.
Lines coupling_deck(const Lines& cards) {
  Lines block = {"*DEFINE_DE_TO_SURFACE_COUPLING"};
  block.insert(block.end(), cards.begin(), cards.end());
  return with(block);
}

world::WorldModel parse(const Lines& lines) { return parse_deck(join(lines), "dc.k"); }

const CouplingDefinition& only(const world::WorldModel& d) {
  EXPECT_EQ(d.couplings.size(), 1u);
  return d.couplings.at(0);
}

std::string at(int line, const std::string& keyword = "DEFINE_DE_TO_SURFACE_COUPLING") {
  return "bad.k:" + std::to_string(line) + ": *" + keyword + ": ";
}

// Expects the error to start with file:line: *keyword and to hold each of `parts`.
void expect_error(const Lines& cards, int line, const std::vector<std::string>& parts) {
  const std::string e = error_of(coupling_deck(cards));
  EXPECT_TRUE(contains(e, at(line))) << e;
  for (const std::string& p : parts) EXPECT_TRUE(contains(e, p)) << e << "\n  lacks: " << p;
}

// --- fields -----------------------------------------------------------------

void expect_full(const CouplingDefinition& c) {
  EXPECT_EQ(c.desid, 5);
  EXPECT_EQ(c.surfid, 6);
  EXPECT_EQ(c.destyp, 2);
  EXPECT_EQ(c.surftyp, 0);
  EXPECT_DOUBLE_EQ(c.frics, 0.3);
  EXPECT_DOUBLE_EQ(c.fricd, 0.1);
  EXPECT_DOUBLE_EQ(c.damp, 0.2);
  EXPECT_EQ(c.bsort, 50);
  EXPECT_EQ(c.lcvx, 0);  // curve 7: the first *DEFINE_CURVE
  EXPECT_EQ(c.lcvy, 1);  // curve 8
  EXPECT_EQ(c.lcvz, -1);
  EXPECT_DOUBLE_EQ(c.sfp, 2.0);
  EXPECT_DOUBLE_EQ(c.sft, 0.5);
  EXPECT_DOUBLE_EQ(c.birth, 0.1);
  EXPECT_DOUBLE_EQ(c.death, 0.9);
  EXPECT_EQ(c.spheres, (std::vector<int64_t>{10, 11, 12, 13}));
  EXPECT_EQ(c.surface_parts, (std::vector<int32_t>{0, 1}));  // parts 1 and 4, in *PART order
}

TEST(DeckCoupling, FixedFormatFieldsLandInTheDefinition) {
  const world::WorldModel d = parse(coupling_deck({
      "$    DESID    SURFID    DESTYP   SURFTYP",
      fixed_card10({"5", "6", "2", "0"}),
      "$    FRICS     FRICD      DAMP     BSORT      LCVX      LCVY      LCVZ     WEARC",
      fixed_card10({"0.3", "0.1", "0.2", "50", "7", "8", "0", "0"}),
      "$      SFP       SFT   CID_RCF        BT        DT",
      fixed_card10({"2.0", "0.5", "0", "0.1", "0.9"}),
  }));
  expect_full(only(d));
  EXPECT_TRUE(d.warnings.empty());
}

TEST(DeckCoupling, FreeFormatFieldsLandInTheDefinition) {
  expect_full(only(parse(coupling_deck({"5,6,2,0", "0.3,0.1,0.2,50,7,8,,0", "2.0,0.5,0,0.1,0.9"}))));
}

TEST(DeckCoupling, OlderFieldNamesReadTheSamePositions) {
  // SLAVE, MASTER, STYPE, MTYPE are DESID, SURFID, DESTYP, SURFTYP: the
  // names are only the comment over the card.
  expect_full(only(parse(coupling_deck({
      "$    SLAVE    MASTER     STYPE     MTYPE",
      fixed_card10({"5", "6", "2", "0"}),
      fixed_card10({"0.3", "0.1", "0.2", "50", "7", "8", "", "0"}),
      fixed_card10({"2.0", "0.5", "", "0.1", "0.9"}),
  }))));
}

TEST(DeckCoupling, TitleCardComesFirst) {
  const world::WorldModel d = parse(with({"*DEFINE_DE_TO_SURFACE_COUPLING_TITLE", "hopper wall", "5,6,2,0",
                                          "0.3,0.1,0.2,50,7,8,0,0", "2.0,0.5,0,0.1,0.9"}));
  expect_full(only(d));
}

TEST(DeckCoupling, Defaults) {
  for (const Lines& cards : {Lines{"11,1,1,1"}, Lines{"11,1,1,1", ""}, Lines{"11,1,1,1", "0,0,0,0,0,0,0,0"},
                             Lines{"11,1,1,1", "", "0,,0,0,0"}, Lines{"11,1,1,1", "", ""}}) {
    const world::WorldModel d = parse(coupling_deck(cards));
    const CouplingDefinition& c = only(d);
    EXPECT_DOUBLE_EQ(c.frics, 0.0);
    EXPECT_DOUBLE_EQ(c.fricd, 0.0);
    EXPECT_DOUBLE_EQ(c.damp, 0.0);
    EXPECT_EQ(c.bsort, 100);  // blank or 0
    EXPECT_EQ(c.lcvx, -1);
    EXPECT_EQ(c.lcvy, -1);
    EXPECT_EQ(c.lcvz, -1);
    EXPECT_DOUBLE_EQ(c.sfp, 1.0);  // blank or 0
    EXPECT_DOUBLE_EQ(c.sft, 1.0);  // blank
    EXPECT_DOUBLE_EQ(c.birth, 0.0);
    EXPECT_DOUBLE_EQ(c.death, 1e20);  // blank or 0
    EXPECT_EQ(c.spheres, (std::vector<int64_t>{11}));
    EXPECT_EQ(c.surface_parts, (std::vector<int32_t>{0}));  // part 1
  }
}

TEST(DeckCoupling, ExplicitZeroShellThicknessScaleIsKept) {
  EXPECT_DOUBLE_EQ(only(parse(coupling_deck({"11,1,1,1", "", "1,0"}))).sft, 0.0);
  EXPECT_DOUBLE_EQ(only(parse(coupling_deck({"11,1,1,1", "", "1,2.5"}))).sft, 2.5);
}

TEST(DeckCoupling, EachSphereTarget) {
  auto spheres = [](const std::string& card1) { return only(parse(coupling_deck({card1}))).spheres; };
  EXPECT_EQ(spheres("1,1,0,1"), (std::vector<int64_t>{10, 12}));          // DESTYP 0: node set
  EXPECT_EQ(spheres("13,1,1,1"), (std::vector<int64_t>{13}));             // DESTYP 1: node
  EXPECT_EQ(spheres("5,1,2,1"), (std::vector<int64_t>{10, 11, 12, 13}));  // DESTYP 2: part set
  EXPECT_EQ(spheres("3,1,3,1"), (std::vector<int64_t>{12, 13}));          // DESTYP 3: part
  EXPECT_EQ(only(parse(coupling_deck({"1,1,,1"}))).destyp, 0);            // blank DESTYP: a node set
}

TEST(DeckCoupling, EachSurfaceTarget) {
  auto parts = [](const std::string& card1) { return only(parse(coupling_deck({card1}))).surface_parts; };
  EXPECT_EQ(parts("1,6,0,0"), (std::vector<int32_t>{0, 1}));  // SURFTYP 0: part set
  EXPECT_EQ(parts("1,6,0"), (std::vector<int32_t>{0, 1}));    // blank SURFTYP: a part set
  EXPECT_EQ(parts("1,4,0,1"), (std::vector<int32_t>{1}));     // SURFTYP 1: part
  EXPECT_EQ(parts("1,1,0,1"), (std::vector<int32_t>{0}));
}

TEST(DeckCoupling, CouplingsKeepDeckOrder) {
  const world::WorldModel d = parse(with(
      {"*DEFINE_DE_TO_SURFACE_COUPLING", "3,4,3,1", "*DEFINE_DE_TO_SURFACE_COUPLING", "2,1,3,1", "0.5"}));
  ASSERT_EQ(d.couplings.size(), 2u);
  EXPECT_EQ(d.couplings[0].spheres, (std::vector<int64_t>{12, 13}));
  EXPECT_EQ(d.couplings[0].surface_parts, (std::vector<int32_t>{1}));
  EXPECT_EQ(d.couplings[1].spheres, (std::vector<int64_t>{10, 11}));
  EXPECT_EQ(d.couplings[1].surface_parts, (std::vector<int32_t>{0}));
  EXPECT_DOUBLE_EQ(d.couplings[1].frics, 0.5);
}

TEST(DeckCoupling, BeltCurvesAreTheFeModelsCurves) {
  const world::WorldModel d = parse(coupling_deck({"1,1,0,1", "0,0,0,0,8,0,7"}));
  const CouplingDefinition& c = only(d);
  ASSERT_EQ(d.loading.curves.size(), 2u);
  EXPECT_EQ(c.lcvx, 1);
  EXPECT_EQ(c.lcvy, -1);
  EXPECT_EQ(c.lcvz, 0);
  EXPECT_EQ(d.loading.curves[static_cast<size_t>(c.lcvx)].id, 8);
  EXPECT_EQ(d.loading.curves[static_cast<size_t>(c.lcvz)].id, 7);
  EXPECT_EQ(d.loading.curves[static_cast<size_t>(c.lcvx)].id, 8);
}

TEST(DeckCoupling, ADeckWithoutTheKeywordHasNoCouplings) {
  const world::WorldModel d = parse(base());
  EXPECT_TRUE(d.couplings.empty());
  EXPECT_TRUE(d.warnings.empty());
}

TEST(DeckCoupling, AnEmptySphereTargetWarns) {
  // Sphere part 9 has no spheres: a coupling of nothing, kept, with a warning.
  const world::WorldModel d = parse(with({"*PART", "no balls", "9,0,1"}, coupling_deck({"9,1,3,1"})));
  EXPECT_TRUE(only(d).spheres.empty());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_TRUE(contains(d.warnings[0], "dc.k:" + std::to_string(kCard1))) << d.warnings[0];
  EXPECT_TRUE(contains(d.warnings[0], "no spheres")) << d.warnings[0];
}

// --- errors -----------------------------------------------------------------

TEST(DeckCoupling, UnknownSets) {
  expect_error({"9,1,0,1"}, kCard1, {"field DESID", "node set 9 is not defined (*SET_NODE_LIST)"});
  expect_error({"9,1,2,1"}, kCard1, {"field DESID", "part set 9 is not defined (*SET_PART_LIST)"});
  expect_error({"1,9,0,0"}, kCard1, {"field SURFID", "part set 9 is not defined (*SET_PART_LIST)"});
}

TEST(DeckCoupling, UnknownParts) {
  expect_error({"9,1,3,1"}, kCard1, {"field DESID", "part 9 is not defined (*PART)"});
  expect_error({"1,9,0,1"}, kCard1, {"field SURFID", "part 9 is not defined (*PART)"});
  // In a part set.
  const Lines sets = {"*SET_PART_LIST", "7", "1,9"};
  const std::string e = error_of(with(sets, coupling_deck({"1,7,0,0"})));
  EXPECT_TRUE(contains(e, at(kCard1))) << e;
  EXPECT_TRUE(contains(e, "field SURFID: part set 7: part 9 is not defined")) << e;
}

TEST(DeckCoupling, SurfacePartMustBeAShellPart) {
  expect_error({"1,2,0,1"}, kCard1, {"field SURFID", "part 2 is not a shell part"});
  const std::string e = error_of(with({"*SET_PART_LIST", "7", "1,3"}, coupling_deck({"1,7,0,0"})));
  EXPECT_TRUE(contains(e, at(kCard1))) << e;
  EXPECT_TRUE(contains(e, "part set 7: part 3 is not a shell part")) << e;
}

TEST(DeckCoupling, SpherePartMustHoldSpheres) {
  expect_error({"1,1,3,1"}, kCard1,
               {"field DESID", "part 1 is a shell part, not a part of discrete spheres"});
  expect_error({"6,1,2,1"}, kCard1, {"field DESID", "part set 6: part 1 is a shell part"});
}

TEST(DeckCoupling, NodesMustBeSpheres) {
  expect_error({"1,1,1,1"}, kCard1, {"field DESID", "node 1 is not a discrete sphere"});    // a shell node
  expect_error({"20,1,1,1"}, kCard1, {"field DESID", "node 20 is not a discrete sphere"});  // a bare node
  expect_error({"99,1,1,1"}, kCard1, {"field DESID", "node 99 is not defined (*NODE)"});
  expect_error({"2,1,0,1"}, kCard1, {"field DESID", "node set 2: node 1 is not a discrete sphere"});
}

TEST(DeckCoupling, BadTypes) {
  expect_error({"1,1,4,1"}, kCard1, {"field DESTYP = 4 is not supported"});
  expect_error({"1,1,-1,1"}, kCard1, {"field DESTYP = -1 is not supported"});
  expect_error({"1,1,0,2"}, kCard1, {"field SURFTYP = 2 is not supported"});
  expect_error({"0,1,0,1"}, kCard1, {"field DESID must be a positive id"});
  expect_error({"1,,0,1"}, kCard1, {"field SURFID must be a positive id"});
}

TEST(DeckCoupling, UnsupportedOptions) {
  expect_error({"1,1,0,1", "0,0,0,0,0,0,0,1"}, kCard2, {"field WEARC (wear) is not supported"});
  expect_error({"1,1,0,1", "", "1,1,2"}, kCard4, {"field CID_RCF", "is not supported"});
}

TEST(DeckCoupling, BadValues) {
  expect_error({"1,1,0,1", "0,0,0,-5"}, kCard2, {"field BSORT must not be negative"});
  expect_error({"1,1,0,1", "0,0,1.5"}, kCard2, {"field DAMP", "must lie in [0, 1]"});
  expect_error({"1,1,0,1", "0,0,-0.1"}, kCard2, {"field DAMP", "must lie in [0, 1]"});
  expect_error({"1,1,0,1", "-0.1"}, kCard2, {"field FRICS", "must not be negative"});
  expect_error({"1,1,0,1", "0,-0.1"}, kCard2, {"field FRICD", "must not be negative"});
  expect_error({"1,1,0,1", "0,0,0,0,-7"}, kCard2, {"field LCVX must be a curve id"});
  expect_error({"1,1,0,1", "", "-1"}, kCard4, {"field SFP", "must be positive"});
  expect_error({"1,1,0,1", "", "1,-0.5"}, kCard4, {"field SFT", "must not be negative"});
  expect_error({"1,1,0,1", "", "1,1,0,0.5,0.2"}, kCard4, {"field DT", "later than BT"});
  expect_error({"x,1,0,1"}, kCard1, {"field DESID = 'x'"});
}

TEST(DeckCoupling, UndefinedCurve) {
  expect_error({"1,1,0,1", "0,0,0,0,7,0,99"}, kCard2,
               {"field LCVZ: curve 99 is not defined (*DEFINE_CURVE)"});
  expect_error({"1,1,0,1", "0,0,0,0,0,42"}, kCard2, {"field LCVY: curve 42 is not defined"});
}

TEST(DeckCoupling, CardCount) {
  const std::string e = error_of(with({"*DEFINE_DE_TO_SURFACE_COUPLING"}));
  EXPECT_TRUE(contains(e, at(kKeywordLine))) << e;
  EXPECT_TRUE(contains(e, "expects card 1")) << e;
  expect_error({"1,1,0,1", "", "", "1"}, kCard4 + 1, {"unexpected extra card"});
  const std::string t = error_of(with({"*DEFINE_DE_TO_SURFACE_COUPLING_TITLE", "only a title"}));
  EXPECT_TRUE(contains(t, at(kKeywordLine, "DEFINE_DE_TO_SURFACE_COUPLING_TITLE"))) << t;
  EXPECT_TRUE(contains(t, "expects a title card and card 1")) << t;
}

TEST(DeckCoupling, TitledErrorsNameTheTitledKeyword) {
  const std::string e = error_of(with({"*DEFINE_DE_TO_SURFACE_COUPLING_TITLE", "wall", "1,1,0,1", "0,0,2"}));
  EXPECT_TRUE(contains(e, at(kCard4, "DEFINE_DE_TO_SURFACE_COUPLING_TITLE"))) << e;
  EXPECT_TRUE(contains(e, "field DAMP")) << e;
}

}  // namespace
}  // namespace demfem::io
