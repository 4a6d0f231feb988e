// Checks core/include/demfem/core/law/capillary.hpp against an independent
// evaluation of Rabinovich et al. (2005), eq. for two spheres at separation D:
//   F = -2 pi GAMMA R cos(theta) / (1 + D / (2 d)),
//   d = (D / 2) (-1 + sqrt(1 + 2 V / (pi R D^2)))   (immersion height form)
// and the rupture distance (1 + theta/2) V^(1/3) (Lian et al. 1993).
// Reference (r1 = r2 = 1 mm, GAMMA = 0.072 N/m, CAPVOL = 0.01, theta = 20 deg):
//   V = 4/3 pi 2e-9 / 10 * 0.01 = 8.37758e-12 m^3, R = 1e-3 m,
//   max force 2 pi 0.072 1e-3 cos(20 deg) = 4.2510693e-4 N,
//   rupture (1 + 0.174533) * 2.030918e-4 = 2.3854559e-4 m,
//   F(1e-5) = -3.6743493e-4 N, F(1e-4) = -8.1802113e-5 N.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demfem/core/law/capillary.hpp"

namespace demfem {
namespace {

constexpr double kGamma = 0.072, kCapvol = 0.01, kAngle = 20.0;

double rabinovich(double r1, double r2, double gamma, double capvol, double angle_deg, double sep) {
  const double pi = std::numbers::pi;
  const double theta = angle_deg * pi / 180.0;
  const double vol = (4.0 / 3.0) * pi * (std::pow(r1, 3) + std::pow(r2, 3)) * 0.1 * capvol;
  const double rr = 2.0 * r1 * r2 / (r1 + r2);
  const double d = 0.5 * sep * (-1.0 + std::sqrt(1.0 + 2.0 * vol / (pi * rr * sep * sep)));
  return -2.0 * pi * gamma * rr * std::cos(theta) / (1.0 + sep / (2.0 * d));
}

TEST(Capillary, VolumeRadiusRuptureAndMaxForce) {
  const law::Capillary c = law::capillary(1e-3, 1e-3, kGamma, kCapvol, kAngle);
  EXPECT_NEAR(c.volume, 8.377580409572782e-12, 1e-24);
  EXPECT_NEAR(law::capillary_volume(1e-3, 1e-3, kCapvol), 8.377580409572782e-12, 1e-24);
  EXPECT_DOUBLE_EQ(c.r_bar, 1e-3);
  EXPECT_NEAR(c.rupture, 2.3854559284830867e-4, 1e-16);
  EXPECT_NEAR(c.max_force, 4.2510692650947105e-4, 1e-16);
}

TEST(Capillary, HarmonicMeanRadiusForUnequalSpheres) {
  const law::Capillary c = law::capillary(1e-3, 3e-3, kGamma, kCapvol, 0.0);
  EXPECT_DOUBLE_EQ(c.r_bar, 1.5e-3);                                          // 2 * 1 * 3 / 4 mm
  EXPECT_NEAR(c.max_force, 2.0 * std::numbers::pi * kGamma * 1.5e-3, 1e-16);  // cos 0 = 1
  EXPECT_NEAR(c.volume, 4.0 / 3.0 * std::numbers::pi * 28e-9 / 10.0 * kCapvol, 1e-24);
  EXPECT_NEAR(c.rupture, std::cbrt(c.volume), 1e-16);  // theta = 0
}

TEST(Capillary, MaxForceAtAndBelowContact) {
  const law::Capillary c = law::capillary(1e-3, 1e-3, kGamma, kCapvol, kAngle);
  EXPECT_DOUBLE_EQ(c.force(0.0), -4.2510692650947105e-4);
  EXPECT_DOUBLE_EQ(c.force(-1e-5), -4.2510692650947105e-4);  // overlapping
  // continuous at s -> 0+
  EXPECT_NEAR(c.force(1e-12), -4.2510692650947105e-4, 1e-11);
}

TEST(Capillary, RabinovichValuesAtSeparations) {
  const law::Capillary c = law::capillary(1e-3, 1e-3, kGamma, kCapvol, kAngle);
  EXPECT_NEAR(c.force(1e-5), -3.674349273228828e-4, 1e-15);
  EXPECT_NEAR(c.force(1e-4), -8.180211300106635e-5, 1e-15);
  for (double s : {1e-6, 1e-5, 5e-5, 1e-4, 2e-4})
    EXPECT_NEAR(c.force(s), rabinovich(1e-3, 1e-3, kGamma, kCapvol, kAngle, s), 1e-13 * c.max_force)
        << "separation " << s;
  const law::Capillary u = law::capillary(0.5e-3, 2e-3, kGamma, 0.05, 35.0);
  for (double s : {2e-6, 3e-5, 1.5e-4})
    EXPECT_NEAR(u.force(s), rabinovich(0.5e-3, 2e-3, kGamma, 0.05, 35.0, s), 1e-13 * u.max_force)
        << "separation " << s;
}

TEST(Capillary, AttractiveAndWeakeningWithSeparation) {
  const law::Capillary c = law::capillary(1e-3, 1e-3, kGamma, kCapvol, kAngle);
  double prev = c.force(0.0);
  for (double s = 1e-6; s < c.rupture; s += 1e-5) {
    const double f = c.force(s);
    EXPECT_LT(f, 0.0) << s;
    EXPECT_GT(f, prev) << s;  // less negative
    prev = f;
  }
}

TEST(Capillary, ZeroBeyondRupture) {
  const law::Capillary c = law::capillary(1e-3, 1e-3, kGamma, kCapvol, kAngle);
  EXPECT_LT(c.force(0.999 * c.rupture), 0.0);
  EXPECT_LT(c.force(c.rupture), 0.0);  // the bridge still holds at s_crit
  EXPECT_EQ(c.force(1.001 * c.rupture), 0.0);
  EXPECT_EQ(c.force(1.0), 0.0);
}

// The potential against the work of the independent force above, by
// Simpson's rule from s to rupture (the energy that separates the pair).
TEST(Capillary, PotentialIsTheWorkToRupture) {
  for (const law::Capillary& c : {law::capillary(1e-3, 1e-3, kGamma, kCapvol, kAngle),
                                  law::capillary(0.5e-3, 2e-3, kGamma, 0.05, 35.0)}) {
    const bool equal = c.r_bar == 1e-3;
    const double r1 = equal ? 1e-3 : 0.5e-3, r2 = equal ? 1e-3 : 2e-3;
    const double capvol = equal ? kCapvol : 0.05, angle = equal ? kAngle : 35.0;
    for (double s : {1e-6, 3e-5, 1e-4, 0.9 * c.rupture}) {
      const int n = 20000;  // even
      const double h = (c.rupture - s) / n;
      double sum = 0.0;
      for (int k = 0; k <= n; ++k) {
        const double f = rabinovich(r1, r2, kGamma, capvol, angle, s + k * h);
        sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * f;
      }
      const double work = sum * h / 3.0;  // integral of F (< 0) from s to rupture
      EXPECT_NEAR(c.potential(s), work, 1e-9 * c.max_force * c.rupture) << "separation " << s;
    }
    EXPECT_EQ(c.potential(1.001 * c.rupture), 0.0);
    EXPECT_NEAR(c.potential(c.rupture), 0.0, 1e-15 * c.max_force * c.rupture);
    // Below contact the pull is F0: the potential falls by F0 per unit of overlap.
    EXPECT_NEAR(c.potential(-1e-5) - c.potential(0.0), -1e-5 * c.max_force, 1e-12 * c.max_force * c.rupture);
    // continuous at contact, with the slope F0 on either side
    EXPECT_NEAR(c.potential(1e-15) - c.potential(0.0), 1e-15 * c.max_force, 1e-17 * c.max_force);
  }
}

}  // namespace
}  // namespace demfem
