// A spherical membrane under internal pressure: the elastic one grows by the
// thin-shell dR = p R^2 (1 - nu) / (2 E t); a visco-elastic one (*MAT_006)
// creeps toward its long-time radius with the retardation time of its
// material; the energy balance closes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "demfem/fem/structure.hpp"
#include "support/fem_builders.hpp"

namespace demfem {
namespace {

using fem::Formulation;
using fem::Structure;

constexpr double kR = 1.0, kT = 0.01, kRho = 1000.0;

double mean_radius(const Structure& s) {
  double r = 0.0;
  for (const Vec3& x : s.positions()) r += norm(x);
  return r / static_cast<double>(s.nodes());
}

// The sphere of n x n quads per cube face (or triangles), pressure p ramped
// up over `ramp` and then held, mass damping `damping`.
Structure pressurised_sphere(const fem::Material& mat, int n, bool triangles, double p, double ramp,
                             double damping) {
  fem::Model m;
  const int32_t mi = m.add_material(mat);
  const int32_t part = m.add_part(test::part(1, mi, Formulation::Membrane));
  const auto segments = test::add_cube_sphere(m, part, kR, n, kT, triangles);
  Loading loading;
  loading.curves.push_back(test::curve(1, {0.0, ramp, 1e9}, {0.0, 1.0, 1.0}));
  for (const auto& seg : segments) {
    fem::SegmentPressure sp;
    sp.node = seg;
    sp.curve = 0;
    sp.scale = p;
    m.pressures.push_back(sp);
  }
  m.damping.value = damping;
  return Structure(std::move(m), std::move(loading));
}

// The breathing mode of a membrane sphere: omega^2 = 2 E / (rho R^2 (1 - nu)).
double breathing_omega(double youngs, double poisson) {
  return std::sqrt(2.0 * youngs / (kRho * kR * kR * (1.0 - poisson)));
}

TEST(FemMembraneSphere, ElasticGrowthMatchesThinShellTheory) {
  const double E = 1e6, nu = 0.3;
  const double dr_target = 1e-3 * kR;  // small strain
  const double p = dr_target * 2.0 * E * kT / (kR * kR * (1.0 - nu));
  const double omega = breathing_omega(E, nu);
  for (bool triangles : {false, true}) {
    Structure s =
        pressurised_sphere(test::elastic(1, kRho, E, nu), 12, triangles, p, 2.0 / omega, 2.0 * omega);
    const double r0 = mean_radius(s);
    const int steps = static_cast<int>(20.0 / omega / s.dt());
    for (int k = 0; k < steps; ++k) ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
    const double dr = mean_radius(s) - r0;
    const double exact = p * kR * kR * (1.0 - nu) / (2.0 * E * kT);
    const fem::FemEnergies e = s.energies();
    const double balance = std::abs(e.internal + e.kinetic + e.damping - e.external) / e.external;
    std::printf("membrane sphere (%s): dR %.6e, thin shell %.6e, error %.3f %%, energy balance %.2e\n",
                triangles ? "triangles" : "quads", dr, exact, 100.0 * (dr / exact - 1.0), balance);
    // Issue: within 2 %.
    EXPECT_NEAR(dr / exact, 1.0, 0.02) << (triangles ? "triangles" : "quads");
    EXPECT_LT(balance, 0.01);
  }
}

TEST(FemMembraneSphere, ViscoelasticCreepHasTheRetardationTimeOfTheMaterial) {
  // Elastic bulk K, shear relaxing from G0 to GI at BETA. Under a constant
  // membrane stress the equibiaxial strain is sigma (1/(6 G) + 2/(9 K)) in
  // terms of the shear compliance, and the standard-solid shear creep
  // compliance J(t) = 1/GI - (1/GI - 1/G0) exp(-t / tau) has
  // tau = G0 / (GI BETA): the radius creeps with that time constant.
  fem::Material mat;
  mat.id = 1;
  mat.kind = fem::MaterialKind::Viscoelastic;
  mat.density = kRho;
  mat.bulk = 5e6;
  mat.g0 = 1e6;
  mat.gi = 0.5e6;
  mat.youngs = 9.0 * mat.bulk * mat.g0 / (3.0 * mat.bulk + mat.g0);
  mat.poisson = (3.0 * mat.bulk - 2.0 * mat.g0) / (6.0 * mat.bulk + 2.0 * mat.g0);
  const double omega = breathing_omega(mat.youngs, mat.poisson);
  // Creep 80 times slower than the breathing, so the membrane follows it
  // quasi-statically: the damped membrane lags the creep by about 2/omega,
  // 0.4 % of tau (halving tau doubles the error: it is that lag, not the law).
  const double tau = 80.0 * 2.0 * std::numbers::pi / omega;
  mat.beta = mat.g0 / (mat.gi * tau);
  const double sigma_factor = kR / (2.0 * kT);  // membrane stress per unit pressure
  const double p =
      1e-3 / (sigma_factor * (1.0 / (6.0 * mat.gi) + 2.0 / (9.0 * mat.bulk)));  // ~0.1 % creep strain
  // The short- and long-time strains of this mesh: elastic spheres with the
  // bulk modulus and G0 or GI (the creep is measured between them, so the
  // mesh's faceting error, ~1 % of the strain, does not enter the time).
  auto elastic_equivalent = [&](double g) {
    return test::elastic(1, kRho, 9.0 * mat.bulk * g / (3.0 * mat.bulk + g),
                         (3.0 * mat.bulk - 2.0 * g) / (6.0 * mat.bulk + 2.0 * g));
  };
  auto static_strain = [&](double g) {
    Structure e = pressurised_sphere(elastic_equivalent(g), 8, false, p, 1.0 / omega, 2.0 * omega);
    const double r0 = mean_radius(e);
    const int steps = static_cast<int>(30.0 / omega / e.dt());
    for (int k = 0; k < steps; ++k) EXPECT_EQ(e.step(), Status::Ok) << e.last_error();
    return (mean_radius(e) - r0) / r0;
  };
  const double e_short = static_strain(mat.g0), e_long = static_strain(mat.gi);
  Structure s = pressurised_sphere(mat, 8, false, p, 1.0 / omega, 2.0 * omega);
  const double r0 = mean_radius(s);
  // Sample the radius from 3 breathing periods on (past the ramp) to 4 tau.
  const double t_first = 3.0 * 2.0 * std::numbers::pi / omega;
  double worst = 0.0;
  double t_63 = -1.0;  // when 1 - 1/e of the creep is done
  const double e_63 = e_long - (e_long - e_short) * std::exp(-1.0);
  const int steps = static_cast<int>(4.0 * tau / s.dt());
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
    const double strain = (mean_radius(s) - r0) / r0;
    if (t_63 < 0.0 && strain >= e_63) t_63 = s.time();
    if (s.time() > t_first) {
      const double t_eff = s.time() - 0.5 / omega;  // the ramp's mid-point
      const double exact = e_long - (e_long - e_short) * std::exp(-t_eff / tau);
      worst = std::max(worst, std::abs(strain - exact) / (e_long - e_short));
    }
  }
  const double tau_measured = t_63 - 0.5 / omega;
  std::printf(
      "viscoelastic sphere: creep time %.5f s, material G0/(GI BETA) %.5f s (%.2f %%); "
      "worst deviation from the creep curve %.2f %% of the creep\n",
      tau_measured, tau, 100.0 * (tau_measured / tau - 1.0), 100.0 * worst);
  EXPECT_NEAR(tau_measured / tau, 1.0, 0.03);
  EXPECT_LT(worst, 0.05);
  // The work of the element forces includes what the material dissipates.
  const fem::FemEnergies e = s.energies();
  const double balance = std::abs(e.internal + e.kinetic + e.damping - e.external) / e.external;
  std::printf("viscoelastic sphere: energy balance %.2e\n", balance);
  EXPECT_LT(balance, 0.01);
}

}  // namespace
}  // namespace demfem
