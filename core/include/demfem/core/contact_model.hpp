#pragma once
// One contact model per pair of parts, after LAMMPS's GranularModel
// (src/GRANULAR/granular_model.h): the model of a pair that can touch
// (sphere part x sphere part, sphere part x planar wall, sphere part x FE
// surface part) is built once, before the run, from named sub-models, and
// all three kernels (forces.cpp's sphere-sphere and sphere-wall loops,
// coupling.cpp's sphere-segment contacts) call the one evaluate() below.
//
// Sub-models (each a small unit in law/ with its reference-value tests):
//   normal      LS-DYNA linear (NORMK) or Hertz (Y*): the template parameter
//               of evaluate(), so the hot loop has no per-contact branch on it
//   damping     fractions of critical (NDAMP, TDAMP; a coupling's DAMP) or,
//               with Hertz, the restitution COR through beta
//   tangential  spring with history, Coulomb limit FRIC
//   rolling     EPSD2 spring, limit FRICR R* |Fn|
//   twisting    spring-dashpot-slider, limit FRICT a |Fn|
//   cohesion    capillary bridge (CAP: GAMMA, VOL, ANG); room for JKR/DMT
// The kernels own the geometry (normal, overlap, levers, what moves) and the
// history arrays; the model owns the forces, torques and elastic energy.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "demfem/base/vec3.hpp"
#include "demfem/core/law/capillary.hpp"
#include "demfem/core/law/dashpot_step.hpp"
#include "demfem/core/law/normal_hertz.hpp"
#include "demfem/core/law/normal_linear.hpp"
#include "demfem/core/law/rolling_epsd2.hpp"
#include "demfem/core/law/tangential_history.hpp"
#include "demfem/core/law/twisting_sds.hpp"

namespace demfem {

enum class NormalLaw : int {
  Linear = 0,  // LS-DYNA's linear spring-dashpot (*CONTROL_DISCRETE_ELEMENT)
  Hertz = 1,   // Hertz-Mindlin with history, LIGGGHTS `model hertz tangential history`
};

// The coefficients of one pair's contact, by sub-model; fixed during a run.
struct ContactModel {
  // normal, linear law: Kn = k_i r_i k_j r_j / (k_i r_i + k_j r_j) NORMK
  // (a coupling's SFP folded in).
  double normk = 0.01;
  // normal and damping, Hertz law: 4/3 Y*, the dashpot from beta, kt / kn and
  // gt / gn folded per pair (law::hertz_constants; SFP folded in).
  law::HertzConstants hertz;
  // damping, linear law: NDAMP, TDAMP sqrt(SHEARK), SHEARK.
  law::LinearDashpots linear;
  double mu = 0.0;     // tangential: Coulomb coefficient (inf: no sliding)
  double mu_r = 0.0;   // rolling: FRICR
  double frict = 0.0;  // twisting: FRICT
  // cohesion: capillary bridge of surface tension `gamma` (0: none), bridge
  // volume fraction `capvol`, contact angle `capang` [degrees].
  double gamma = 0.0, capvol = 0.0, capang = 0.0;

