// Checks fem/src/plane_stress.cpp (and the inline laws of plane_stress.hpp)
// against closed-form plane-stress responses.
#include "demfem/fem/plane_stress.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace demfem::fem {
namespace {

constexpr double kE = 2.0e9, kNu = 0.3;

// Young's modulus and Poisson's ratio of bulk and shear moduli.
double youngs(double k, double g) { return 9.0 * k * g / (3.0 * k + g); }
double poisson(double k, double g) { return (3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g)); }
// Equibiaxial plane-stress modulus E / (1 - nu) = 18 K G / (3 K + 4 G).
double biaxial(double k, double g) { return 18.0 * k * g / (3.0 * k + 4.0 * g); }

TEST(PlaneStressElastic, UniaxialStressWithFreeContraction) {
  // E22 = -nu E11 leaves S22 = 0 and S11 = E E11 exactly (up to rounding: 1e-15 relative).
  const ElasticPlaneStress law(kE, kNu);
  const double e[3] = {0.1, -kNu * 0.1, 0.0};
  double s[3];
  law.stress(e, s);
  EXPECT_NEAR(s[0], kE * 0.1, 1e-15 * kE);
  EXPECT_NEAR(s[1], 0.0, 1e-15 * kE);
  EXPECT_EQ(s[2], 0.0);
}

TEST(PlaneStressElastic, EquibiaxialAndShear) {
  // Equibiaxial S = E eps / (1 - nu); shear S12 = 2 G E12 = E / (1 + nu) E12: 1e-15 relative.
  const ElasticPlaneStress law(kE, kNu);
  const double eps = 0.05;
  const double eb[3] = {eps, eps, 0.0};
  double s[3];
  law.stress(eb, s);
  EXPECT_NEAR(s[0], kE * eps / (1.0 - kNu), 1e-15 * kE);
  EXPECT_NEAR(s[1], kE * eps / (1.0 - kNu), 1e-15 * kE);
  const double es[3] = {0.0, 0.0, 0.02};
  law.stress(es, s);
  EXPECT_NEAR(s[2], kE / (1.0 + kNu) * 0.02, 1e-15 * kE);
  EXPECT_EQ(s[0], 0.0);
}

TEST(PlaneStressElastic, ThicknessStrainZeroesTheThreeDimensionalS33) {
  // 3-D St. Venant-Kirchhoff: S33 = lambda (E11 + E22 + E33) + 2 mu E33 = 0 (to 1e-15 of lambda E).
  const ElasticPlaneStress law(kE, kNu);
  const double lambda = kE * kNu / ((1.0 + kNu) * (1.0 - 2.0 * kNu)), mu = kE / (2.0 * (1.0 + kNu));
  const double e[3] = {0.07, -0.02, 0.01};
  const double e33 = law.thickness_strain(e);
  EXPECT_NEAR(lambda * (e[0] + e[1] + e33) + 2.0 * mu * e33, 0.0, 1e-15 * lambda);
  // And the in-plane stresses of the 3-D law with that E33 are the plane-stress ones.
  double s[3];
  law.stress(e, s);
  EXPECT_NEAR(s[0], lambda * (e[0] + e[1] + e33) + 2.0 * mu * e[0], 1e-14 * kE * 0.07);
  EXPECT_NEAR(s[1], lambda * (e[0] + e[1] + e33) + 2.0 * mu * e[1], 1e-14 * kE * 0.07);
}

constexpr double kK = 3.0e6, kG0 = 1.2e6, kGI = 0.3e6, kBeta = 50.0;

TEST(PlaneStressViscoelastic, EquibiaxialRelaxationFollowsTheAnalyticExponential) {
  // A step in equibiaxial strain (applied in a step of length 0), then held:
  // S(t) = M_inf eps + (M_0 - M_inf) eps exp(-t / tau), M = 18 K G / (3 K + 4 G)
  // of G0 (short time) and GI (long time), tau = (3 K + 4 G0) / ((3 K + 4 GI) beta).
  // Steps of tau / 200: within 0.5 % of the analytic curve (measured ~1e-6).
  const ViscoelasticPlaneStress law(kK, kG0, kGI, kBeta);
  const double eps = 0.02;
  const double m0 = biaxial(kK, kG0), minf = biaxial(kK, kGI);
  const double tau = (3.0 * kK + 4.0 * kG0) / ((3.0 * kK + 4.0 * kGI) * kBeta);
  ViscoelasticPoint p;
  const double e[3] = {eps, eps, 0.0};
  double s[3];
  ViscoelasticPlaneStress::stress(law.step(0.0), e, p, s);
  EXPECT_NEAR(s[0], m0 * eps, 1e-12 * m0 * eps);  // the short-time response
  EXPECT_NEAR(s[1], s[0], 1e-12 * m0 * eps);
  const double dt = tau / 200.0;
  const auto st = law.step(dt);
  double worst = 0.0;
  for (int n = 1; n <= 2000; ++n) {  // 10 tau
    ViscoelasticPlaneStress::stress(st, e, p, s);
    const double t = n * dt;
    const double exact = minf * eps + (m0 - minf) * eps * std::exp(-t / tau);
    worst = std::max(worst, std::abs(s[0] - exact) / exact);
  }
  EXPECT_LT(worst, 5e-3);
  // Held long: the long-time modulus (10 tau: exp(-10) of the relaxing part left).
  EXPECT_NEAR(s[0], minf * eps, (m0 - minf) * eps * 1e-4 + 1e-6 * minf * eps);
  // The thickness strain zeroes sigma33 at the long-time Poisson ratio.
  const double nu_inf = poisson(kK, kGI);
  EXPECT_NEAR(p.e[3], -2.0 * nu_inf / (1.0 - nu_inf) * eps, 1e-4 * eps);
  // The time constant read off the curve: within 0.5 %.
  ViscoelasticPoint p2;
  ViscoelasticPlaneStress::stress(law.step(0.0), e, p2, s);
  for (int n = 0; n < 200; ++n) ViscoelasticPlaneStress::stress(st, e, p2, s);  // t = tau
  const double tau_measured = -tau / std::log((s[0] - minf * eps) / ((m0 - minf) * eps));
  EXPECT_NEAR(tau_measured, tau, 5e-3 * tau);
}

