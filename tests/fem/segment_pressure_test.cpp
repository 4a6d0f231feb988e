// Checks fem/include/demfem/fem/segment_pressure.hpp: the follower load of a
// segment pressure against the area vector and the derivative of the volume
// a closed surface of warped quads encloses.
#include "demfem/fem/segment_pressure.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace demfem::fem {
namespace {

constexpr double kP = 2.0e5;

TEST(SegmentPressure, FlatQuadAndTriangleShareTheirAreaEqually) {
  // A 2 x 1 rectangle in z = 0 (normal +z): -p A / 4 at each node; a right
  // triangle of legs 2 and 1: -p A / 3 at each node (1e-15 relative).
  Vec3 f[4];
  add_segment_pressure({0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, false, kP, f);
  for (const Vec3& fa : f) {
    EXPECT_NEAR(fa.z, -kP * 2.0 / 4.0, 1e-15 * kP);
    EXPECT_EQ(fa.x, 0.0);
    EXPECT_EQ(fa.y, 0.0);
  }
  Vec3 t[4];
  add_segment_pressure({0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 1, 0}, true, kP, t);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(t[a].z, -kP * 1.0 / 3.0, 1e-15 * kP);
  EXPECT_EQ(norm2(t[3]), 0.0);
}

TEST(SegmentPressure, WarpedQuadTotalIsItsAreaVector) {
  // The area vector of a bilinear quad is half the diagonals' cross product,
  // warped or not: the forces sum to -p times it (1e-14 relative).
  const Vec3 x1{0, 0, 0.3}, x2{1.2, 0.1, -0.2}, x3{1.0, 1.1, 0.4}, x4{-0.1, 0.9, -0.3};
  Vec3 f[4];
  add_segment_pressure(x1, x2, x3, x4, false, kP, f);
  const Vec3 area = 0.5 * cross(x3 - x1, x4 - x2);
  const Vec3 sum = f[0] + f[1] + f[2] + f[3];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k], -kP * area[k], 1e-14 * kP * norm(area)) << k;
  // Warped, the corners' shares differ (what the quarter rule misses).
  EXPECT_GT(norm(f[0] - 0.25 * sum), 1e-3 * norm(sum));
}

// The volume a closed surface of bilinear quads encloses: (1/3) sum of the
// integrals of x . (x_r x x_s) dr ds, by 3 x 3 Gauss points (exact: a
// polynomial of degree 3 in r and in s).
double bilinear_volume(const std::vector<Vec3>& x, const std::vector<std::array<int, 4>>& quads) {
  const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double ra[4] = {-1, 1, 1, -1}, sa[4] = {-1, -1, 1, 1};
  double v = 0.0;
  for (const auto& q : quads)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Vec3 p, xr, xs;
        for (int a = 0; a < 4; ++a) {
          const Vec3& xa = x[static_cast<size_t>(q[static_cast<size_t>(a)])];
          p += (0.25 * (1 + g[i] * ra[a]) * (1 + g[j] * sa[a])) * xa;
          xr += (0.25 * ra[a] * (1 + g[j] * sa[a])) * xa;
          xs += (0.25 * sa[a] * (1 + g[i] * ra[a])) * xa;
        }
        v += w[i] * w[j] * dot(p, cross(xr, xs)) / 3.0;
      }
  return v;
}

TEST(SegmentPressure, ClosedWarpedBoxLoadIsMinusPTimesTheVolumeGradient) {
  // A unit cube of six outward quads, its corners moved by up to 0.2 (every
  // face warped): the pressure's nodal forces equal -p dV/dx_a, V the
  // enclosed volume of the bilinear faces, by central differences (h = 1e-6):
  // within 1e-7 of the largest force. A conservative load: its work is p dV.
  std::vector<Vec3> x = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const double jiggle[8][3] = {{0.1, -0.05, 0.02}, {-0.08, 0.1, 0.15}, {0.2, 0.1, -0.1},  {-0.1, -0.15, 0.05},
                               {0.05, 0.12, -0.2}, {0.1, -0.1, 0.1},   {-0.2, 0.05, 0.1}, {0.03, 0.2, -0.05}};
  for (int i = 0; i < 8; ++i) x[static_cast<size_t>(i)] += Vec3{jiggle[i][0], jiggle[i][1], jiggle[i][2]};
  const std::vector<std::array<int, 4>> quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  ASSERT_GT(bilinear_volume(x, quads), 0.5);  // outward normals
  std::vector<Vec3> f(8);
  for (const auto& q : quads) {
    Vec3 fq[4];
    add_segment_pressure(x[static_cast<size_t>(q[0])], x[static_cast<size_t>(q[1])],
                         x[static_cast<size_t>(q[2])], x[static_cast<size_t>(q[3])], false, kP, fq);
    for (int a = 0; a < 4; ++a) f[static_cast<size_t>(q[static_cast<size_t>(a)])] += fq[a];
  }
  double largest = 0.0;
  for (const Vec3& fa : f) largest = std::max(largest, norm(fa));
  const double h = 1e-6;
  for (size_t i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) {
      std::vector<Vec3> xp = x, xm = x;
      xp[i][k] += h;
      xm[i][k] -= h;
      const double grad = (bilinear_volume(xp, quads) - bilinear_volume(xm, quads)) / (2.0 * h);
      EXPECT_NEAR(f[i][k], -kP * grad, 1e-7 * largest) << i << " " << k;
    }
}

}  // namespace
}  // namespace demfem::fem
