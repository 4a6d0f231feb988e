#pragma once
// A rigid part (*MAT_RIGID) as one 6-DOF body: its nodes follow the body.
// Rotation is integrated by the splitting of Dullweber, Leimkuhler and
// McLachlan (1997): the free rotor's flow split into exact rotations about
// the principal axes, so a free body keeps its angular momentum to round-off
// and its kinetic energy without drift (gyroscopic terms included).
#include <array>
#include <cstddef>
#include <string>

#include "demfem/base/vec3.hpp"
#include "demfem/fem/element_block.hpp"

namespace demfem::fem {

// A symmetric 3x3 tensor (an inertia), rows.
using Mat3 = std::array<Vec3, 3>;

struct MassProperties {
  double mass = 0.0;
  Vec3 centre;     // centre of mass
  Mat3 inertia{};  // about the centre, global axes
};

// Mass properties of the shells of a block, density rho and the elements'
// thickness, from the exact second moments of each flat triangle (a quad is
// split along its diagonal 1-3), the through-thickness term m t^2/12 about
// the triangle's in-plane axes included. Throws demfem::Error on a zero
// total mass.
MassProperties shell_mass_properties(const ElementBlock& elements, double density, const Vec3* x0);

class RigidBody {
 public:
  // Principal axes of the inertia (its eigenvectors) become the body frame.
  // Throws demfem::Error when the mass is not positive or the inertia is not
  // positive definite (smallest moment <= 1e-12 of the largest). Starts at
  // rest at mp.centre, rotation() = identity.
  explicit RigidBody(const MassProperties& mp);

  // One leapfrog step, as the nodes take it: v += kick F / M, L += kick T
  // (angular momentum, global axes), then x += dt v and the rotation over dt.
  // `fixed_translation` and `fixed_rotation` are axis masks (bits 0..2 =
  // global x, y, z; from CON1/CON2 or prescribed motion): those components
  // of v and of the angular velocity are held, the kick does not change
  // them: at zero for a constraint (the caller zeroes them once, with
  // set_*_components), at the value set_*_components gave for prescribed
  // motion. A held rotation acts as a torque along the flagged axes, so the
  // free components of L are kept and the free components of the angular
  // velocity w solve I_ff w_f = L_f - I_fh w_h; L's flagged components then
  // follow from I w. A partly held rotation is drifted by an explicit
  // midpoint step (exact for a hinge, one free axis and the others held at
  // zero, and with all three held). Allocates nothing and never throws.
  void kick_drift(const Vec3& force, const Vec3& moment, double kick, double dt,
                  unsigned fixed_translation = 0, unsigned fixed_rotation = 0);

  // Prescribed motion sets the velocity or angular velocity directly (the
  // components flagged in `axes`, global; the others of the current ones are
  // kept, and L = I w); the next kick_drift uses them.
  void set_velocity_components(const Vec3& v, unsigned axes);
  void set_angular_velocity_components(const Vec3& w, unsigned axes);

  // Where a point fixed in the body is, and how fast it moves: `offset` is
  // the point's position relative to the centre in the reference orientation.
  Vec3 point(const Vec3& offset) const;
  Vec3 point_velocity(const Vec3& offset) const;

  double mass() const { return mass_; }
  double smallest_moment() const { return principal_.x; }  // I1 of the principal moments
  const Vec3& centre() const { return x_; }
  const Vec3& velocity() const { return v_; }
  Vec3 angular_velocity() const;                       // global axes
  const Vec3& angular_momentum() const { return l_; }  // global axes, about the centre
  double kinetic_energy() const;                       // translation + rotation
  const Mat3& rotation() const { return q_; }          // reference orientation -> now (rows)

  // The body's run state (base/state_archive.hpp); its mass and principal
  // moments are the model's, its rotation since the reference follows from
  // the axes now (restored()).
  template <class A>
  void archive(A& a) {
    a("x", x_);
    a("v", v_);
    a("angular_momentum", l_);
    a("w", w_);
    for (int k = 0; k < 3; ++k) a(("axes_now/" + std::to_string(k)).c_str(), r_[static_cast<size_t>(k)]);
  }
  void restored() { update_rotation_matrix(); }

 private:
  // The angular velocity for the body axes `r` (rows) with the components
  // flagged in `held` (global) equal to those of `w_held` and the free ones
  // from the free components of L (what a constraint torque along the held
  // axes leaves). held == 0: I^-1 L.
  Vec3 constrained_omega(const Mat3& r, unsigned held, const Vec3& w_held) const;
  void update_rotation_matrix();

  double mass_ = 0.0;
  Vec3 principal_;  // principal moments I1 <= I2 <= I3
  Mat3 axes_{};     // rows: the principal axes in the reference orientation (right-handed)
  Vec3 x_, v_, l_;
  Vec3 w_;    // angular velocity (global), kept with l_ and r_: held components stay exact
  Mat3 r_{};  // rows: the principal axes now (global axes); q_ = sum_k r_k axes_k^T
  Mat3 q_{};  // rotation since the reference orientation
};

}  // namespace demfem::fem
