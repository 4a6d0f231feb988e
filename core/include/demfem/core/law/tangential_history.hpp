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

// Returns the tangential force on sphere i; updates the spring `xi`.
inline Vec3 tangential_force(Vec3& xi, const Vec3& n, const Vec3& vt, double kt, double gt, double mu,
                             double fn, double dt) {
  xi += dt * vt;
  xi -= dot(xi, n) * n;
  const double spring2 = kt * kt * norm2(xi);
  const double limit = mu * std::fabs(fn);
  // One path for sliding and sticking (a stuck spring is scaled by exactly
  // 1; a sliding one loses its dashpot), with fewer branches to guess in a
  // flowing packing, where the two alternate from contact to contact.
  const bool slide = spring2 > limit * limit;
  const double ratio = slide ? limit / std::sqrt(spring2) : 1.0;
  xi *= ratio;
  return -kt * xi - (slide ? 0.0 : gt) * vt;
}

}  // namespace demfem::law
