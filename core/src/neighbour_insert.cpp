// Spheres appended to a built list (a source's new layer) join it without a
// rebuild: only the pairs that involve a new sphere are searched, in a grid
// of the new spheres alone, and the rows of the list are spread out in place
// to take them. A source that injects every few steps would otherwise
// rebuild the whole list (a search of every sphere, a sort of the history)
// at each of its events.
//
// Why it is exact: a pair of two old spheres is listed or not as at the
// build, and each old sphere stays within its half skin h_j of where it was
// then (x_built: past it, the step rebuilds instead). A new sphere, its own
// half skin h_a counted from where it is now (its x_built), is listed with
// every old sphere whose build position is within r_a + r_j + h_a + h_j
// (+ extra) of it, and with every new one as near: the rule of a build, on
// the positions the list's bounds are counted from (not the old spheres'
// present ones: one may still travel back through its build position and
// as far again).
#include <algorithm>
#include <cmath>

#include "demfem/core/neighbour_list.hpp"

namespace demfem {
namespace {

// The rows of one pair array spread from `from` to `to` ([rows + 1] offsets
// each, to >= from row by row), the slots that open filled with `fill`;
// rows at and past `old_rows` are all new. In place, from the back: a row
// moves right over memory its predecessors no longer need.
template <class T>
void spread_rows(std::vector<T>& a, const std::vector<uint32_t>& from, const std::vector<uint32_t>& to,
                 size_t old_rows, const T& fill) {
  const size_t rows = to.size() - 1;
  a.resize(to[rows]);
  for (size_t i = rows; i-- > 0;) {
    const uint32_t len = i < old_rows ? from[i + 1] - from[i] : 0;
    if (len > 0 && to[i] != from[i])
      std::copy_backward(a.begin() + from[i], a.begin() + from[i] + len, a.begin() + to[i] + len);
    std::fill(a.begin() + to[i] + len, a.begin() + to[i + 1], fill);
  }
}

}  // namespace

bool NeighbourList::insert(const Particles& p, const Domain& domain, size_t old_n) {
  const size_t n = p.size();
  if (old_n >= n) return true;
  if (row_start.size() != old_n + 1 || half_skin.size() != old_n || x_built.size() != old_n) return false;
  // A periodic axis: the images of the new spheres' grid are left to a build.
  for (int k = 0; k < 3; ++k)
    if (domain.periodic[k]) return false;
  const double h0 = 0.5 * skin;
  double rmax = 0.0, hmax = h0;
  for (size_t i = 0; i < n; ++i) rmax = std::max(rmax, p.radius[i]);
  for (size_t i = 0; i < old_n; ++i) hmax = std::max(hmax, half_skin[i]);
  // The largest reach of any pair: the grid's cell, so that a new sphere's
  // partners are in the 27 cells around it.
  const double cell = 2.0 * rmax + 2.0 * hmax + extra_range;
  if (!(cell > 0.0)) return false;
  Vec3 lo = p.x[old_n], hi = p.x[old_n];
  for (size_t a = old_n; a < n; ++a)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p.x[a][k]);
      hi[k] = std::max(hi[k], p.x[a][k]);
    }
  double cells = 1.0;
  int dims[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] -= cell;
    hi[k] += cell;
    const double d = 1.0 + std::floor((hi[k] - lo[k]) / cell);
    cells *= d;
    dims[k] = static_cast<int>(std::min(d, 1e9));
  }
  // New spheres spread far apart (more cells than a build would take): a build.
  if (!(cells <= 8.0 * static_cast<double>(n - old_n) + 65536.0)) return false;
  auto coord = [&](double x, int k) {
    return static_cast<int>(
        std::clamp(std::floor((x - lo[k]) / cell), 0.0, static_cast<double>(dims[k] - 1)));
  };
  auto index = [&](int cx, int cy, int cz) { return (size_t(cz) * dims[1] + cy) * dims[0] + cx; };
  // The buffers kept between insertions (a source inserts every few steps).
  InsertBuffers& buf = insert_buffers_;
  std::vector<uint32_t>&start = buf.start, &items = buf.items, &cell_of = buf.cell_of;
  // The new spheres by cell (counting sort, index order within a cell).
  start.assign(static_cast<size_t>(cells) + 1, 0);
  items.resize(n - old_n);
  cell_of.resize(n - old_n);
  for (size_t a = old_n; a < n; ++a) {
    const Vec3& x = p.x[a];
    cell_of[a - old_n] = static_cast<uint32_t>(index(coord(x.x, 0), coord(x.y, 1), coord(x.z, 2)));
    ++start[cell_of[a - old_n] + 1];
  }
  for (size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  {
    std::vector<uint32_t>& next = buf.next;
    next.assign(start.begin(), start.end() - 1);
    for (size_t a = old_n; a < n; ++a) items[next[cell_of[a - old_n]]++] = static_cast<uint32_t>(a);
  }
  // Every sphere near them against the new spheres of its 27 cells: each
  // pair with an old sphere once, each pair of new spheres from its lower
  // index. (owner, partner) in the order found.
  using Added = InsertBuffers::Added;
  std::vector<Added>& added = buf.added;
  added.clear();
  for (size_t j = 0; j < n; ++j) {
    const Vec3 xj = j < old_n ? x_built[j] : p.x[j];
    if (xj.x < lo.x || xj.x > hi.x || xj.y < lo.y || xj.y > hi.y || xj.z < lo.z || xj.z > hi.z) continue;
    const double rj = p.radius[j], hj = j < old_n ? half_skin[j] : h0;
    const int64_t idj = p.id[j];
    const int cx = coord(xj.x, 0), cy = coord(xj.y, 1), cz = coord(xj.z, 2);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, dims[2] - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, dims[1] - 1); ++y) {
        const size_t row = index(0, y, z);
        const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, dims[0] - 1);
        for (uint32_t q = start[row + x0]; q < start[row + x1 + 1]; ++q) {
          const uint32_t a = items[q];
          if (a <= j) continue;  // itself, or a pair of new spheres found from its lower index
          const Vec3 d = p.x[a] - xj;
          const double cut = rj + p.radius[a] + ((hj + h0) + extra_range);
          if (norm2(d) >= cut * cut) continue;
          const int64_t ida = p.id[a];
          if (excluded &&
              std::binary_search(excluded->begin(), excluded->end(),
                                 std::pair<int64_t, int64_t>(std::min(idj, ida), std::max(idj, ida))))
            continue;
          const bool j_owns = owns(rj, idj, p.radius[a], ida);
          added.push_back(j_owns ? Added{static_cast<uint32_t>(j), a} : Added{a, static_cast<uint32_t>(j)});
        }
      }
  }
  std::stable_sort(added.begin(), added.end(),
                   [](const Added& x, const Added& y) { return x.owner < y.owner; });
  // The rows spread: each owner's old pairs, then its new ones.
  std::vector<uint32_t>& to = buf.to;
  to.assign(n + 1, 0);
  {
    size_t q = 0, total = 0;
    for (size_t i = 0; i < n; ++i) {
      to[i] = static_cast<uint32_t>(total);
      total += i < old_n ? row_start[i + 1] - row_start[i] : 0;
      while (q < added.size() && added[q].owner == i) ++q, ++total;
    }
    to[n] = static_cast<uint32_t>(total);
  }
  const size_t old_pairs = partner.size();
  spread_rows(partner, row_start, to, old_n, uint32_t{0});
  spread_rows(image, row_start, to, old_n, kNoImage);
  spread_rows(touching, row_start, to, old_n, uint8_t{0});
  spread_rows(shear, row_start, to, old_n, Vec3{});
  if (vn_prev.size() == old_pairs) spread_rows(vn_prev, row_start, to, old_n, 0.0);
  if (roll.size() == old_pairs) spread_rows(roll, row_start, to, old_n, Vec3{});
  if (twist.size() == old_pairs) spread_rows(twist, row_start, to, old_n, 0.0);
  for (size_t q = 0, i = 0; q < added.size(); ++i) {
    // the new pairs of row i sit at its end
    uint32_t slot = to[i + 1];
    size_t e = q;
    while (e < added.size() && added[e].owner == i) ++e;
    slot -= static_cast<uint32_t>(e - q);
    for (; q < e; ++q) partner[slot++] = added[q].partner;
  }
  row_start.swap(to);
  half_skin.resize(n, h0);
  x_built.insert(x_built.end(), p.x.begin() + static_cast<std::ptrdiff_t>(old_n), p.x.end());
  ++insertions;
  return true;
}

}  // namespace demfem