TEST(PlaneStressViscoelastic, PureShearRelaxesAsTheShearModulus) {
  // In-plane pure shear has no volume change and E33 = 0, so S12 = 2 G(t) E12
  // exactly, G(t) = GI + (G0 - GI) exp(-beta t), whatever the step (1e-12 relative).
  const ViscoelasticPlaneStress law(kK, kG0, kGI, kBeta);
  const double e[3] = {0.0, 0.0, 0.01};
  ViscoelasticPoint p;
  double s[3];
  ViscoelasticPlaneStress::stress(law.step(0.0), e, p, s);
  const double dt = 0.013;  // beta dt = 0.65: large steps are still exact here
  const auto st = law.step(dt);
  for (int n = 1; n <= 10; ++n) {
    ViscoelasticPlaneStress::stress(st, e, p, s);
    const double g = kGI + (kG0 - kGI) * std::exp(-kBeta * n * dt);
    EXPECT_NEAR(s[2], 2.0 * g * 0.01, 1e-12 * 2.0 * kG0 * 0.01) << n;
    EXPECT_NEAR(s[0], 0.0, 1e-12 * 2.0 * kG0 * 0.01);
    EXPECT_NEAR(p.e[3], 0.0, 1e-15);
  }
}

TEST(PlaneStressViscoelastic, ElasticLimits) {
  // G0 = GI: St. Venant-Kirchhoff with K, GI; beta = 0: with K, G0; beta dt
  // huge (a = g = 0): with K, GI. Any strain path, 1e-12 relative.
  const double path[3][3] = {{0.01, -0.004, 0.002}, {0.03, 0.01, -0.006}, {-0.01, 0.02, 0.0}};
  struct Case {
    double g0, gi, beta, dt, g_elastic;
  };
  const Case cases[] = {{kGI, kGI, kBeta, 1e-3, kGI}, {kG0, kGI, 0.0, 1e-3, kG0}, {kG0, kGI, 1e30, 1.0, kGI}};
  for (const Case& c : cases) {
    const ViscoelasticPlaneStress law(kK, c.g0, c.gi, c.beta);
    const ElasticPlaneStress ref(youngs(kK, c.g_elastic), poisson(kK, c.g_elastic));
    const auto st = law.step(c.dt);
    ViscoelasticPoint p;
    for (const auto& e : path) {
      double s[3], sr[3];
      ViscoelasticPlaneStress::stress(st, e, p, s);
      ref.stress(e, sr);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i], sr[i], 1e-12 * kK) << c.g0 << " " << c.beta;
      EXPECT_NEAR(p.e[3], ref.thickness_strain(e), 1e-14);
      // The history stays deviatoric.
      EXPECT_NEAR(p.q[0] + p.q[1] + p.q[3], 0.0, 1e-12 * kK * 0.03);
    }
  }
}

TEST(PlaneStressViscoelastic, ShortTimeModuli) {
  // E0 = 9 K G0 / (3 K + G0), nu0 = (3 K - 2 G0) / (2 (3 K + G0)): exact to rounding.
  const ViscoelasticPlaneStress law(kK, kG0, kGI, kBeta);
  EXPECT_NEAR(law.short_time_youngs(), youngs(kK, kG0), 1e-15 * kK);
  EXPECT_NEAR(law.short_time_poisson(), poisson(kK, kG0), 1e-15);
  // And the step of zero length meets them: uniaxial stress E11 = eps,
  // E22 = -nu0 eps gives S11 = E0 eps, S22 = 0 (1e-12 relative).
  ViscoelasticPoint p;
  const double e[3] = {0.01, -poisson(kK, kG0) * 0.01, 0.0};
  double s[3];
  ViscoelasticPlaneStress::stress(law.step(0.0), e, p, s);
  EXPECT_NEAR(s[0], youngs(kK, kG0) * 0.01, 1e-12 * kK);
  EXPECT_NEAR(s[1], 0.0, 1e-12 * kK);
}

