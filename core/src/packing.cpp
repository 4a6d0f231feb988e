#include "demfem/core/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/core/injector.hpp"
#include "demfem/core/material.hpp"

namespace demfem {

FieldCheck SphereGeneration::check() const {
  if (!(count > 0 && count <= 2147483647)) return FieldError{"N", "must lie in [1, 2147483647]"};
  if (FieldCheck e = rule::positive("RMIN", r_min)) return e;
  if (!(r_max >= r_min) || !std::isfinite(r_max)) return FieldError{"RMAX", "must not be below RMIN"};
  if (FieldCheck e = region.check()) return e;
  const bool fits = region.shape == MeasureRegion::Shape::Box
                        ? std::abs(region.b.x - region.a.x) > 2 * r_max &&
                              std::abs(region.b.y - region.a.y) > 2 * r_max &&
                              std::abs(region.b.z - region.a.z) > 2 * r_max
                        : region.radius > r_max && norm(region.b - region.a) > 2 * r_max;
  if (!fits)
    return FieldError{"RMAX", "must leave a sphere room inside the region (its diameter below each side)"};
  return std::nullopt;
}

namespace {

// A uniform grid of cells 2 r_max wide over a box, holding sphere indices.
class PlacementGrid {
 public:
  PlacementGrid(const Vec3& lo, const Vec3& hi, double cell) : lo_(lo) {
    // At most about 2^24 cells: wider cells for a large box of small spheres.
    double c = cell;
    while (true) {
      for (int k = 0; k < 3; ++k) n_[k] = std::max<int64_t>(1, static_cast<int64_t>((hi[k] - lo[k]) / c));
      if (n_[0] * n_[1] * n_[2] <= (int64_t{1} << 24)) break;
      c *= 2.0;
    }
    for (int k = 0; k < 3; ++k) inv_[k] = static_cast<double>(n_[k]) / std::max(hi[k] - lo[k], 1e-300);
    cells_.resize(static_cast<size_t>(n_[0] * n_[1] * n_[2]));
  }
  int64_t index(int k, double x) const {
    return std::clamp<int64_t>(static_cast<int64_t>(std::floor((x - lo_[k]) * inv_[k])), 0, n_[k] - 1);
  }
  void add(const Vec3& x, uint32_t i) {
    cells_[flat(index(0, x.x), index(1, x.y), index(2, x.z))].push_back(i);
  }
  // Calls f(i) for the spheres in the cells a sphere at x of reach r may touch.
  template <class F>
  bool any_near(const Vec3& x, double r, F&& f) const {
    int64_t a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = index(k, x[k] - r);
      b[k] = index(k, x[k] + r);
    }
    for (int64_t i = a[0]; i <= b[0]; ++i)
      for (int64_t j = a[1]; j <= b[1]; ++j)
        for (int64_t k = a[2]; k <= b[2]; ++k)
          for (uint32_t s : cells_[flat(i, j, k)])
            if (f(s)) return true;
    return false;
  }

 private:
  size_t flat(int64_t i, int64_t j, int64_t k) const {
    return static_cast<size_t>((k * n_[1] + j) * n_[0] + i);
  }
  Vec3 lo_;
  int64_t n_[3] = {1, 1, 1};
  double inv_[3] = {1, 1, 1};
  std::vector<std::vector<uint32_t>> cells_;
};

// Two unit vectors normal to the unit vector e and to each other.
void frame(const Vec3& e, Vec3& u, Vec3& v) {
  const Vec3 t = std::abs(e.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = cross(e, t);
  u = (1.0 / norm(u)) * u;
  v = cross(e, u);
}

}  // namespace

void generate_spheres(const SphereGeneration& g, double density, Particles& p) {
  if (FieldCheck e = g.check()) throw Error(Status::InvalidInput, "field " + e->field + " " + e->rule);
  const MeasureRegion& reg = g.region;
  const bool box = reg.shape == MeasureRegion::Shape::Box;
  // The region's bounding box, for the grid.
  Vec3 lo, hi;
  Vec3 axis, u, v;
  double length = 0.0;
  if (box) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(reg.a[k], reg.b[k]);
      hi[k] = std::max(reg.a[k], reg.b[k]);
    }
  } else {
    length = norm(reg.b - reg.a);
    axis = (1.0 / length) * (reg.b - reg.a);
    frame(axis, u, v);
    for (int k = 0; k < 3; ++k) {
      const double ext = reg.radius * std::sqrt(std::max(0.0, 1.0 - axis[k] * axis[k]));
      lo[k] = std::min(reg.a[k], reg.b[k]) - ext;
      hi[k] = std::max(reg.a[k], reg.b[k]) + ext;
    }
  }
  PlacementGrid grid(lo, hi, 2.0 * g.r_max);
  // Spheres already in the model that reach into the box.
  double r_big = g.r_max;
  const size_t before = p.size();
  for (size_t i = 0; i < before; ++i) {
    bool near = true;
    for (int k = 0; k < 3; ++k)
      near = near && p.x[i][k] + p.radius[i] >= lo[k] && p.x[i][k] - p.radius[i] <= hi[k];
    if (!near) continue;
    grid.add(p.x[i], static_cast<uint32_t>(i));
    r_big = std::max(r_big, p.radius[i]);
  }
  RandomStream rng(g.seed);
  auto draw_centre = [&](double r) {
    if (box) {
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = lo[k] + r + (hi[k] - lo[k] - 2 * r) * rng.uniform();
      return x;
    }
    const double s = r + (length - 2 * r) * rng.uniform();
    const double rho = reg.radius - r;
    double a, b;
    do {  // uniform in the disc by rejection
      a = 2.0 * rng.uniform() - 1.0;
      b = 2.0 * rng.uniform() - 1.0;
    } while (a * a + b * b > 1.0);
    return reg.a + s * axis + (rho * a) * u + (rho * b) * v;
  };
  int64_t placed = 0, drawn = 0;
  double volume = 0.0;
  p.reserve(before + static_cast<size_t>(g.count));
  while (placed < g.count) {
    const double r = g.r_min + (g.r_max - g.r_min) * rng.uniform();
    bool fits = false;
    Vec3 x;
    for (int64_t t = 0; !fits && t < kPlacementTries; ++t) {
      ++drawn;
      x = draw_centre(r);
      fits = !grid.any_near(x, r + r_big, [&](uint32_t s) {
        const double d = r + p.radius[s];
        return norm2(x - p.x[s]) < d * d;
      });
    }
    if (!fits) break;
    const double m = sphere_mass(r, density);
    p.add(g.first_id + placed, g.part, r, m, 0.0, x);
    grid.add(x, static_cast<uint32_t>(p.size() - 1));
    volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    ++placed;
  }
  if (placed < g.count) {
    std::ostringstream os;
    os.precision(4);
    os << "only " << placed << " of the N = " << g.count << " spheres fitted in region " << reg.id
       << " (solid fraction " << volume / reg.volume() << " after " << drawn
       << " draws; random placement jams near 0.38): generate fewer or smaller spheres, or a larger "
          "region, and grow them with *DEMFEM_RADIUS_EXPANSION";
    throw Error(Status::InvalidInput, os.str());
  }
}

}  // namespace demfem
