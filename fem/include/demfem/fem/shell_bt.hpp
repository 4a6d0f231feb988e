#pragma once
// Belytschko-Tsay 4-node shells (*SECTION_SHELL ELFORM 2): a corotational
// frame per element, one in-plane integration point, NIP points through the
// thickness (Gauss), Mindlin transverse shear with factor SHRF (5/6), nodal
// rotations, hypoelastic plane stress (*MAT_ELASTIC) in the corotational
// frame, and Belytschko-Tsay hourglass control of the membrane, bending and
// transverse modes. Triangles (N3 = N4) are accepted as degenerate quads.
//
// Kinematics (Belytschko, Lin & Tsay 1984; LS-DYNA Theory Manual), with the
// nodal angular velocities w the physical ones (right hand, global axes):
// a point at height z above the mid-surface moves with v = v_m + z w x e3, so
// in the corotational frame
//   d_x = dvx/dx + z dwy/dx,  d_y = dvy/dy - z dwx/dy,
//   2 d_xy = dvx/dy + dvy/dx + z (dwy/dy - dwx/dx),
//   2 d_xz = dvz/dx + wy,     2 d_yz = dvz/dy - wx,
// (texts writing d_x = dvx/dx - z dtheta_y/dx take theta of the opposite sign)
// (wx, wy at the element centre: the mean of the nodes; the centroid, 1/3
// each, for a triangle). The thickness stays constant. The in-plane stress of
// each point and the transverse shear stress (the same at every point for
// *MAT_ELASTIC, sigma_xz += SHRF G 2 d_xz dt) are stored in the corotational
// frame; warping (nodes off the mean plane) is not corrected for.
//
// Energy convention (ForceTotals in element_block.hpp): add_forces adds the
// internal forces as they act on the nodes (the restoring forces, -B^T sigma
// A), and internal_power is the power of exactly those forces and moments
// with the velocities given, sum over the distinct nodes of f.v + m.w. It is
// therefore <= 0 while an elastic element is being loaded, and the strain
// energy is W_int = -integral of internal_power dt (Structure uses the
// trapezoid of the forces before and after the step). hourglass_power is the
// part of internal_power that the hourglass forces contribute.
#include <cmath>
#include <cstddef>
#include <vector>

#include "demfem/base/rules.hpp"
#include "demfem/base/vec3.hpp"
#include "demfem/fem/element_block.hpp"
#include "demfem/fem/material.hpp"