// *MAT_MOONEY-RIVLIN_RUBBER: latex-like constants (A, B in Pa).
constexpr double kA = 0.18e6, kB = 0.05e6;

// In-plane Green-Lagrange strain of principal stretches l1, l2.
std::array<double, 3> stretch(double l1, double l2) {
  return {0.5 * (l1 * l1 - 1.0), 0.5 * (l2 * l2 - 1.0), 0.0};
}

TEST(PlaneStressRubber, UniaxialNominalStressIsMooneyRivlins) {
  // Uniaxial stress of incompressible rubber: lambda2 = lambda3 =
  // lambda^(-1/2), S22 = 0 and P11 = lambda S11 = 2 (lambda - lambda^-2)
  // (A + B / lambda), in tension and in compression (1e-12 relative).
  const RubberPlaneStress law(kA, kB);
  for (const double l : {0.3, 0.6, 0.9, 1.0, 1.1, 1.5, 3.0}) {
    const auto e = stretch(l, 1.0 / std::sqrt(l));
    double s[3];
    law.stress(e.data(), s);
    const double p = 2.0 * (l - 1.0 / (l * l)) * (kA + kB / l);
    EXPECT_NEAR(l * s[0], p, 1e-12 * (kA + kB) * (1.0 + 1.0 / (l * l))) << l;
    EXPECT_NEAR(s[1], 0.0, 1e-12 * (kA + kB) / (l * l)) << l;
    EXPECT_EQ(s[2], 0.0);
    // The thickness stretch of incompressibility: lambda3^2 = 1 + 2 E33 = 1 / lambda.
    EXPECT_NEAR(1.0 + 2.0 * RubberPlaneStress::thickness_strain(e.data()), 1.0 / l, 1e-14 / l) << l;
  }
}

TEST(PlaneStressRubber, EquibiaxialNominalStressIsMooneyRivlins) {
  // Equibiaxial stretch lambda (lambda3 = lambda^-2): P = lambda S11 =
  // 2 (lambda - lambda^-5) (A + B lambda^2) (1e-12 relative).
  const RubberPlaneStress law(kA, kB);
  for (const double l : {0.7, 0.95, 1.05, 1.4, 2.0}) {
    const auto e = stretch(l, l);
    double s[3];
    law.stress(e.data(), s);
    const double p = 2.0 * (l - std::pow(l, -5.0)) * (kA + kB * l * l);
    const double scale = (kA + kB * l * l) * (l + std::pow(l, -5.0));
    EXPECT_NEAR(l * s[0], p, 1e-12 * scale) << l;
    EXPECT_NEAR(s[1], s[0], 1e-12 * scale) << l;
  }
}

TEST(PlaneStressRubber, SmallStrainIsIncompressibleHookeWithShearModulusTwiceAPlusB) {
  // Linearised: the plane-stress law of E = 6 (A + B), nu = 1/2, and
  // S12 = 2 G E12 with G = 2 (A + B): within 1e-5 relative at strains of 1e-6.
  const RubberPlaneStress law(kA, kB);
  const ElasticPlaneStress hooke(6.0 * (kA + kB), 0.5);
  const double e[3] = {1.0e-6, -0.4e-6, 0.7e-6};
  double s[3], sh[3];
  law.stress(e, s);
  hooke.stress(e, sh);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i], sh[i], 1e-5 * 6.0 * (kA + kB) * 1e-6) << i;
  EXPECT_NEAR(sh[2], 2.0 * 2.0 * (kA + kB) * e[2], 1e-15 * kA);
}

TEST(PlaneStressRubber, CompressionStiffensWhereStVenantKirchhoffSoftens) {
  // Uniaxial compression to lambda = 0.1: St. Venant-Kirchhoff's nominal
  // stress P = E lambda (lambda^2 - 1) / 2 turns back at lambda = 1/sqrt(3)
  // (a squeezed element collapses); neo-Hooke's (B = 0),
  // P = 2 A (lambda - lambda^-2), falls ever faster: its slope (differences
  // of 1e-3 in lambda) never below the small-strain E = 6 A and growing.
  const RubberPlaneStress law(kA, 0.0);
  double p_prev = 0.0, slope_prev = 0.0;
  const double dl = 1e-3;
  for (int k = 0; k <= 900; ++k) {
    const double l = 1.0 - k * dl;
    const auto e = stretch(l, 1.0 / std::sqrt(l));
    double s[3];
    law.stress(e.data(), s);
    const double p = l * s[0];
    if (k > 0) {
      const double slope = (p_prev - p) / dl;
      EXPECT_GE(slope, 6.0 * kA * (1.0 - 1e-3)) << l;  // 6 A at lambda = 1
      if (k > 1) {
        EXPECT_GT(slope, slope_prev) << l;
      }
      slope_prev = slope;
    }
    p_prev = p;
  }
}

}  // namespace
}  // namespace demfem::fem
