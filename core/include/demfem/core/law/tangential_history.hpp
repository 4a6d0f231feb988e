#pragma once
// Coulomb friction on a tangential spring with history (Cundall & Strack),
// in the form of LIGGGHTS's `tangential history`:
//   xi += vt dt, then xi projected onto the current tangent plane
//   Ft = -kt xi - gt vt;  if |kt xi| > mu |Fn|: xi *= mu |Fn| / |kt xi|,
//   Ft = -kt xi (sliding: no dashpot)
// The projection shortens the spring by a second-order amount when the
// contact rotates, as in LIGGGHTS; the rolling spring, which must keep its
// torque through rotation, uses rotate_into_plane instead.
#include <cmath>

#include "demfem/base/vec3.hpp"

namespace demfem::law {

// Keeps the spring in the plane normal to n without changing its length, so
// that a rigid rotation of the pair does not create or destroy spring force.
inline void rotate_into_plane(Vec3& spring, const Vec3& n) {
  const double before = norm2(spring);
  if (before == 0.0) return;
  spring -= dot(spring, n) * n;
  const double after = norm2(spring);
  if (after > 0.0) spring *= std::sqrt(before / after);
}

// The steps of the law, each a function of its own so that a batched kernel
// can run them one loop at a time (core/src/pair_batch.cpp) with the same
// arithmetic as tangential_force below.
// 1. The spring advanced by the slip and kept in the tangent plane.
inline void advance_spring(Vec3& xi, const Vec3& n, const Vec3& vt, double dt) {
  xi += dt * vt;
  xi -= dot(xi, n) * n;
}
// 2. Whether the spring's force (squared: spring2 = kt^2 |xi|^2) passes
// Coulomb's limit mu |Fn|, and the factor that brings it back (1: it sticks).
inline bool slides(double spring2, double limit) { return spring2 > limit * limit; }
inline double coulomb_scale(double spring2, double limit) {
  return slides(spring2, limit) ? limit / std::sqrt(spring2) : 1.0;
}
// 3. The force of the scaled spring; a sliding contact has no dashpot.
inline Vec3 spring_force(const Vec3& xi, const Vec3& vt, double kt, double gt, bool sliding) {
  return -kt * xi - (sliding ? 0.0 : gt) * vt;
}

// Returns the tangential force on sphere i; updates the spring `xi`.
inline Vec3 tangential_force(Vec3& xi, const Vec3& n, const Vec3& vt, double kt, double gt, double mu,
                             double fn, double dt) {
  advance_spring(xi, n, vt, dt);
  const double spring2 = kt * kt * norm2(xi);
  const double limit = mu * std::fabs(fn);
  xi *= coulomb_scale(spring2, limit);  // a stuck spring is scaled by exactly 1
  return spring_force(xi, vt, kt, gt, slides(spring2, limit));
}

}  // namespace demfem::law
