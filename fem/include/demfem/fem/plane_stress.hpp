#pragma once
// The plane-stress laws of the membranes (membrane.hpp): second
// Piola-Kirchhoff stress S from the in-plane Green-Lagrange strain E, with the
// through-thickness stress S33 = 0. Symmetric in-plane tensors are stored as
// {11, 22, 12}, the 12 entry the tensor component (not the engineering shear
// strain 2 E12). The stress functions are inline: the element loops call them
// once per integration point.
#include <cmath>

#include "demfem/fem/material.hpp"

namespace demfem::fem {

// *MAT_ELASTIC as St. Venant-Kirchhoff: the 3-D law S = lambda tr(E) I + 2 mu E
// with S33 = 0, i.e. E33 = -nu / (1 - nu) (E11 + E22), leaves
//   S = E / (1 - nu^2) [(1 - nu) E + nu tr(E) I]:
//   S11 = c (E11 + nu E22), S22 = c (E22 + nu E11), S12 = c (1 - nu) E12 = 2 G E12,
// c = E / (1 - nu^2). Hyperelastic: W = S:E / 2 per unit reference volume.
struct ElasticPlaneStress {
  double c = 0.0;   // E / (1 - nu^2)
  double nu = 0.0;  // Poisson's ratio

  ElasticPlaneStress() = default;
  ElasticPlaneStress(double youngs, double poisson) : c(youngs / (1.0 - poisson * poisson)), nu(poisson) {}

  void stress(const double e[3], double s[3]) const {
    s[0] = c * (e[0] + nu * e[1]);
    s[1] = c * (e[1] + nu * e[0]);
    s[2] = c * (1.0 - nu) * e[2];
  }
  // The thickness strain E33 that makes S33 zero.
  double thickness_strain(const double e[3]) const { return -nu / (1.0 - nu) * (e[0] + e[1]); }
};

// *MAT_MOONEY-RIVLIN_RUBBER in a membrane: incompressible rubber,
// W = A (I1 - 3) + B (I2 - 3). Incompressibility gives the thickness stretch
// lambda3^2 = C33 = 1 / J^2 (J^2 = det C, C = I + 2 E in the plane) and, with
// S33 = 0, eliminates the pressure: with adj C = [C22, -C12; -C12, C11]
// (C^-1 = adj C / J^2),
//   S = 2A (I - adj C / J^4) + 2B (adj C + I / J^2 - tr C adj C / J^4).
// Small strain: shear modulus 2 (A + B), Young's modulus 6 (A + B), nu = 1/2.
// Why a membrane of latex needs it: St. Venant-Kirchhoff's nominal stress in
// compression peaks at a stretch of 1/sqrt(3) and falls back to zero, so a
// squeezed element softens, takes all the squeeze and collapses; here the
// resistance grows without bound as the area vanishes (uniaxial:
// P = 2 (lambda - lambda^-2) (A + B / lambda), equibiaxial:
// P = 2 (lambda - lambda^-5) (A + B lambda^2)).
struct RubberPlaneStress {
  double a2 = 0.0;  // 2 A
  double b2 = 0.0;  // 2 B

  RubberPlaneStress() = default;
  RubberPlaneStress(double a, double b) : a2(2.0 * a), b2(2.0 * b) {}

  void stress(const double e[3], double s[3]) const {
    const double c11 = 1.0 + 2.0 * e[0], c22 = 1.0 + 2.0 * e[1], c12 = 2.0 * e[2];
    const double inv_j2 = 1.0 / (c11 * c22 - c12 * c12);
    const double inv_j4 = inv_j2 * inv_j2;
    // S = ka I + kb adj C with
    const double ka = a2 + b2 * inv_j2;
    const double kb = b2 - (a2 + b2 * (c11 + c22)) * inv_j4;
    s[0] = ka + kb * c22;
    s[1] = ka + kb * c11;
    s[2] = -kb * c12;
  }
  // E33 = (C33 - 1) / 2 = (1 / J^2 - 1) / 2.
  static double thickness_strain(const double e[3]) {
    const double c11 = 1.0 + 2.0 * e[0], c22 = 1.0 + 2.0 * e[1], c12 = 2.0 * e[2];
    return 0.5 * (1.0 / (c11 * c22 - c12 * c12) - 1.0);
  }
};

// The history of one integration point of *MAT_VISCOELASTIC: the hereditary
// (relaxing) part q of the stress and the strain of the last step, both with
// components 11, 22, 12, 33. Zero in the reference state.
struct ViscoelasticPoint {
  double q[4] = {0.0, 0.0, 0.0, 0.0};
  double e[4] = {0.0, 0.0, 0.0, 0.0};  // E11, E22, E12 and the thickness strain E33
};

// *MAT_VISCOELASTIC: elastic bulk K, shear relaxing as
// G(t) = GI + (G0 - GI) exp(-beta t). A 3-D law of the small-strain form on
// the Green-Lagrange strain eps (E11, E22, E12 and the thickness strain E33):
//   sigma = K tr(eps) I + 2 GI dev(eps) + q,
//   q_{n+1} = a q_n + 2 (G0 - GI) g [dev(eps_{n+1}) - dev(eps_n)],
//   a = exp(-beta dt), g = (1 - a) / (beta dt) (g = 1 for beta dt = 0),
// the exact hereditary integral of G(t) for a strain linear in time over the
// step. E33 is solved each step, in closed form, from sigma33 = 0 (sigma33 is
// linear in E33), and S = sigma in the plane. A strain applied in a step of
// zero length meets the short-time moduli K, G0; held, the shear relaxes to GI.
// With G0 = GI (or beta -> infinity: a = g = 0) the law is St. Venant-Kirchhoff
// with K and GI; with beta = 0 it is St. Venant-Kirchhoff with K and G0.
// Equibiaxial plane stress relaxes from 18 K G0 / (3 K + 4 G0) E to
// 18 K GI / (3 K + 4 GI) E with the time constant
// (3 K + 4 G0) / ((3 K + 4 GI) beta).
struct ViscoelasticPlaneStress {
  double bulk = 0.0, g0 = 0.0, gi = 0.0, beta = 0.0;

