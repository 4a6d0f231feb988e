// Checks core/src/injector.cpp: the random stream, the radius
// distributions (Kolmogorov-Smirnov against the requested ones), placement
// without overlap, the mass owed, and the errors naming the injection.
#include "demfem/core/injector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "support/builders.hpp"

namespace demfem {
namespace {

constexpr double kRho = 2500.0;
// The run's gravity: the injector paces its events by it.
const Loading kGravity = test::gravity(9.81);

Model injection_model(Injection::Radii radii, double r_min, double r_max) {
  Model m = test::one_material(kRho, 1e7, 0.3);
  Injection in;
  in.part = 0;
  in.centre = {0.0, 0.0, 1.0};
  in.length_x = in.length_y = 0.05;
  in.mass_rate = 0.02;
  in.r_min = r_min;
  in.r_max = r_max;
  in.radii = radii;
  in.seed = 7;
  m.injections.push_back(in);
  return m;
}

// Radii of `count` spheres from the injector, the rectangle emptied after
// every event (as if the spheres had fallen away).
std::vector<double> injected_radii(const Model& m, size_t count) {
  Injector inj(m, 0, kGravity);
  Particles p;
  std::vector<double> r;
  int64_t next_id = 1;
  for (double t = 0.0; r.size() < count; t += inj.interval()) {
    inj.inject(m, t, 1e-6, p, next_id);
    r.insert(r.end(), p.radius.begin(), p.radius.end());
    p = Particles{};
  }
  r.resize(count);
  std::sort(r.begin(), r.end());
  return r;
}

// The Kolmogorov-Smirnov statistic of sorted samples against a CDF.
template <class Cdf>
double ks_statistic(const std::vector<double>& sorted, Cdf cdf) {
  const double n = static_cast<double>(sorted.size());
  double d = 0.0;
  for (size_t i = 0; i < sorted.size(); ++i) {
    const double f = cdf(sorted[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

TEST(RandomStream, SameSeedSameNumbersOtherSeedOthers) {
  RandomStream a(42), b(42), c(43);
  for (int k = 0; k < 100; ++k) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(RandomStream, UniformAndNormalMoments) {
  // 1e5 draws: the mean and variance within 5 standard errors.
  RandomStream s(1);
  const int n = 100000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0;
  for (int k = 0; k < n; ++k) {
    const double u = s.uniform(), z = s.normal();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    su2 += u * u;
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(su2 / n - (su / n) * (su / n), 1.0 / 12.0, 5.0 * 0.0745 / std::sqrt(n));
  EXPECT_NEAR(sn / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sn2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
}

TEST(Injector, UniformRadiiPassKolmogorovSmirnov) {
  // 2000 radii against the uniform CDF on [RMIN, RMAX]: D below the 1 %
  // critical value 1.63 / sqrt(n).
  const double lo = 1e-3, hi = 2e-3;
  const std::vector<double> r = injected_radii(injection_model(Injection::Radii::Uniform, lo, hi), 2000);
  EXPECT_GE(r.front(), lo);
  EXPECT_LE(r.back(), hi);
  const double d = ks_statistic(r, [&](double x) { return (x - lo) / (hi - lo); });
  EXPECT_LT(d, 1.63 / std::sqrt(2000.0)) << "D = " << d;
  // ... and it can tell: against a uniform on half the range it fails.
  const double wrong = ks_statistic(r, [&](double x) { return std::min(1.0, (x - lo) / (0.5 * (hi - lo))); });
  EXPECT_GT(wrong, 1.63 / std::sqrt(2000.0));
}

TEST(Injector, GaussianRadiiPassKolmogorovSmirnov) {
  // Mean (RMIN + RMAX) / 2, deviation (RMAX - RMIN) / 6, truncated.
  const double lo = 1e-3, hi = 2e-3, mean = 1.5e-3, sd = (hi - lo) / 6.0;
  const std::vector<double> r = injected_radii(injection_model(Injection::Radii::Gaussian, lo, hi), 2000);
  const double f_lo = normal_cdf((lo - mean) / sd), f_hi = normal_cdf((hi - mean) / sd);
  const double d =
      ks_statistic(r, [&](double x) { return (normal_cdf((x - mean) / sd) - f_lo) / (f_hi - f_lo); });
  EXPECT_LT(d, 1.63 / std::sqrt(2000.0)) << "D = " << d;
  const double uniform = ks_statistic(r, [&](double x) { return (x - lo) / (hi - lo); });
  EXPECT_GT(uniform, 1.63 / std::sqrt(2000.0));
}

TEST(Injector, PlacesInsideTheRectangleWithoutOverlap) {
  // A rate far above what the rectangle holds: each event fills it, never
  // with two spheres overlapping, nor over a sphere already there.
  Model m = injection_model(Injection::Radii::Uniform, 2e-3, 4e-3);
  m.injections[0].mass_rate = 10.0;
  Injector inj(m, 0, kGravity);
  Particles p;
  int64_t next_id = 1;
  test::add_sphere(p, m, 999, 4e-3, {0.0, 0.0, 1.0});  // in the middle of the rectangle
  for (int e = 1; e <= 3; ++e) inj.inject(m, e * inj.interval(), 1e-6, p, next_id);  // events without motion
  ASSERT_GT(p.size(), 20u);
  EXPECT_GT(inj.failed_placements(), 0);  // the rectangle filled up
  const Injection& in = m.injections[0];
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] != 999) {
      EXPECT_LE(std::abs(p.x[i].x - in.centre.x) + p.radius[i], 0.5 * in.length_x + 1e-15);
      EXPECT_LE(std::abs(p.x[i].y - in.centre.y) + p.radius[i], 0.5 * in.length_y + 1e-15);
      EXPECT_EQ(p.x[i].z, in.centre.z);
    }
    for (size_t j = i + 1; j < p.size(); ++j)
      EXPECT_GE(norm(p.x[i] - p.x[j]), p.radius[i] + p.radius[j]) << p.id[i] << " and " << p.id[j];
  }
}

TEST(Injector, InjectsWhatTheRateOwesWithinHalfASphere) {
  Model m = injection_model(Injection::Radii::Uniform, 1e-3, 2e-3);
  const double m_max = test::sphere_mass(2e-3, kRho);
  Injector inj(m, 0, kGravity);
  Particles p;
  int64_t next_id = 1;
  for (double t = 0.0; t < 0.5; t += inj.interval()) {
    inj.inject(m, t, 1e-6, p, next_id);
    p = Particles{};
    const double owed = m.injections[0].mass_rate * t;
    ASSERT_LE(inj.injected_mass(), owed + 0.5 * m_max);
    ASSERT_GE(inj.injected_mass(), owed - 0.5 * m_max) << "t = " << t;
  }
  EXPECT_EQ(inj.failed_placements(), 0);
  EXPECT_EQ(next_id - 1, inj.injected());
}

TEST(Injector, NothingOutsideTheWindow) {
  Model m = injection_model(Injection::Radii::Uniform, 1e-3, 2e-3);
  m.injections[0].t_begin = 0.1;
  m.injections[0].t_end = 0.2;
  Injector inj(m, 0, kGravity);
  Particles p;
  int64_t next_id = 1;
  EXPECT_EQ(inj.inject(m, 0.05, 1e-6, p, next_id), 0u);
  for (double t = 0.1; t < 0.5; t += inj.interval()) {
    inj.inject(m, t, 1e-6, p, next_id);
    p = Particles{};
  }
  EXPECT_NEAR(inj.injected_mass(), 0.02 * 0.1, 0.5 * test::sphere_mass(2e-3, kRho));
}

std::string construction_error(const Model& m, const Loading& loading = kGravity) {
  try {
    Injector inj(m, 0, loading);
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::InvalidInput);
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

TEST(Injector, BadValuesNameTheInjection) {
  Model m = injection_model(Injection::Radii::Uniform, 1e-3, 2e-3);
  m.injections[0].r_max = 0.5e-3;
  EXPECT_NE(construction_error(m).find("*DEFINE_DE_INJECTION 1: the radii"), std::string::npos);
  m = injection_model(Injection::Radii::Uniform, 1e-3, 2e-3);
  m.injections[0].length_x = 3e-3;
  EXPECT_NE(construction_error(m).find("XL x YL"), std::string::npos);
  m = injection_model(Injection::Radii::Uniform, 1e-3, 2e-3);
  EXPECT_NE(construction_error(m, Loading{}).find("never leave"), std::string::npos);
  m = injection_model(Injection::Radii::Uniform, 1e-3, 2e-3);
  m.injections[0].centre.x = std::nan("");
  EXPECT_NE(construction_error(m).find("finite"), std::string::npos);
}

}  // namespace
}  // namespace demfem
