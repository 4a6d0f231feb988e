#include "demfem/core/particles.hpp"

#include "demfem/core/material.hpp"

namespace demfem {

void Particles::reserve(size_t n) {
  id.reserve(n);
  part.reserve(n);
  radius.reserve(n);
  inv_mass.reserve(n);
  inv_inertia.reserve(n);
  x.reserve(n);
  v.reserve(n);
  w.reserve(n);
  f.reserve(n);
  t.reserve(n);
}

void Particles::add(int64_t node_id, int32_t part_index, double r, double m, double inertia_,
                    const Vec3& position, const Vec3& velocity, const Vec3& angular) {
  const double in = inertia_ > 0.0 ? inertia_ : sphere_inertia(m, r);
  id.push_back(node_id);
  part.push_back(part_index);
  radius.push_back(r);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / in);
  x.push_back(position);
  v.push_back(velocity);
  w.push_back(angular);
  f.emplace_back();
  t.emplace_back();
}

namespace {
// new[k] = old[order[k]], in place by following the cycles of the
// permutation, so that re-sorting a million spheres needs no second copy of
// any array (only `moved`, one bit per sphere).
template <class T>
void permute_one(std::vector<T>& a, const std::vector<uint32_t>& order, std::vector<bool>& moved) {
  moved.assign(order.size(), false);
  for (size_t start = 0; start < order.size(); ++start) {
    if (moved[start] || order[start] == start) continue;
    T first = a[start];
    size_t k = start;
    while (true) {
      moved[k] = true;
      const size_t from = order[k];
      if (from == start) {
        a[k] = first;
        break;
      }
      a[k] = a[from];
      k = from;
    }
  }
}
template <class T>
void compact_one(std::vector<T>& a, const std::vector<uint8_t>& keep) {
  size_t m = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[m++] = a[i];
  a.resize(m);
}
}  // namespace

void Particles::permute(const std::vector<uint32_t>& order) {
  std::vector<bool> moved;
  permute_one(id, order, moved);
  permute_one(part, order, moved);
  permute_one(radius, order, moved);
  permute_one(inv_mass, order, moved);
  permute_one(inv_inertia, order, moved);
  permute_one(x, order, moved);
  permute_one(v, order, moved);
  permute_one(w, order, moved);
  permute_one(f, order, moved);
  permute_one(t, order, moved);
}

void Particles::compact(const std::vector<uint8_t>& keep) {
  compact_one(id, keep);
  compact_one(part, keep);
  compact_one(radius, keep);
  compact_one(inv_mass, keep);
  compact_one(inv_inertia, keep);
  compact_one(x, keep);
  compact_one(v, keep);
  compact_one(w, keep);
  compact_one(f, keep);
  compact_one(t, keep);
}

}  // namespace demfem