  // The bridge's pull at contact and at a separation s > 0 (0 beyond rupture).
  double cohesion_at_contact(double ri, double rj) const {
    return law::capillary(ri, rj, gamma, capvol, capang).max_force;
  }
  double cohesion_apart(double ri, double rj, double separation) const {
    return law::capillary(ri, rj, gamma, capvol, capang).force(separation);
  }
  // The bridge's potential at separation s (< 0 overlapping; <= 0: it holds
  // the pair), for the energy balance.
  double cohesion_energy(double ri, double rj, double separation) const {
    return law::capillary(ri, rj, gamma, capvol, capang).potential(separation);
  }
};

// The optional sub-models a kernel runs, the same for every contact of one
// call (a pair whose coefficient is 0 gets a zero force or torque from it).
struct ContactOptions {
  bool tangential = false;
  bool rolling = false;
  bool twisting = false;
  bool capillary = false;
};

// One contact as its kernel sees it. Sphere i is the one n points to; the
// partner j is a sphere, a wall or a surface.
struct ContactInput {
  Vec3 n;                         // unit normal, toward i
  double overlap = 0.0;           // > 0 in contact
  double r_eff = 0.0;             // R* (a wall or surface: r_i)
  double m_eff = 0.0;             // m* (a rigid partner: m_i)
  double vn = 0.0;                // relative normal velocity (< 0 approaching)
  double r_i = 0.0, r_j = 0.0;    // radii (cohesion)
  double kr_i = 0.0, kr_j = 0.0;  // linear law: bulk modulus x radius of each side (inf: rigid partner)
  Vec3 w_rel;                     // w_i - w_j (rolling, twisting)
  // History (law/dashpot_step.hpp, the linear law): the contact's first
  // step, and its vn a step before (ignored on the first step).
  bool first = false;
  double vn_prev = 0.0;
};

// What the model gives back: forces and torques on i (j gets the opposite).
struct ContactForces {
  double fn = 0.0;        // normal spring + dashpot (> 0 pushes i away), without cohesion
  Vec3 force;             // (fn - cohesion) n + ft
  Vec3 ft;                // tangential force (tangential on)
  Vec3 m_roll;            // rolling torque (rolling on)
  double m_twist = 0.0;   // twisting torque about n (twisting on)
  double energy_n = 0.0;  // elastic energy of the normal spring (energy asked)
  double energy_t = 0.0;  // of the tangential spring (energy asked, tangential on)
};

// Evaluates contact k and updates its springs in place: shear[k] (the
// tangential spring), roll[k] (the rolling torque spring), twist[k] (the
// twist angle), each touched only when its sub-model is on (the arrays of
// the others may be empty). `slip()` gives the slip velocity at the contact
// point, asked only by the tangential sub-model (the kernel knows the levers
// and what moves). Always inlined into its kernel (the compiler would
// otherwise call it per contact), so that it is the kernel's own code on
// its own arrays; allocates nothing.
template <NormalLaw L, class Slip>
[[gnu::always_inline]] inline ContactForces evaluate(const ContactModel& m, const ContactOptions& on,
                                                     const ContactInput& in, Slip&& slip,
                                                     Vec3* __restrict shear, Vec3* __restrict roll,
                                                     double* __restrict twist, size_t k, double dt,
                                                     bool energy) {
  ContactForces out;
  law::SpringDashpots sd;
  double sqrt_rd = 0.0;  // sqrt(R* d): Hertz's contact radius (twisting's lever)
  if constexpr (L == NormalLaw::Linear) {
    sd = law::linear_contact(m.linear, law::linear_stiffness(in.kr_i, in.kr_j, m.normk), in.m_eff);
    if (on.twisting) sqrt_rd = std::sqrt(in.r_eff * in.overlap);
    if (energy) out.energy_n = law::LinearNormal{sd.kn, sd.gn}.energy(in.overlap);
  } else {
    sqrt_rd = std::sqrt(in.r_eff * in.overlap);
    sd = law::hertz_contact(m.hertz, sqrt_rd, in.m_eff);
    if (energy) out.energy_n = law::HertzNormal{sd.kn, sd.gn}.energy(in.overlap);
  }
  // The linear law's dashpot at the end of the step, weighted on the
  // contact's first step (law/dashpot_step.hpp). The spring's change over
  // the last drift: all of it on the first step, else Kn times the overlap
  // closed, -vn dt. Hertz's dashpot takes the half-step velocity.
  double fn;
  if constexpr (L == NormalLaw::Linear) {
    const double spring = sd.kn * in.overlap;
    fn = spring;
    if (sd.gn != 0.0) {
      const double change = in.first ? spring : sd.kn * (-in.vn * dt);
      const double vn = law::dashpot_velocity(in.vn, in.first ? in.vn : in.vn_prev, change, in.m_eff, dt);
      fn -= (in.first ? sd.gn * law::onset_weight(in.overlap, in.vn, dt) : sd.gn) * vn;
    }
  } else {
    fn = sd.kn * in.overlap - sd.gn * in.vn;
  }
  out.fn = fn;
  double fn_total = fn;
  if (on.capillary) fn_total -= m.cohesion_at_contact(in.r_i, in.r_j);
  out.force = fn_total * in.n;
  if (on.tangential) {
    out.ft = law::tangential_force(shear[k], in.n, slip(), sd.kt, sd.gt, m.mu, fn, dt);
    out.force += out.ft;
    if (energy) out.energy_t = 0.5 * sd.kt * norm2(shear[k]);
  }
  if (on.rolling) out.m_roll = law::rolling_torque(roll[k], in.n, in.w_rel, sd.kn, m.mu_r, in.r_eff, fn, dt);
  if (on.twisting)
    out.m_twist = law::twisting_torque(twist[k], dot(in.w_rel, in.n), sd.kt, sd.gt, sqrt_rd, m.frict, fn, dt);
  return out;
}

// The first step apart of a linear contact (law/dashpot_step.hpp): the
// normal force on i (< 0 pulls it back) that completes the impulse of the
// last contact step's dashpot; 0 for an undamped pair or one not
// separating. gap > 0 the distance apart, vn > 0 the separating velocity.
inline double linear_exit_force(const ContactModel& m, double kr_i, double kr_j, double m_eff, double gap,
                                double vn, double dt) {
  const double w = law::exit_weight(gap, vn, dt);
  if (w == 0.0 || m.linear.ndamp == 0.0) return 0.0;
  const law::SpringDashpots sd =
      law::linear_contact(m.linear, law::linear_stiffness(kr_i, kr_j, m.normk), m_eff);
  return -w * sd.gn * vn;
}

// The coefficients a pair's model is built from, resolved: the global
// *CONTROL_DISCRETE_ELEMENT / *DEMFEM_DE_MODEL values or the pair's own
// (*DEMFEM_DE_PAIR), or a coupling's FRICS, FRICD and DAMP.
struct PairCoefficients {
  double fric = 0.0;   // Coulomb (inf: no sliding)
  double fricr = 0.0;  // rolling
  double frict = 0.0;  // twisting
  double ndamp = 0.0;  // linear law: normal damping, fraction of critical
  double tdamp = 0.0;  // linear law: tangential damping, fraction of critical
  // Hertz law: its damping, law::hertz_beta(COR) or, for a fraction of
  // critical, damping_ratio_beta(DAMP).
  double beta = 0.0;
};

// The Hertz beta for which the dashpots are the fraction `ratio` of critical
// damping on the tangent stiffness, gn = 2 ratio sqrt(Sn m*) and
// gt = 2 ratio sqrt(St m*): beta = -ratio / sqrt(5/6).
inline double damping_ratio_beta(double ratio) { return -ratio / std::sqrt(5.0 / 6.0); }

// Builds a pair's model. y_eff, g_eff: the pair's Hertz moduli; sfp scales
// the springs (a coupling's SFP), and the dashpots with sqrt(sfp), so that
// they keep their fraction of critical.
ContactModel make_contact_model(const PairCoefficients& c, double normk, double sheark, double y_eff,
                                double g_eff, double sfp = 1.0);

}  // namespace demfem