namespace demfem::fem {

// *HOURGLASS (IHQ, QM): viscous forms 1-3 resist hourglass velocities, the
// stiffness forms 4-5 resist hourglass displacements (the ones a static
// solution by dynamic relaxation needs). LS-DYNA's default is 1 (viscous);
// demfem's is 4 (stiffness), QM 0.1, so that static problems converge
// without spurious modes. IHQ 0 means LS-DYNA's default (viscous); QM 0
// turns hourglass control off.
//
// Hourglass shape vector (current local geometry, h = (1, -1, 1, -1)):
// gamma = h - (h.x) b1 - (h.y) b2, and the rates q = gamma.v for v = vx, vy
// (membrane), vz (transverse) and wx, wy (bending); the nodal forces are
// -gamma_I Q for each. Stiffness form (4, 5), the Theory Manual's BT form with
// r_m = r_w = r_theta = QM and BB = sum_I (b1_I^2 + b2_I^2) (about 2 / A):
//   Q_m += QM E t A BB / 8 q_m dt,  Q_w += QM SHRF G t^3 BB / 12 q_w dt,
//   Q_theta += QM E t^3 A BB / 192 q_theta dt,
// i.e. membrane ~ QM E t / 4, transverse ~ QM SHRF G t^3 / (6 A), bending ~
// QM E t^3 / 96 per unit hourglass displacement (rotation).
// Viscous form (0-3), Flanagan-Belytschko scaled to the plate:
//   Q_m = Q_w = QM rho c t sqrt(A0) / 4 q,  Q_theta = the same times the
// rotational inertia ratio I_node / m_node of the element (lump_mass), c the
// plate wave speed, so that every hourglass mode is damped at about QM of
// critical. Triangles have no hourglass modes (gamma = 0 exactly on three
// distinct nodes) and get no hourglass force.
struct HourglassControl {
  int ihq = 4;
  double qm = 0.1;
};

// *CONTROL_BULK_VISCOSITY with TYPE = -2 (LS-DYNA's standard bulk
// viscosity, extended to shells): while an element's volume shrinks, a
// pressure q = rho l (Q1 l ev^2 - Q2 c ev) on its in-plane stresses, ev the
// volumetric strain rate of the plane-stress layer ((1 - 2 nu) / (1 - nu)
// times the in-plane trace), l = sqrt(A), c the plate wave speed. It damps
// the ringing a lumped mesh gives behind a steep front (a hammer's blow on a
// pile head: +6.6 % at the front without it, +1.4 % with the defaults,
// tests/validation/pile_wave_test.cpp). Its work counts as internal energy.
// The stable step shrinks by Q2 + sqrt(Q2^2 + 1) (the linear term; the
// quadratic one grows with the compression rate, which the step, set at the
// start, cannot know: a blow whose velocity jump across an element is a few
// per cent of c adds under 10 %, inside TSSFAC's margin).
struct BulkViscosity {
  bool shells = false;  // TYPE = -2
  double q1 = 1.5;      // quadratic coefficient
  double q2 = 0.06;     // linear coefficient
  FieldCheck check() const {
    if (!(q1 >= 0.0) || !std::isfinite(q1)) return FieldError{"Q1", "must be a finite number >= 0"};
    if (!(q2 >= 0.0) || !std::isfinite(q2)) return FieldError{"Q2", "must be a finite number >= 0"};
    return std::nullopt;
  }
};

struct ShellSectionParams {
  int nip = 2;                    // points through the thickness, 1..10
  double shear_factor = 5.0 / 6;  // SHRF
};

class ShellBlock {
 public:
  // Checks the elements and stores their initial state. Throws demfem::Error
  // (InvalidInput) naming the element ("element 12: zero thickness ...") on
  // zero, negative or non-finite thickness, zero area at x0, a repeated node
  // (other than N3 = N4) or a negative node index; and, naming the block's
  // first element, on a material other than *MAT_ELASTIC, E <= 0, RO <= 0,
  // PR outside (-1, 0.5), NIP outside 1..10, SHRF <= 0, IHQ outside 0..5 or
  // QM < 0.
  ShellBlock(ElementBlock elements, const Material& material, ShellSectionParams section,
             HourglassControl hourglass, const Vec3* x0, BulkViscosity bulk_viscosity = {});

