// Checks *DEMFEM_MEASURE_REGION (io/src/run_keywords.cpp) and measure_ID.csv
// (io/src/measure_csv.cpp): a periodic FCC crystal run from a deck writes
// the analytic Love-Weber stress, solid fraction and coordination at the
// regions' intervals; bad cards are refused naming file, line and field.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "demfem/core/law/normal_hertz.hpp"
#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

constexpr double kA = 1e-3, kR = 0.36e-3, kE = 1e7, kNu = 0.3;
constexpr int kCells = 3;

// 108 spheres on the sites of a periodic FCC crystal, 3 x 3 x 3 cells of
// side kA, overlapping their 12 neighbours; 20 steps of 1e-7 s; glstat
// every 5e-7 s; region 1 the whole cell at the glstat interval, region 2
// a cylinder inside at 1e-6 s.
std::string fcc_deck() {
  std::ostringstream os;
  os.precision(12);
  const double side = kCells * kA;
  os << "*KEYWORD\n*CONTROL_TERMINATION\n2.0e-6\n*CONTROL_TIMESTEP\n1.0e-7\n*DATABASE_GLSTAT\n5.0e-7\n"
     << "*DEMFEM_DE_MODEL\n1\n*MAT_ELASTIC\n1,2500.0," << kE << "," << kNu << "\n*PART\ngrains\n1,0,1\n"
     << "*DEMFEM_DOMAIN\n0," << side << ",0," << side << ",0," << side << ",1,1,1\n"
     << "*DEMFEM_MEASURE_REGION\n1,1,0\n0,0,0," << side << "," << side << "," << side << "\n"
     << "*DEMFEM_MEASURE_REGION\n2,2,1.0e-6\n"
     << 0.5 * side << "," << 0.5 * side << ",0," << 0.5 * side << "," << 0.5 * side << "," << side << ","
     << kA << "\n*NODE\n";
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  int id = 1;
  std::ostringstream spheres;
  for (int i = 0; i < kCells; ++i)
    for (int j = 0; j < kCells; ++j)
      for (int k = 0; k < kCells; ++k)
        for (const auto& b : basis) {
          os << id << "," << kA * (i + 0.25 + b[0]) << "," << kA * (j + 0.25 + b[1]) << ","
             << kA * (k + 0.25 + b[2]) << "\n";
          spheres << id << ",1,0,0," << kR << "\n";
          ++id;
        }
  os << "*ELEMENT_DISCRETE_SPHERE\n" << spheres.str() << "*END\n";
  return os.str();
}

std::vector<std::vector<double>> rows(const std::string& csv) { return csv_rows(csv); }

using MeasureRegionRun = TempDir;

