// Checks the preparation keywords (io/src/lab_keywords.cpp) and specimen.k
// (io/src/specimen.cpp): a deck generates spheres in a region and grows
// them to a solid fraction; the run writes specimen.k, which a test deck
// *INCLUDEs to start from the same spheres bit for bit; a run that ends
// short of its target is an error and writes none; bad cards are refused
// naming file, line and field.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "demfem/io/deck.hpp"
#include "demfem/io/output.hpp"
#include "demfem/io/run_case.hpp"
#include "demfem/world/world.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;
using Specimen = TempDir;

// 250 spheres in a periodic 16 mm cell grown to a solid fraction of 0.45
// (from about 0.25) at RATE 2 per second.
std::string prep_deck(const std::string& endtim) {
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + endtim +
         "\n*CONTROL_DISCRETE_ELEMENT\n0.5,0.5,0.0\n"
         "*MAT_ELASTIC\n1,2500.0,1.0e8,0.3\n*PART\ngrains\n3,0,1\n"
         "*DEMFEM_DOMAIN\n0,0.016,0,0.016,0,0.016,1,1,1\n"
         "*DEMFEM_MEASURE_REGION\n1,1,0\n0,0,0,0.016,0.016,0.016\n"
         "*DEMFEM_GENERATE\n3,250,0.9e-3,1.1e-3,5,1\n"
         "*DEMFEM_RADIUS_EXPANSION\n1,1,0.45,2.0\n*END\n";
}

// A test deck: its own material (another density) and the specimen.
std::string test_deck(const std::string& specimen) {
  return "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-3\n*MAT_ELASTIC\n1,1000.0,1.0e8,0.3\n*PART\ngrains\n3,0,1\n"
         "*DEMFEM_DOMAIN\n0,0.016,0,0.016,0,0.016,1,1,1\n*INCLUDE\n" +
         specimen + "\n*END\n";
}

TEST_F(Specimen, APreparedSpecimenIsReadBackBitForBit) {
  world::World w(parse_deck(prep_deck("0.3"), (dir / "prep.k").string()));
  EXPECT_EQ(w.dem().size(), 250u);
  while (!w.finished()) ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
  EXPECT_GE(w.expansion_value(), 0.45);
  EXPECT_GT(w.expansion_reached_time(), 0.0);
  write_specimen(w, (dir / "specimen.k").string());
  const world::WorldModel t = parse_deck(test_deck("specimen.k"), (dir / "test.k").string());
  const Particles& a = w.dem().particles();
  const Particles& b = t.spheres;
  ASSERT_EQ(b.size(), a.size());
  std::vector<Vec3> v, om;
  w.dem().synchronous_velocities(v, om);
  for (size_t i = 0; i < a.size(); ++i) {
    const size_t j = static_cast<size_t>(std::find(b.id.begin(), b.id.end(), a.id[i]) - b.id.begin());
    ASSERT_LT(j, b.size());
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b.x[j][k], a.x[i][k]);
      EXPECT_EQ(b.v[j][k], v[i][k]);
      EXPECT_EQ(b.w[j][k], om[i][k]);
    }
    EXPECT_EQ(b.radius[j], a.radius[i]);
    // The masses follow the test deck's density.
    EXPECT_NEAR(b.mass(j), demfem::sphere_mass(b.radius[j], 1000.0), 1e-12 * b.mass(j));
  }
}

TEST_F(Specimen, ARunWritesItsSpecimenOnlyWhenTheTargetWasReached) {
  RunOptions opt;
  opt.out_dir = (dir / "ok").string();
  Summary s = run_case(parse_deck(prep_deck("0.3"), "prep.k"), opt);
  ASSERT_EQ(s.status, "ok") << s.message;
  const std::string text = slurp(dir / "ok" / "specimen.k");
  EXPECT_TRUE(contains(text, "$ demfem specimen: 250 spheres")) << text.substr(0, 200);
  EXPECT_TRUE(contains(text, "*ELEMENT_DISCRETE_SPHERE_VOLUME")) << text.substr(0, 200);
  EXPECT_FALSE(fs::exists(dir / "ok" / "specimen.k.tmp"));
  // Too short a run.
  opt.out_dir = (dir / "short").string();
  s = run_case(parse_deck(prep_deck("0.01"), "prep.k"), opt);
  EXPECT_EQ(s.status, "error");
  EXPECT_TRUE(contains(s.message, "region 1 reached solid fraction")) << s.message;
  EXPECT_TRUE(contains(s.message, "raise ENDTIM or RATE")) << s.message;
  EXPECT_FALSE(fs::exists(dir / "short" / "specimen.k"));
}

TEST(SpecimenDeck, BadCardsNameTheLineAndField) {
  auto with = [](const std::string& keyword, const std::string& card) {
    return "*KEYWORD\n*CONTROL_TERMINATION\n1.0\n*MAT_ELASTIC\n1,2500.0,1.0e8,0.3\n*PART\ngrains\n3,0,1\n"
           "*DEMFEM_MEASURE_REGION\n1,1,0\n0,0,0,0.01,0.01,0.01\n*" +
           keyword + "\n" + card + "\n*END\n";
  };
  auto error = [&](const std::string& keyword, const std::string& card) {
    try {
      parse_deck(with(keyword, card), "bad.k");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no error for " << card;
    return std::string();
  };
  std::string e = error("DEMFEM_GENERATE", "3,0,1e-3,1e-3,1,1");
  EXPECT_TRUE(contains(e, "bad.k:13: *DEMFEM_GENERATE: field N must lie in [1, 2147483647]")) << e;
  e = error("DEMFEM_GENERATE", "3,10,1e-3,0.5e-3,1,1");
  EXPECT_TRUE(contains(e, "field RMAX must not be below RMIN")) << e;
  e = error("DEMFEM_GENERATE", "3,10,1e-3,1e-3,1,2");
  EXPECT_TRUE(contains(e, "field RID: region 2 is not defined")) << e;
  e = error("DEMFEM_GENERATE", "4,10,1e-3,1e-3,1,1");
  EXPECT_TRUE(contains(e, "part 4 is not a part of discrete spheres")) << e;
  e = error("DEMFEM_GENERATE", "3,100000,1e-3,1e-3,1,1");
  EXPECT_TRUE(contains(e, "bad.k:13")) << e;
  EXPECT_TRUE(contains(e, "of the N = 100000 spheres fitted in region 1")) << e;
  e = error("DEMFEM_RADIUS_EXPANSION", "1,3,0.6,1.0");
  EXPECT_TRUE(contains(e, "bad.k:13: *DEMFEM_RADIUS_EXPANSION: field MODE must be 1")) << e;
  e = error("DEMFEM_RADIUS_EXPANSION", "1,1,0.6,0");
  EXPECT_TRUE(contains(e, "field RATE must be positive")) << e;
  e = error("DEMFEM_RADIUS_EXPANSION", "5,2,100.0,1.0");
  EXPECT_TRUE(contains(e, "field RID: region 5 is not defined")) << e;
}

}  // namespace
}  // namespace demfem::io
