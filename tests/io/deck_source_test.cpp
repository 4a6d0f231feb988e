// Checks *DEFINE_DE_INJECTION, *DEFINE_DE_ACTIVE_REGION and *DEFINE_BOX
// (io/src/source_keywords.cpp): the fields land in Model::injections and
// Model::active_region, injected ids start above every node, the errors name
// file, line, keyword and field; and a run reports the totals in glstat.csv
// and summary.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "support/deck_text.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

// One sphere part (2) with one sphere (node 40), an injection into it, and
// an active region from box 3 with a 10 % margin along z.
Lines base() {
  return {
      "*KEYWORD",                                                                    // 1
      "*CONTROL_TERMINATION",                                                        // 2
      "0.2",                                                                         // 3
      "*MAT_ELASTIC",                                                                // 4
      "1,2500,1e7,0.3",                                                              // 5
      "*PART",                                                                       // 6
      "grains",                                                                      // 7
      "2,0,1",                                                                       // 8
      "*NODE",                                                                       // 9
      "40,0.02,0.02,0.1",                                                            // 10
      "*ELEMENT_DISCRETE_SPHERE",                                                    // 11
      "40,2,0,0,0.002",                                                              // 12
      "*LOAD_BODY_Z",                                                                // 13
      "0,9.81",                                                                      // 14
      "*DEFINE_DE_INJECTION",                                                        // 15
      fixed_card10({"2", "0", "0.0", "0.0", "0.5", "0.05", "0.04", "0"}),            // 16
      fixed_card10({"0.05", "0.001", "0.002", "0.0", "0.0", "-0.5", "0.0", "0.1"}),  // 17
      fixed_card10({"1", "11"}),                                                     // 18
      "*DEFINE_BOX",                                                                 // 19
      fixed_card10({"3", "-0.1", "0.1", "-0.1", "0.1", "0.2", "0.6"}),               // 20
      "*DEFINE_DE_ACTIVE_REGION",                                                    // 21
      fixed_card10({"3", "1", "0.0", "0.0", "0.1"}),                                 // 22
  };
}

TEST(DeckSources, FieldsLandInTheModel) {
  const world::WorldModel d = parse_deck(join(base()), "src.k");
  ASSERT_EQ(d.dem.injections.size(), 1u);
  const Injection& in = d.dem.injections[0];
  EXPECT_EQ(in.part, 0);
  EXPECT_EQ(in.centre.z, 0.5);
  EXPECT_EQ(in.length_x, 0.05);
  EXPECT_EQ(in.length_y, 0.04);
  EXPECT_EQ(in.mass_rate, 0.05);
  EXPECT_EQ(in.r_min, 0.001);
  EXPECT_EQ(in.r_max, 0.002);
  EXPECT_EQ(in.velocity.z, -0.5);
  EXPECT_EQ(in.t_end, 0.1);
  EXPECT_EQ(in.radii, Injection::Radii::Gaussian);
  EXPECT_EQ(in.seed, 11u);
  EXPECT_EQ(d.dem.first_injected_id, 41);
  ASSERT_TRUE(d.dem.active_region.active);
  EXPECT_DOUBLE_EQ(d.dem.active_region.lo.z, 0.2 - 0.1 * 0.4);  // ZM times the box's length
  EXPECT_DOUBLE_EQ(d.dem.active_region.hi.z, 0.6 + 0.1 * 0.4);
  EXPECT_EQ(d.dem.active_region.lo.x, -0.1);
}

TEST(DeckSources, DefaultsWithoutCard3) {
  Lines l = base();
  l.erase(l.begin() + 17);
  const world::WorldModel d = parse_deck(join(l), "src.k");
  EXPECT_EQ(d.dem.injections[0].radii, Injection::Radii::Uniform);
  EXPECT_EQ(d.dem.injections[0].seed, 1u);  // the injection's number
}

TEST(DeckSources, ErrorsNameTheLineAndField) {
  Lines l = base();
  l[15] = fixed_card10({"2", "0", "0.0", "0.0", "0.5", "0.05", "0.04", "5"});
  EXPECT_TRUE(contains(error_of(l), "bad.k:16: *DEFINE_DE_INJECTION: field CID")) << error_of(l);
  l = base();
  l[16] = fixed_card10({"0.05", "0.003", "0.002"});
  EXPECT_TRUE(contains(error_of(l), "bad.k:17: *DEFINE_DE_INJECTION: field RMAX")) << error_of(l);
  l = base();
  l[16] = fixed_card10({"0.05", "0.001", "0.03"});
  EXPECT_TRUE(contains(error_of(l), "does not fit")) << error_of(l);
  l = base();
  l[15] = fixed_card10({"9", "0", "0.0", "0.0", "0.5", "0.05", "0.04", "0"});
  EXPECT_TRUE(contains(error_of(l), "part 9 is not a sphere part")) << error_of(l);
  l = base();
  l[17] = fixed_card10({"2"});
  EXPECT_TRUE(contains(error_of(l), "field IFUNC")) << error_of(l);
  l = base();
  l[21] = fixed_card10({"3", "0"});
  EXPECT_TRUE(contains(error_of(l), "bad.k:22: *DEFINE_DE_ACTIVE_REGION: field TYPE = 0")) << error_of(l);
  l = base();
  l[21] = fixed_card10({"4", "1"});
  EXPECT_TRUE(contains(error_of(l), "box 4 is not defined")) << error_of(l);
  l = base();
  l[19] = fixed_card10({"3", "0.1", "-0.1", "-0.1", "0.1", "0.2", "0.6"});
  EXPECT_TRUE(contains(error_of(l), "bad.k:20: *DEFINE_BOX: field XMX must exceed XMN")) << error_of(l);
}

using DeckSourcesRun = TempDir;

TEST_F(DeckSourcesRun, ARunReportsInjectedAndRemovedTotals) {
  RunOptions opt;
  opt.out_dir = dir.string();
  const Summary s = run_case(parse_deck(join(base()), "src.k"), opt);
  ASSERT_EQ(s.status, "ok") << s.message;
  // 0.05 kg/s for 0.1 s: 5 g, within half a sphere of 2 mm.
  EXPECT_NEAR(s.injected_mass, 0.005, 0.5 * 2500.0 * 4.18879 * 8e-9);
  EXPECT_GT(s.injected, 50);
  EXPECT_GT(s.removed_mass, 0.0);  // node 40 falls out of the region, and more
  const std::string json = slurp(dir / "summary.json");
  EXPECT_EQ(json_value(json, "injected"), std::to_string(s.injected));
  const std::vector<std::string> rows = split(slurp(dir / "glstat.csv"), '\n');
  const std::vector<std::string> head = split(rows.front(), ',');
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  ASSERT_LT(column("injected_mass"), head.size());
  ASSERT_LT(column("removed_mass"), head.size());
  const std::vector<std::string> last = split(rows.back(), ',');
  EXPECT_NEAR(std::stod(last.at(column("injected_mass"))), s.injected_mass, 1e-9 * s.injected_mass);  // %.9e
  EXPECT_EQ(std::stoll(last.at(column("injected"))), s.injected);
}

}  // namespace
}  // namespace demfem::io
