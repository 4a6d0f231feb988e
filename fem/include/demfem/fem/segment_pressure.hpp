#pragma once
// The nodal forces of a pressure on a segment (*LOAD_SEGMENT,
// *LOAD_SEGMENT_SET): a follower load, node a taking -p times the integral
// of its shape function times the current area vector, -p int N_a n dA. That
// is -p times the derivative of the volume the surface encloses by x_a, so
// the load is conservative (its work is the p dV the volume sees) however
// the segment warps or folds. A triangle's: a third of -p times its area
// vector at each node. A quad's (bilinear: n dA = x_r x x_s dr ds, a
// polynomial the 2 x 2 Gauss points integrate exactly): a quarter of the
// diagonals' area vector each only while it stays a parallelogram. Taking
// that quarter on a warped or folded quad (a membrane wrinkled into the
// pores between grains) is work from nowhere: the triaxial's membrane
// inflated.
#include "demfem/base/vec3.hpp"

namespace demfem::fem {

// Nodes x1..x4 in the segment's order (a triangle: x3 == x4 and `triangle`);
// adds the forces to f[0..3] (f[3] untouched for a triangle).
inline void add_segment_pressure(const Vec3& x1, const Vec3& x2, const Vec3& x3, const Vec3& x4,
                                 bool triangle, double p, Vec3 f[4]) {
  if (triangle) {
    const Vec3 share = (-p / 6.0) * cross(x2 - x1, x3 - x1);
    for (int a = 0; a < 3; ++a) f[a] += share;
    return;
  }
  // x(r, s) = sum N_a x_a, N_a = (1 + r r_a)(1 + s s_a) / 4 with corners
  // (-1,-1), (1,-1), (1,1), (-1,1): x_r = (a + s b) / 4, x_s = (c + r b) / 4.
  const Vec3 a = x2 + x3 - x1 - x4, c = x3 + x4 - x1 - x2, b = x1 - x2 + x3 - x4;
  constexpr double g = 0.57735026918962576451;  // 1 / sqrt(3)
  constexpr double rs[4][2] = {{-g, -g}, {g, -g}, {g, g}, {-g, g}};
  for (const auto& q : rs) {
    // -p x_r x x_s at the point (Gauss weight 1), to each node by N_a there.
    const Vec3 load = (-p / 16.0) * cross(a + q[1] * b, c + q[0] * b);
    f[0] += (0.25 * (1.0 - q[0]) * (1.0 - q[1])) * load;
    f[1] += (0.25 * (1.0 + q[0]) * (1.0 - q[1])) * load;
    f[2] += (0.25 * (1.0 + q[0]) * (1.0 + q[1])) * load;
    f[3] += (0.25 * (1.0 - q[0]) * (1.0 + q[1])) * load;
  }
}

}  // namespace demfem::fem