  // Adds each element's mass rho t A to its nodes (equal shares) and a
  // rotational inertia to each node large enough that the rotational
  // degrees of freedom do not lower the stable step below stable_time_step().
  // The rotational share of a node is I = m_node max(t^2 / 12, s), s chosen
  // per element from its initial geometry: the largest frequency of its
  // out-of-plane system (transverse shear coupling w and the rotations, whose
  // square is bounded by k (T / m + P / I) with k = SHRF G t A, T the largest
  // eigenvalue of sum b b^T, P the sum of the squared centre weights, plus a
  // bound of the bending and hourglass stiffness on the rotations) is held
  // at or below 2 c / L, the frequency of stable_time_step(). This is
  // LS-DYNA's rotary-inertia scaling made element-exact; for a thin square
  // with nu = 0.3 it gives s ~ 0.1 A (nu = 0: ~ 0.18 A; an equilateral
  // triangle with nu = 0: ~ 0.34 A), where the common fixed choice A / 12
  // would let the shear-rotation mode exceed 2 c / L.
  void lump_mass(double* mass, double* rotational_inertia) const;
  // min over elements of L / c (L as in MembraneBlock::stable_time_step:
  // LS-DYNA's ISDO = 0, A / longest side for a quad, 2 A / longest side for a
  // triangle, at the positions x), c the plate wave speed; with bulk
  // viscosity divided by Q2 + sqrt(Q2^2 + 1). No safety factor.
  double stable_time_step(const Vec3* x) const;
  // Adds internal nodal forces to f and moments to m, from positions x (time
  // t + dt) and the velocities v and angular velocities w at t + dt/2 (the
  // strain rates of the step); dt = 0 gives the forces of the stored state
  // (plus the viscous hourglass forces of v, w) and changes nothing. Adds to
  // totals.internal_power the power sum f.v + m.w of the forces it added
  // (<= 0 while loading: W_int = -integral of it dt) and to
  // totals.hourglass_power the hourglass part of it. Returns false, with `failure` set, on an
  // element turned inside out or collapsed (its normal reversed against the
  // previous step's, or zero) or a non-finite result; then f and m are
  // partly updated and the run must stop. Never throws, never allocates
  // (except the failure message).
  bool add_forces(const Vec3* x, const Vec3* v, const Vec3* w, double dt, Vec3* f, Vec3* m,
                  ForceTotals& totals, ElementFailure& failure);

  // Cauchy stress at the mid-surface (mean of the through-thickness points,
  // Gauss-weighted: the membrane stress N / t; transverse shear included,
  // sigma_zz = 0) and the accumulated mid-surface strain (integral of the
  // mid-surface d dt in the corotational frame; eps_zz from plane stress,
  // -nu / (1 - nu) (eps_xx + eps_yy)), both rotated to global axes with the
  // frame of the positions x. Tensor components: xx, yy, zz, xy, yz, zx.
  void element_output(size_t k, const Vec3* x, double stress[6], double strain[6]) const;

  const ElementBlock& elements() const { return e_; }
  size_t size() const { return e_.size(); }

  // The block's run state (base/state_archive.hpp): every element's
  // stresses through the thickness, hourglass resultants, strains and last
  // normal (state_ below).
  template <class A>
  void archive(A& a) {
    a("state", state_);
  }

 private:
  ElementBlock e_;
  Material mat_;
  ShellSectionParams sec_;
  HourglassControl hg_;
  BulkViscosity bulk_;
  // Implementation state. Constants of the block:
  int nip_ = 0;
  bool stiffness_hg_ = true;                           // IHQ 4, 5
  double zeta_[10] = {};                               // Gauss points on [-1/2, 1/2] (times t: heights)
  double weight_[10] = {};                             // their weights, summing to 1 (times t)
  double c11_ = 0.0, c12_ = 0.0, g_ = 0.0, kg_ = 0.0;  // plane stress, G, SHRF G
  double wave_speed_ = 0.0;                            // plate wave speed
  double volumetric_ = 0.0;                            // (1 - 2 nu) / (1 - nu): volume rate / in-plane trace
  // Per element: initial area, I_node / m_node of lump_mass, the viscous
  // hourglass coefficient (QM rho c t sqrt(A0) / 4).
  std::vector<double> area0_, rot_ratio_, hg_visc_;
  // The changing state of element k, one flat array in element order with a
  // fixed stride (one stream through memory for the kernel): in-plane stress
  // xx, yy, xy of each point (3 nip), transverse shear stress xz, yz (2),
  // hourglass resultants of the stiffness form m_x, m_y, w, theta_x,
  // theta_y (5), mid-surface strain xx, yy, xy, yz, xz (5, tensor
  // components) and the normal of the previous step (3), all but the normal
  // in the corotational frame.
  size_t stride_ = 0;
  std::vector<double> state_;
  friend struct ShellBlockTestAccess;  // the tests read the point stresses
};

}  // namespace demfem::fem
