// The triaxial example's small variant (examples/triaxial, 900 spheres in a
// membrane, sigma3 = 100 kPa) through preparation and isotropic
// consolidation, against the checks: after consolidation the axial
// stress (the top platen's contact force over the section) is within 2 % of
// the servo's target, and the radial stress from the measurement region
// (region 2, the whole specimen: its Love-Weber stress is the mean of the
// tractions the membrane and platens put on it) within 2 % of the cell
// pressure. Then the strain-controlled stage starts: the platen runs at
// VMAX and the deviator rises. About 45 s on this machine.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;
using TriaxialSmall = TempDir;

const std::string kExample = std::string(DEMFEM_SOURCE_DIR) + "/examples/triaxial/";

// The rows of a CSV whose first column lies in [t0, t1] (and, for
// rcforc/rbdout, whose second is `id`; id < 0: any).
std::vector<std::vector<double>> rows(const fs::path& csv, double t0, double t1, int id = -1) {
  std::vector<std::vector<double>> out;
  const std::vector<std::string> lines = split(slurp(csv), '\n');
  for (size_t k = 1; k < lines.size(); ++k) {
    std::vector<double> r;
    for (const std::string& c : split(lines[k], ',')) r.push_back(std::stod(c));
    if (r.empty() || r[0] < t0 || r[0] > t1) continue;
    if (id >= 0 && static_cast<int>(r[1]) != id) continue;
    out.push_back(r);
  }
  return out;
}

double mean(const std::vector<std::vector<double>>& rs, size_t col) {
  double s = 0.0;
  for (const auto& r : rs) s += r[col];
  return rs.empty() ? std::nan("") : s / static_cast<double>(rs.size());
}

TEST_F(TriaxialSmall, ConsolidationHoldsTheCellPressureAndTheServoTarget) {
  RunOptions opt;
  opt.out_dir = (dir / "prep_small.out").string();
  const Summary prep = run_case(read_deck(kExample + "prep_small.k"), opt);
  ASSERT_EQ(prep.status, "ok") << prep.message;
  ASSERT_TRUE(fs::exists(dir / "prep_small.out" / "specimen.k"));
  // The test deck includes prep_small.out/specimen.k beside it.
  fs::copy_file(kExample + "tri_small_100.k", dir / "tri_small_100.k");
  opt.out_dir = (dir / "tri.out").string();
  const Summary tri = run_case(read_deck((dir / "tri_small_100.k").string()), opt);
  ASSERT_EQ(tri.status, "ok") << tri.message;

  const double sigma3 = 100e3, r = 4e-3;
  const double area = 16 * r * r * std::tan(M_PI / 16);  // the membrane's 16-sided section
  // The end of stage 1 (the pressure ramps to 0.1 s and holds to 0.2 s).
  const auto platen = rows(dir / "tri.out" / "rcforc.csv", 0.15, 0.2, 11);
  const auto whole = rows(dir / "tri.out" / "measure_2.csv", 0.15, 0.2);
  ASSERT_GT(platen.size(), 10u);
  ASSERT_GT(whole.size(), 10u);
  const double axial = mean(platen, 4) / area;                     // the spheres push the top platen up
  const double radial = -0.5 * (mean(whole, 5) + mean(whole, 6));  // tension positive in the CSV
  EXPECT_NEAR(axial / sigma3, 1.0, 0.02) << axial;                 // measured 0.999
  EXPECT_NEAR(radial / sigma3, 1.0, 0.02) << radial;               // measured 1.008
  EXPECT_EQ(whole.back()[1], 900);                                 // every sphere is in region 2

  // The membrane and platens enclose the specimen: at the start the section
  // times the height (net of half their thicknesses; measured -0.4 %), and
  // the cell pressure then compacts it (by 4 % here: measured 8.29e-7 m^3 at
  // 1 ms, after the specimen relaxed from the mould, to 7.95e-7 at 0.2 s).
  const auto volume = rows(dir / "tri.out" / "volume_1.csv", 0.0, 0.2);
  ASSERT_GT(volume.size(), 10u);
  EXPECT_NEAR(volume.front()[2] / (area * 0.016), 1.0, 0.01);
  EXPECT_LT(volume.back()[2], 0.99 * volume[1][2]);

  // Stage 2: the servo's target is out of reach, so the platen runs down at
  // VMAX = 0.25/s x H, and the axial stress climbs above the radial.
  const auto end = rows(dir / "tri.out" / "rbdout.csv", 0.27, 0.281, 11);
  ASSERT_FALSE(end.empty());
  EXPECT_NEAR(end.back()[7], -0.004, 1e-9);
  const auto sheared = rows(dir / "tri.out" / "rcforc.csv", 0.27, 0.281, 11);
  EXPECT_GT(mean(sheared, 4) / area, 1.5 * sigma3);
}

}  // namespace
}  // namespace demfem::io
