// Checks base/include/demfem/base/rules.hpp: the rules' verdicts at their
// boundaries, NaN included, and the implausible-material note.
#include "demfem/base/rules.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace demfem {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Rules, FractionPositiveNotNegativeAtTheirBoundaries) {
  EXPECT_FALSE(rule::fraction("NDAMP", 0.0));
  EXPECT_FALSE(rule::fraction("NDAMP", 1.0));
  EXPECT_TRUE(rule::fraction("NDAMP", 1.0000001));
  EXPECT_TRUE(rule::fraction("NDAMP", kNaN));
  EXPECT_FALSE(rule::not_negative("FRIC", 0.0));
  EXPECT_TRUE(rule::not_negative("FRIC", std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(rule::positive("RO", 0.0));
  EXPECT_TRUE(rule::positive("RO", kNaN));
  const FieldCheck e = rule::positive("RO", -1.0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "RO");
  EXPECT_EQ(e->rule, "must be positive");
}

TEST(Rules, WaveSpeedsOfRealSolidsInAnyUnitSystemPass) {
  // glass in SI (c ~ 4.4e3 m/s), in mm-s-tonne (4.4e6 mm/s), in cm-us-g
  // (0.44 cm/us); a DEM-softened glass (E 1e7: c ~ 63 m/s); a gel (c ~ 1 m/s)
  EXPECT_FALSE(rule::implausible_material(1, 48e9, 2500.0));
  EXPECT_FALSE(rule::implausible_material(1, 48e3, 2.5e-9));
  EXPECT_FALSE(rule::implausible_material(1, 0.48, 2.5));
  EXPECT_FALSE(rule::implausible_material(1, 1e7, 2500.0));
  EXPECT_FALSE(rule::implausible_material(1, 1e3, 1000.0));
}

TEST(Rules, WaveSpeedsNoSolidHasAreNoted) {
  // E = 1e-90 with RO = 2500: c = 2e-47 (the fuzzer's step longer than the run)
  const std::optional<std::string> low = rule::implausible_material(7, 1e-90, 2500.0);
  ASSERT_TRUE(low);
  EXPECT_NE(low->find("material 7"), std::string::npos) << *low;
  EXPECT_NE(low->find("E = 1e-90"), std::string::npos) << *low;
  EXPECT_NE(low->find("RO = 2500"), std::string::npos) << *low;
  EXPECT_TRUE(rule::implausible_material(7, 1e103, 2500.0));
  EXPECT_TRUE(rule::implausible_material(7, 1e7, 1e-103));
  // the boundaries: c = 1e9 passes, 1.01e9 does not
  EXPECT_FALSE(rule::implausible_material(7, 1e18, 1.0));
  EXPECT_TRUE(rule::implausible_material(7, 1.0201e18, 1.0));
}

}  // namespace
}  // namespace demfem