TEST_F(MeasureRegionRun, PeriodicFccCrystalWritesTheAnalyticStressAtEachInterval) {
  RunOptions opt;
  opt.out_dir = (dir / "out").string();
  const Summary s = run_case(parse_deck(fcc_deck(), "fcc.k"), opt);
  ASSERT_EQ(s.status, "ok") << s.message;
  const std::string csv = slurp(dir / "out" / "measure_1.csv");
  EXPECT_EQ(split(csv, '\n').at(0),
            "time,spheres,solid_fraction,coordination,coordination_mech,sxx,syy,szz,sxy,syz,szx");
  const std::vector<std::vector<double>> whole = rows(csv);
  const std::vector<std::vector<double>> inner = rows(slurp(dir / "out" / "measure_2.csv"));
  ASSERT_EQ(whole.size(), 5u);  // 0, 5e-7, ..., 2e-6: the glstat interval
  ASSERT_EQ(inner.size(), 3u);  // 0, 1e-6, 2e-6: its own
  EXPECT_NEAR(whole[1][0], 5e-7, 1e-15);
  EXPECT_NEAR(inner[1][0], 1e-6, 1e-15);

  // The crystal is in equilibrium by symmetry: every row is the analytic one.
  const double l = kA / std::sqrt(2.0), overlap = 2.0 * kR - l;
  const double force =
      4.0 / 3.0 * law::hertz_y_eff(kE, kNu, kE, kNu) * std::sqrt(0.5 * kR) * std::pow(overlap, 1.5);
  const double pressure = 8.0 * l * force / (kA * kA * kA);
  const double side = kCells * kA;
  const double fraction = 108 * 4.0 / 3.0 * M_PI * kR * kR * kR / (side * side * side);
  for (const std::vector<double>& r : whole) {
    ASSERT_EQ(r.size(), 11u);
    EXPECT_EQ(r[1], 108);
    EXPECT_NEAR(r[2], fraction, 1e-8 * fraction);
    EXPECT_EQ(r[3], 12.0);
    EXPECT_EQ(r[4], 12.0);
    for (int k = 5; k < 8; ++k)
      EXPECT_NEAR(r[k] / -pressure, 1.0, 5e-3) << "column " << k;  // the 0.5 %
    for (int k = 8; k < 11; ++k) EXPECT_NEAR(r[k] / pressure, 0.0, 1e-6) << "column " << k;
  }
  for (const std::vector<double>& r : inner) {
    EXPECT_GT(r[1], 0);
    EXPECT_LT(r[1], 108);
    EXPECT_EQ(r[3], 12.0);  // every contact counts, the ones leaving the region by halves
  }
}

TEST(MeasureRegionDeck, BadCardsNameTheLineAndField) {
  const Lines head = {"*KEYWORD", "*CONTROL_TERMINATION", "1.0", "*DEMFEM_MEASURE_REGION"};
  auto with = [&](const Lines& cards) {
    Lines l = head;
    l.insert(l.end(), cards.begin(), cards.end());
    l.push_back("*END");
    return error_of(l);
  };
  std::string e = with({"1,3,0", "0,0,0,1,1,1"});
  EXPECT_TRUE(contains(e, "bad.k:5")) << e;
  EXPECT_TRUE(contains(e, "*DEMFEM_MEASURE_REGION")) << e;
  EXPECT_TRUE(contains(e, "field TYPE must be 1 (box) or 2 (cylinder)")) << e;
  e = with({"1,2,0", "0,0,0,0,0,1"});  // a cylinder without R
  EXPECT_TRUE(contains(e, "bad.k:6")) << e;
  EXPECT_TRUE(contains(e, "field R must be positive")) << e;
  e = with({"1,1,0", "0,0,0,1,0,1"});  // a flat box
  EXPECT_TRUE(contains(e, "bad.k:6")) << e;
  EXPECT_TRUE(contains(e, "field Y2 must differ from Y1")) << e;
  e = with({"0,1,0", "0,0,0,1,1,1"});
  EXPECT_TRUE(contains(e, "bad.k:5")) << e;
  EXPECT_TRUE(contains(e, "field ID")) << e;
  e = with({"1,1,-1", "0,0,0,1,1,1"});
  EXPECT_TRUE(contains(e, "field DT must not be negative")) << e;
  e = with({"1,1,0"});
  EXPECT_TRUE(contains(e, "expects 2 card")) << e;
}

TEST_F(MeasureRegionRun, TwoRegionsWithOneIdAreRefused) {
  std::string deck = fcc_deck();
  const std::string second = "*DEMFEM_MEASURE_REGION\n2,";
  deck.replace(deck.find(second), second.size(), "*DEMFEM_MEASURE_REGION\n1,");
  RunOptions opt;
  opt.out_dir = (dir / "out").string();
  const Summary s = run_case(parse_deck(deck, "fcc.k"), opt);
  EXPECT_EQ(s.status, "error");
  EXPECT_TRUE(contains(s.message, "*DEMFEM_MEASURE_REGION 1: the ID is already used")) << s.message;
}

}  // namespace
}  // namespace demfem::io
