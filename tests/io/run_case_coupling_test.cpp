// Checks io/src/run_case.cpp and rcforc.cpp with DE-to-surface couplings:
// the example decks of examples/coupling run to their end, write the
// contact force on each surface part to rcforc.csv, and do what they show.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "demfem/io/run_case.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

std::string example(const std::string& name) {
  return std::string(DEMFEM_SOURCE_DIR) + "/examples/coupling/" + name;
}

// The last state's sphere positions and velocities.
void last_spheres(const fs::path& dir, const std::string& state, size_t n, std::vector<double>& x,
                  std::vector<double>& v) {
  const hid_t file = H5Fopen((dir / "states.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  x = read_all<double>(file, "/states/" + state + "/position", H5T_NATIVE_DOUBLE, 3 * n);
  v = read_all<double>(file, "/states/" + state + "/velocity", H5T_NATIVE_DOUBLE, 3 * n);
  H5Fclose(file);
}

using RunCaseCoupling = TempDir;

TEST_F(RunCaseCoupling, ConveyorCarriesTheSpheresAndReportsTheBeltForce) {
  const Summary s = run_case(read_deck(example("conveyor.k")), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.couplings, 1);
  EXPECT_EQ(s.particles, 256);
  const std::vector<std::string> rc = split(slurp(dir / "rcforc.csv"), '\n');
  ASSERT_GE(rc.size(), 3u);
  EXPECT_EQ(rc[0], "time,surface,fx,fy,fz");
  const std::vector<std::string> last = split(rc.back(), ',');
  ASSERT_EQ(last.size(), 5u);
  EXPECT_EQ(last[1], "1");
  // By the end the spheres rest on the belt: it carries (nearly) their
  // weight (256 x 1.309e-3 kg), downward. The belt drags them along +x, so
  // their friction on the belt points along -x while they speed up, and
  // fades once they roll: never markedly along +x.
  const double weight = 256 * 4.0 / 3.0 * std::numbers::pi * 1.25e-7 * 2500.0 * 9.81;
  EXPECT_LT(std::stod(last[4]), -0.8 * weight);
  EXPECT_GT(std::stod(last[4]), -1.2 * weight);
  EXPECT_LT(std::stod(last[2]), 0.05 * weight);
  std::vector<double> x, v;
  last_spheres(dir, "000025", 256, x, v);
  double vx = 0.0;
  for (size_t i = 0; i < 256; ++i) vx += v[3 * i] / 256.0;
  EXPECT_GT(vx, 0.5) << "the belt moves at 1 m/s and carries them";
}

TEST_F(RunCaseCoupling, HopperDischargesThroughItsOrifice) {
  const Summary s = run_case(read_deck(example("hopper.k")), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.couplings, 1);
  // 798 spheres: the 9 x 9 x 10 lattice less the 12 that would start inside
  // the hopper's wall.
  ASSERT_EQ(s.particles, 798);
  std::vector<double> x, v;
  last_spheres(dir, "000030", 798, x, v);
  int below = 0;
  for (size_t i = 0; i < 798; ++i) below += x[3 * i + 2] < 0.0;
  EXPECT_GT(below, 50) << "spheres flowed out of the orifice";
  EXPECT_LT(below, 798) << "and the hopper holds the rest";
  const std::vector<std::string> rc = split(slurp(dir / "rcforc.csv"), '\n');
  ASSERT_GE(rc.size(), 3u);
  EXPECT_LT(std::stod(split(rc.back(), ',')[4]), 0.0) << "the grains push the hopper down";
}

TEST_F(RunCaseCoupling, SiloOfTheHopperFlowExampleFillsFromItsSource) {
  // examples/hopper_flow, its first 0.15 s: the source fills the closed
  // silo (5 kg/s); the beads that landed push on the gate or the bottom and
  // none has left (the sink is below the orifice).
  world::WorldModel deck = read_deck(std::string(DEMFEM_SOURCE_DIR) + "/examples/hopper_flow/silo_D05.k");
  deck.time.end_time = 0.15;
  const Summary s = run_case(std::move(deck), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.couplings, 2);
  EXPECT_NEAR(s.injected_mass, 5.0 * 0.15, 0.02 * 5.0 * 0.15);
  EXPECT_EQ(s.removed, 0);
  double push = 0.0;
  for (const std::string& row : split(slurp(dir / "rcforc.csv"), '\n')) {
    const std::vector<std::string> f = split(row, ',');
    if (f.size() == 5 && f[0] != "time" && std::stod(f[0]) > 0.149) push += std::stod(f[4]);
  }
  EXPECT_LT(push, 0.0) << "the landed beads push the silo down";
}

}  // namespace
}  // namespace demfem::io
