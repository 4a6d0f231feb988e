#include "demfem/core/spatial_sort.hpp"

#include <algorithm>
#include <cmath>

namespace demfem {

std::vector<uint32_t> spatial_sort_order(const Particles& p, const Domain& domain, double cell) {
  const size_t n = p.size();
  std::vector<uint32_t> order(n);
  if (n == 0) return order;
  Vec3 lo = p.x[0], hi = p.x[0];
  for (const Vec3& x : p.x)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], x[k]);
      hi[k] = std::max(hi[k], x[k]);
    }
  for (int k = 0; k < 3; ++k)
    if (domain.periodic[k]) {
      lo[k] = domain.lo[k];
      hi[k] = domain.hi[k];
    }
  // Cell counts in doubles (a stray sphere may make the span huge), then
  // coarsened to at most about 8 cells per sphere (the neighbour search's
  // dense limit: a hopper's spheres keep cells of their own size).
  double h = cell > 0.0 ? cell : 1.0;
  double dims[3];
  auto size_grid = [&] {
    for (int k = 0; k < 3; ++k) dims[k] = 1.0 + std::floor((hi[k] - lo[k]) / h);
  };
  size_grid();
  const double max_cells = 8.0 * static_cast<double>(n) + 65536.0;
  while (dims[0] * dims[1] * dims[2] > max_cells) {
    h *= std::max(1.01, std::cbrt(dims[0] * dims[1] * dims[2] / max_cells));
    size_grid();
  }
  const size_t nx = static_cast<size_t>(dims[0]), ny = static_cast<size_t>(dims[1]),
               nz = static_cast<size_t>(dims[2]);
  auto coord = [&](double x, int k, size_t m) {
    const double c = std::floor((x - lo[k]) / h);
    return static_cast<size_t>(std::clamp(c, 0.0, static_cast<double>(m - 1)));
  };
  std::vector<uint32_t> key(n), start(nx * ny * nz + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& x = p.x[i];
    key[i] = static_cast<uint32_t>((coord(x.z, 2, nz) * ny + coord(x.y, 1, ny)) * nx + coord(x.x, 0, nx));
    ++start[key[i] + 1];
  }
  for (size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  for (size_t i = 0; i < n; ++i) order[start[key[i]]++] = static_cast<uint32_t>(i);
  return order;
}

}  // namespace demfem