  // What one step of length dt needs (one exp per step, not per point).
  struct Step {
    double a = 1.0;        // exp(-beta dt): decay of the history
    double gv = 0.0;       // (G0 - GI) g: the relaxing modulus of the step's increment
    double gs = 0.0;       // GI + gv: the shear modulus of the step's increment
    double k = 0.0;        // K
    double e33_c = 0.0;    // (2 gs / 3 - K) / (K + 4 gs / 3): E33 per E11 + E22
    double e33_inv = 0.0;  // 1 / (K + 4 gs / 3)
  };

  ViscoelasticPlaneStress() = default;
  ViscoelasticPlaneStress(double bulk_, double g0_, double gi_, double beta_)
      : bulk(bulk_), g0(g0_), gi(gi_), beta(beta_) {}

  Step step(double dt) const;

  // The short-time (instantaneous) Young's modulus 9 K G0 / (3 K + G0) and
  // Poisson's ratio (3 K - 2 G0) / (2 (3 K + G0)): the stiffest response.
  double short_time_youngs() const { return Material::from_bulk_shear(bulk, g0).youngs; }
  double short_time_poisson() const { return (3.0 * bulk - 2.0 * g0) / (2.0 * (3.0 * bulk + g0)); }

  // Advances the point to the in-plane strain e at the end of the step: S
  // from e and the point's history, then the history (q and the strain with
  // its new E33) to the end of the step.
  static void stress(const Step& st, const double e[3], ViscoelasticPoint& p, double s[3]) {
    // History terms r = a q_n - 2 gv dev(eps_n): sigma = K tr I + 2 gs dev(eps) + r.
    const double mn = (p.e[0] + p.e[1] + p.e[3]) * (1.0 / 3.0);
    const double r0 = st.a * p.q[0] - 2.0 * st.gv * (p.e[0] - mn);
    const double r1 = st.a * p.q[1] - 2.0 * st.gv * (p.e[1] - mn);
    const double r2 = st.a * p.q[2] - 2.0 * st.gv * p.e[2];
    const double r3 = st.a * p.q[3] - 2.0 * st.gv * (p.e[3] - mn);
    // sigma33 = K (E11 + E22 + E33) + 2 gs (2 E33 - E11 - E22) / 3 + r3 = 0.
    const double e33 = st.e33_c * (e[0] + e[1]) - st.e33_inv * r3;
    const double tr = e[0] + e[1] + e33;
    const double m = tr * (1.0 / 3.0);
    const double d0 = e[0] - m, d1 = e[1] - m, d3 = e33 - m;
    const double kt = st.k * tr;
    const double g2 = 2.0 * st.gs;
    s[0] = kt + g2 * d0 + r0;
    s[1] = kt + g2 * d1 + r1;
    s[2] = g2 * e[2] + r2;
    // q_{n+1} = a q_n + 2 gv (dev(eps_{n+1}) - dev(eps_n)) = r + 2 gv dev(eps_{n+1}).
    const double v2 = 2.0 * st.gv;
    p.q[0] = r0 + v2 * d0;
    p.q[1] = r1 + v2 * d1;
    p.q[2] = r2 + v2 * e[2];
    p.q[3] = r3 + v2 * d3;
    p.e[0] = e[0];
    p.e[1] = e[1];
    p.e[2] = e[2];
    p.e[3] = e33;
  }
};

}  // namespace demfem::fem
