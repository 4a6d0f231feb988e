// The triaxial example's small variant (examples/triaxial, 900 spheres in a
// membrane, sigma3 = 100 kPa) through preparation and isotropic
// consolidation, against the checks: after consolidation the axial
// stress (the top platen's contact force over the section) is within 2 % of
// the servo's target, and the radial stress from the measurement region
// (region 2, the whole specimen: its Love-Weber stress over the volume the
// membrane encloses is the mean of the tractions the membrane and platens
// put on it) within 2 % of the cell pressure. Then the strain-controlled stage starts: the platen runs at
// VMAX and the deviator rises. About 45 s on this machine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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
  for (std::vector<double>& r : csv_rows(slurp(csv))) {
    if (r[0] < t0 || r[0] > t1) continue;
    if (id >= 0 && static_cast<int>(r[1]) != id) continue;
    out.push_back(std::move(r));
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
  world::WorldModel m = read_deck((dir / "tri_small_100.k").string());
  m.time.end_time = 0.28;  // stage 1 and 2 % of stage 2
  const Summary tri = run_case(std::move(m), opt);
  ASSERT_EQ(tri.status, "ok") << tri.message;

  const double sigma3 = 100e3, r = 4e-3, height = 0.016;
  const double area = 50 * r * r * std::tan(M_PI / 50);  // the membrane's 50-sided section
  // The end of stage 1 (the pressure ramps to 0.1 s and holds to 0.2 s).
  const auto platen = rows(dir / "tri.out" / "rcforc.csv", 0.15, 0.2, 11);
  const auto top = rows(dir / "tri.out" / "rbdout.csv", 0.15, 0.2, 11);
  const auto whole = rows(dir / "tri.out" / "measure_2.csv", 0.15, 0.2);
  ASSERT_GE(platen.size(), 8u);  // the deck's output every 5 ms
  ASSERT_GE(whole.size(), 8u);
  const double axial = mean(platen, 4) / area;  // the spheres push the top platen up
  // Region 2 (1.5 r wide, from -H/4 to 5H/4) holds every sphere: its
  // Love-Weber sum is the whole specimen's, which over the specimen's
  // volume is the specimen's mean stress. That volume is the one the
  // membrane and platens enclose (volume_1.csv, net of half their
  // thicknesses): the cell pressure presses the membrane into the outer
  // pores, so the section times the platens' gap (the nominal volume)
  // overstates it by the membrane's penetration, about 6 % here.
  const double v_region = M_PI * std::pow(1.5 * r, 2) * 1.5 * height;
  const double v_specimen = mean(rows(dir / "tri.out" / "volume_1.csv", 0.15, 0.2), 2);
  const double v_nominal = area * (mean(top, 4) - 0.5e-3);
  const double lw = -0.5 * (mean(whole, 5) + mean(whole, 6)) * v_region;  // tension positive in the CSV
  const double radial = lw / v_specimen;
  std::printf("after consolidation: axial %.2f kPa, radial %.2f kPa (over the nominal volume %.2f kPa)\n",
              axial / 1e3, radial / 1e3, lw / v_nominal / 1e3);
  EXPECT_NEAR(axial / sigma3, 1.0, 0.02) << axial;
  EXPECT_NEAR(radial / sigma3, 1.0, 0.02) << radial;
  EXPECT_EQ(whole.back()[1], 900);  // every sphere is in region 2

  // The membrane and platens enclose the specimen: at the start the section
  // times the height (net of half their thicknesses; measured -0.4 %), and
  // the cell pressure then presses the membrane into the outer pores (by
  // 6 % of the volume here, measured 8.02e-7 m^3 at the start to 7.53e-7
  // at 0.18 s, while the platens close by 0.5 %).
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
