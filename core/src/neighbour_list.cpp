#include "demfem/core/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "demfem/base/status.hpp"

namespace demfem {
namespace {

constexpr uint32_t kInvalid = std::numeric_limits<uint32_t>::max();
constexpr int kMaxClasses = 8;
constexpr double kDenseCellsPerSphere = 8.0;
// Per-sphere skins (adaptive_skin): on when the fastest sphere outruns the
// 90th percentile by this much; a half skin grows to at most this many h0.
constexpr double kAdaptiveSkinRatio = 2.0;
constexpr double kMaxSkinGrowth = 4.0;

// One grid of the cell list: spheres of one size class binned by cell, the
// cell the class's interaction range. Dense (every cell of the spheres'
// bounding box stored) when the box holds at most a few cells per sphere;
// else sparse: only the occupied cells, found by their key through a hash
// table, so that the memory and the time of a build grow with the spheres
// and not with the space they spread over (spheres that left a hopper and
// fall on forever). Both give the same cells, scanned in the same order.
struct Grid {
  Vec3 origin;
  Vec3 cell;  // cell edge per axis
  int dims[3] = {1, 1, 1};
  bool sparse = false;
  std::vector<uint32_t> cell_start;  // [cells + 1] dense: every cell; sparse: the occupied ones
  std::vector<uint32_t> items;       // [members] sphere indices, by cell
  // copies of what the search reads, in cell order, so that scanning a
  // cell reads contiguous memory
  struct Packed {
    double x, y, z, r, h;  // h: the sphere's half skin
  };
  std::vector<Packed> packed;  // [members]
  std::vector<int64_t> ids;    // [members]
  // Sparse: [occupied] cell coordinates, ascending (z, then y, then x: the
  // dense order), and an open-addressing table [power of 2] of indices into
  // them (kEmpty: a free slot). Coordinates are 64-bit: no two cells share
  // one before 2^53 cells along an axis.
  struct Key {
    int64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    bool operator<(const Key& o) const { return z != o.z ? z < o.z : y != o.y ? y < o.y : x < o.x; }
  };
  std::vector<Key> keys;
  std::vector<uint32_t> slots;

  static constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();
  static constexpr double kMaxSparse = 9007199254740992.0;  // 2^53

  int coord(double x, int k) const {
    // clamped as a double: the cast of a huge value to int is undefined
    const double c = std::floor((x - origin[k]) / cell[k]);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(dims[k] - 1)));
  }
  size_t cells() const { return size_t(dims[0]) * dims[1] * dims[2]; }
  size_t index(int cx, int cy, int cz) const { return (size_t(cz) * dims[1] + cy) * dims[0] + cx; }
  Key key(const Vec3& x) const {
    Key k{0, 0, 0};
    int64_t* c[3] = {&k.x, &k.y, &k.z};
    for (int a = 0; a < 3; ++a)
      *c[a] = static_cast<int64_t>(
          std::clamp(std::floor((x[a] - origin[a]) / cell[a]), 0.0, static_cast<double>(dims_sparse[a] - 1)));
    return k;
  }
  static size_t hash(const Key& k) {
    const uint64_t h = (static_cast<uint64_t>(k.x) * 0x9E3779B97F4A7C15ull) ^
                       (static_cast<uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full) ^
                       (static_cast<uint64_t>(k.z) * 0x165667B19E3779F9ull);
    return static_cast<size_t>(h ^ (h >> 29));
  }
  // The members of cell k: [first, last) (empty when not occupied).
  void range(const Key& k, uint32_t& first, uint32_t& last) const {
    const size_t mask = slots.size() - 1;
    for (size_t h = hash(k) & mask;; h = (h + 1) & mask) {
      const uint32_t c = slots[h];
      if (c == kEmpty) break;
      if (keys[c] == k) {
        first = cell_start[c];
        last = cell_start[c + 1];
        return;
      }
    }
    first = last = 0;
  }
  // The cells along each axis of a sparse grid (a periodic axis wraps there).
  int64_t dims_sparse[3] = {1, 1, 1};
};

int size_class(double r, double rmin, int nclass) {
  if (nclass == 1) return 0;
  const int c = static_cast<int>(std::floor(std::log2(r / rmin)));
  return std::clamp(c, 0, nclass - 1);
}

// The spheres' size classes (radius doubling per class) and bounding box.
struct Classes {
  double rmin = 0.0, rmax = 0.0;
  Vec3 lo, hi;
  int count = 0;                     // classes
  std::vector<uint8_t> of;           // [n] class of each sphere
  double rmax_of[kMaxClasses] = {};  // the largest radius in each class
  size_t members[kMaxClasses] = {};  // spheres in each class
};

void classify(const Particles& p, Classes& c) {
  const size_t n = p.size();
  c.rmin = c.rmax = p.radius[0];
  c.lo = c.hi = p.x[0];
  for (size_t i = 0; i < n; ++i) {
    c.rmin = std::min(c.rmin, p.radius[i]);
    c.rmax = std::max(c.rmax, p.radius[i]);
    for (int k = 0; k < 3; ++k) {
      c.lo[k] = std::min(c.lo[k], p.x[i][k]);
      c.hi[k] = std::max(c.hi[k], p.x[i][k]);
    }
  }
  c.count = std::min(kMaxClasses, 1 + static_cast<int>(std::floor(std::log2(c.rmax / c.rmin))));
  c.of.resize(n);
  for (int k = 0; k < kMaxClasses; ++k) {
    c.rmax_of[k] = 0.0;
    c.members[k] = 0;
  }
  for (size_t i = 0; i < n; ++i) {
    const int k = size_class(p.radius[i], c.rmin, c.count);
    c.of[i] = static_cast<uint8_t>(k);
    c.rmax_of[k] = std::max(c.rmax_of[k], p.radius[i]);
    ++c.members[k];
  }
}

// The grid of one class: the cell the largest interaction range `h` in it;
// dense when that makes at most kDenseCellsPerSphere cells per sphere
// (counted in doubles: the spans may be huge), else sparse; a periodic axis
// keeps at least three cells. An empty dense cell costs a few nanoseconds
// of a build, a sparse one's 27 hashed look-ups per sphere some hundreds:
// a hopper's spheres, whose box also spans the stream under the outlet,
// stay dense; a cloud spread far apart goes sparse.
void size_grid(Grid& g, const Domain& domain, const Vec3& lo, const Vec3& hi, double h, size_t members) {
  double dims[3];
  for (int k = 0; k < 3; ++k) {
    if (domain.periodic[k]) {
      const double len = domain.length(k);
      dims[k] = std::max(1.0, std::floor(len / h));
      if (dims[k] < 3.0)
        throw Error(Status::TooSmallPeriodicBox,
                    "periodic length " + std::to_string(len) + " along " + "xyz"[k] +
                        " is less than 3 times the interaction range " + std::to_string(h));
      dims[k] = std::min(dims[k], Grid::kMaxSparse);
      g.origin[k] = domain.lo[k];
      g.cell[k] = len / dims[k];
    } else {
      g.origin[k] = lo[k];
      g.cell[k] = h;
      dims[k] = 1.0 + std::floor((hi[k] - lo[k]) / h);
    }
  }
  const double max_cells = kDenseCellsPerSphere * static_cast<double>(members) + 65536.0;
  g.sparse = dims[0] * dims[1] * dims[2] > max_cells;
  for (int k = 0; k < 3; ++k) {
    g.dims_sparse[k] = static_cast<int64_t>(std::min(dims[k], Grid::kMaxSparse));
    g.dims[k] = g.sparse ? 1 : static_cast<int>(dims[k]);
  }
  if (!g.sparse) g.cell_start.assign(g.cells() + 1, 0);
}

// Counting sort of each class into its dense grid, or a sort by cell key
// into its sparse one (sphere order kept within a cell either way), then
// the copies the search reads in cell order.
struct Bins {
  std::vector<uint32_t> cell_of;                                   // [n] dense cell of each sphere
  std::vector<std::pair<Grid::Key, uint32_t>> keyed[kMaxClasses];  // sparse: (cell, sphere)
};

void bin(Grid* grids, const Classes& c, const Particles& p, const std::vector<double>& half_skin,
         Bins& bins) {
  const size_t n = p.size();
  std::vector<uint32_t>& cell_of = bins.cell_of;
  cell_of.resize(n);
  std::vector<std::pair<Grid::Key, uint32_t>>* keyed = bins.keyed;
  for (int k = 0; k < c.count; ++k) {
    keyed[k].clear();
    if (grids[k].sparse) keyed[k].reserve(c.members[k]);
  }
  for (size_t i = 0; i < n; ++i) {
    Grid& g = grids[c.of[i]];
    if (g.sparse) {
      keyed[c.of[i]].push_back({g.key(p.x[i]), static_cast<uint32_t>(i)});
      continue;
    }
    const size_t ci = g.index(g.coord(p.x[i].x, 0), g.coord(p.x[i].y, 1), g.coord(p.x[i].z, 2));
    cell_of[i] = static_cast<uint32_t>(ci);
    ++g.cell_start[ci + 1];
  }
  for (int k = 0; k < c.count; ++k) {
    Grid& g = grids[k];
    if (c.members[k] == 0) continue;
    g.items.resize(c.members[k]);
    if (g.sparse) {
      std::vector<std::pair<Grid::Key, uint32_t>>& kv = keyed[k];
      std::sort(kv.begin(), kv.end(), [](const auto& a, const auto& b) {
        return a.first < b.first || (a.first == b.first && a.second < b.second);
      });  // by cell, then by sphere
      g.keys.clear();
      g.cell_start.clear();
      for (size_t q = 0; q < kv.size(); ++q) {
        g.items[q] = kv[q].second;
        if (q == 0 || !(kv[q].first == kv[q - 1].first)) {
          g.keys.push_back(kv[q].first);
          g.cell_start.push_back(static_cast<uint32_t>(q));
        }
      }
      g.cell_start.push_back(static_cast<uint32_t>(kv.size()));
      size_t size = 16;
      while (size < 2 * g.keys.size()) size *= 2;
      g.slots.assign(size, Grid::kEmpty);
      for (uint32_t q = 0; q < g.keys.size(); ++q) {
        size_t h = Grid::hash(g.keys[q]) & (size - 1);
        while (g.slots[h] != Grid::kEmpty) h = (h + 1) & (size - 1);
        g.slots[h] = q;
      }
      continue;
    }
    for (size_t q = 0; q < g.cells(); ++q) g.cell_start[q + 1] += g.cell_start[q];
  }
  // Each sphere into the next place of its cell, the cell's start serving
  // as its cursor (no copy of the starts: a dense grid has up to 8 cells a
  // sphere), then the starts moved back by one cell.
  for (size_t i = 0; i < n; ++i) {
    Grid& g = grids[c.of[i]];
    if (!g.sparse) g.items[g.cell_start[cell_of[i]]++] = static_cast<uint32_t>(i);
  }
  for (int k = 0; k < c.count; ++k) {
    Grid& g = grids[k];
    if (c.members[k] == 0 || g.sparse) continue;
    for (size_t q = g.cells(); q > 0; --q) g.cell_start[q] = g.cell_start[q - 1];
    g.cell_start[0] = 0;
  }
  for (int k = 0; k < c.count; ++k) {
    Grid& g = grids[k];
    g.packed.resize(g.items.size());
    g.ids.resize(g.items.size());
    for (size_t q = 0; q < g.items.size(); ++q) {
      const uint32_t j = g.items[q];
      g.packed[q] = {p.x[j].x, p.x[j].y, p.x[j].z, p.radius[j], half_skin[j]};
      g.ids[q] = p.id[j];
    }
  }
}

// The rows: for each sphere, the partners it owns within r_i + r_j + h_i + h_j
// (+ extra),
// from the 27 cells around it in the grids of its own and larger classes.
void search(const Particles& p, const std::vector<double>& half_skin, const Domain& domain, const Grid* grids,
            const Classes& c, double extra, const Vec3* shift,
            const std::vector<std::pair<int64_t, int64_t>>* excluded, std::vector<uint32_t>& row_start,
            std::vector<uint32_t>& partner, std::vector<uint8_t>& image, int64_t& tested) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i], hi = half_skin[i];
    const int64_t idi = p.id[i];
    for (int b = c.of[i]; b < c.count; ++b) {
      if (c.members[b] == 0) continue;
      const Grid& g = grids[b];
      // The cell of i, and the cells along each axis (64-bit: a sparse
      // grid's may number far beyond an int).
      int64_t c0[3], dim[3];
      if (g.sparse) {
        const Grid::Key k0 = g.key(xi);
        c0[0] = k0.x;
        c0[1] = k0.y;
        c0[2] = k0.z;
        for (int a = 0; a < 3; ++a) dim[a] = g.dims_sparse[a];
      } else {
        for (int a = 0; a < 3; ++a) {
          c0[a] = g.coord(xi[a], a);
          dim[a] = g.dims[a];
        }
      }
      for (int dz = -1; dz <= 1; ++dz) {
        int64_t cz = c0[2] + dz;
        int iz = 1;
        if (cz < 0 || cz >= dim[2]) {
          if (!domain.periodic[2]) continue;
          iz = cz < 0 ? 0 : 2;
          cz = (cz + dim[2]) % dim[2];
        }
        for (int dy = -1; dy <= 1; ++dy) {
          int64_t cy = c0[1] + dy;
          int iy = 1;
          if (cy < 0 || cy >= dim[1]) {
            if (!domain.periodic[1]) continue;
            iy = cy < 0 ? 0 : 2;
            cy = (cy + dim[1]) % dim[1];
          }
          // The cells along x: in a dense grid contiguous in the cell
          // order, scanned as one range (split only where x wraps around);
          // in a sparse one each looked up, in the same order.
          const size_t row_base = g.sparse ? 0 : g.index(0, static_cast<int>(cy), static_cast<int>(cz));
          auto scan_range = [&](uint32_t first, uint32_t end, int ix) {
            const uint8_t img = static_cast<uint8_t>(ix + 3 * iy + 9 * iz);
            // the query point moved by -shift instead of every candidate by +shift
            const Vec3 q = xi - shift[img];
            const Grid::Packed* __restrict packed = g.packed.data();
            const int64_t* __restrict ids = g.ids.data();
            tested += end - first;
            for (uint32_t k = first; k < end; ++k) {
              const Grid::Packed& cand = packed[k];
              if (!owns(ri, idi, cand.r, ids[k])) continue;  // false for i itself
              const double ex = cand.x - q.x, ey = cand.y - q.y, ez = cand.z - q.z;
              // r_i + r_j + h_i + h_j (+ a bridge's reach): listed while
              // neither has moved its own half skin
              const double cut = ri + cand.r + ((hi + cand.h) + extra);
              if (ex * ex + ey * ey + ez * ez < cut * cut) {
                if (excluded && std::binary_search(excluded->begin(), excluded->end(),
                                                   std::pair<int64_t, int64_t>(std::min(idi, ids[k]),
                                                                               std::max(idi, ids[k]))))
                  continue;
                partner.push_back(g.items[k]);
                image.push_back(img);
              }
            }
          };
          auto scan = [&](int64_t x0, int64_t x1, int ix) {
            if (!g.sparse) {
              scan_range(g.cell_start[row_base + static_cast<size_t>(x0)],
                         g.cell_start[row_base + static_cast<size_t>(x1) + 1], ix);
              return;
            }
            for (int64_t cx = x0; cx <= x1; ++cx) {
              uint32_t first = 0, last = 0;
              g.range({cx, cy, cz}, first, last);
              if (first < last) scan_range(first, last, ix);
            }
          };
          const int64_t nx = dim[0], cx = c0[0];
          const int64_t lo_x = std::max<int64_t>(cx - 1, 0), hi_x = std::min(cx + 1, nx - 1);
          scan(lo_x, hi_x, 1);
          if (domain.periodic[0]) {
            if (cx - 1 < 0) scan(nx - 1, nx - 1, 0);
            if (cx + 1 >= nx) scan(0, 0, 2);
          }
        }
      }
    }
    row_start[i + 1] = static_cast<uint32_t>(partner.size());
  }
}

}  // namespace

struct NeighbourList::Scratch {
  std::vector<double> speed;
  Classes classes;
  Grid grids[kMaxClasses];
  Bins bins;
  Live live, sorted;
  std::vector<uint32_t> new_of_old, order;
};

NeighbourList::ScratchPtr::ScratchPtr() noexcept = default;
NeighbourList::ScratchPtr::ScratchPtr(const ScratchPtr&) noexcept {}
NeighbourList::ScratchPtr& NeighbourList::ScratchPtr::operator=(const ScratchPtr&) noexcept { return *this; }
NeighbourList::ScratchPtr::ScratchPtr(ScratchPtr&&) noexcept = default;
NeighbourList::ScratchPtr& NeighbourList::ScratchPtr::operator=(ScratchPtr&&) noexcept = default;
NeighbourList::ScratchPtr::~ScratchPtr() = default;

void NeighbourList::Live::clear() {
  pair.clear();
  shear.clear();
  roll.clear();
  twist.clear();
  vn_prev.clear();
}

double NeighbourList::choose_half_skins(const Particles& p, std::vector<double>& speed) {
  const size_t n = p.size();
  const double h0 = 0.5 * skin;
  half_skin.assign(n, h0);
  uniform_skin = true;
  if (!adaptive_skin || n < 2 || !(h0 > 0.0)) return h0;
  // The reference speed: the 90th percentile. A sphere faster than it gets
  // a half skin as far as it goes at its speed in the time the reference
  // sphere takes to cross h0 (so it asks for a rebuild no sooner than the
  // bulk), up to kMaxSkinGrowth h0; the others keep h0.
  speed.resize(n);
  double fastest = 0.0;
  for (size_t i = 0; i < n; ++i) {
    speed[i] = norm(p.v[i]);
    fastest = std::max(fastest, speed[i]);
  }
  std::vector<double>& sorted = half_skin;  // h is filled below
  sorted.assign(speed.begin(), speed.end());
  const size_t q = n - 1 - n / 10;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(q), sorted.end());
  const double reference = sorted[q];
  half_skin.assign(n, h0);
  // Worth it only where a few spheres outrun the rest.
  if (!(fastest > kAdaptiveSkinRatio * reference)) return h0;
  uniform_skin = false;
  double hmax = h0;
  for (size_t i = 0; i < n; ++i) {
    const double h = reference > 0.0  ? h0 * (speed[i] / reference)
                     : speed[i] > 0.0 ? kMaxSkinGrowth * h0
                                      : h0;
    half_skin[i] = std::clamp(h, h0, kMaxSkinGrowth * h0);
    hmax = std::max(hmax, half_skin[i]);
  }
  return hmax;
}

bool NeighbourList::outrun(const Particles& p, double grown) const {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const double room = half_skin[i] - grown;
    if (room <= 0.0 || norm2(p.x[i] - x_built[i]) > room * room) return true;
  }
  return false;
}

void NeighbourList::build(const Particles& p, const Domain& domain, const std::vector<uint32_t>& old_of_new) {
  const size_t n = p.size();
  const size_t old_n = row_start.empty() ? 0 : row_start.size() - 1;
  ++builds;
  if (!scratch_.p) scratch_.p = std::make_unique<Scratch>();
  Scratch& sc = *scratch_.p;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c) {
        Vec3 s{domain.periodic[0] ? a * domain.length(0) : 0.0,
               domain.periodic[1] ? b * domain.length(1) : 0.0,
               domain.periodic[2] ? c * domain.length(2) : 0.0};
        shift[(a + 1) + 3 * (b + 1) + 9 * (c + 1)] = s;
      }
  // Keep the live contacts (under their new indices); the old list's
  // arrays then take the new one in place (their capacity reused: the two
  // lists never coexist, and a rebuild allocates only when the list grew).
  save_live_contacts(n, old_n, old_of_new, sc.live);
  const size_t old_pairs = partner.size();
  row_start.assign(n + 1, 0);
  partner.clear();
  image.clear();
  partner.reserve(old_pairs + old_pairs / 8 + 16);
  image.reserve(old_pairs + old_pairs / 8 + 16);
  const double hmax = choose_half_skins(p, sc.speed);
  x_built.assign(p.x.begin(), p.x.end());
  if (n > 0) {
    Classes& classes = sc.classes;
    classify(p, classes);
    // One grid per non-empty class, cell = the largest interaction range in
    // it (with the largest half skin of all: a fast small sphere reaches
    // into the grids of larger ones).
    Grid* grids = sc.grids;
    for (int c = 0; c < classes.count; ++c)
      if (classes.members[c] > 0)
        size_grid(grids[c], domain, classes.lo, classes.hi,
                  2.0 * classes.rmax_of[c] + 2.0 * hmax + extra_range, classes.members[c]);
    bin(grids, classes, p, half_skin, sc.bins);
    candidates_tested = 0;
    search(p, half_skin, domain, grids, classes, extra_range, shift, excluded, row_start, partner, image,
           candidates_tested);
  }
  // Drop a slack grown far past the list (spheres discharged, or the first
  // build with no old size to reserve from).
  const size_t np = partner.size();
  if (partner.capacity() > np + np / 4 + 1024) {
    partner.shrink_to_fit();
    image.shrink_to_fit();
    touching.clear();
    touching.shrink_to_fit();
    shear.clear();
    shear.shrink_to_fit();
    vn_prev.clear();
    vn_prev.shrink_to_fit();
    roll.clear();
    roll.shrink_to_fit();
    twist.clear();
    twist.shrink_to_fit();
  }
  restore_history(sc.live);
}

void NeighbourList::restore_history(const Live& live) {
  // Give every saved contact's history to the same pair in the new list.
  const size_t n = row_start.size() - 1, np = partner.size();
  // Grown with a slack of an eighth, so that a list that breathes by a few
  // pairs from build to build keeps its arrays.
  if (touching.capacity() < np) {
    const size_t room = np + np / 8 + 16;
    touching.reserve(room);
    shear.reserve(room);
    if (history.normal_velocity) vn_prev.reserve(room);
    if (history.rolling) roll.reserve(room);
    if (history.twisting) twist.reserve(room);
  }
  touching.assign(np, 0);
  shear.assign(np, Vec3{});
  vn_prev.assign(history.normal_velocity ? np : 0, 0.0);
  roll.assign(history.rolling ? np : 0, Vec3{});
  twist.assign(history.twisting ? np : 0, 0.0);
  size_t c = 0;
  for (size_t i = 0; i < n && c < live.pair.size(); ++i) {
    for (; c < live.pair.size() && live.pair[c].i == i; ++c) {
      for (uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
        if (partner[k] != live.pair[c].j) continue;
        touching[k] = 1;
        shear[k] = live.shear[c];
        if (history.normal_velocity) vn_prev[k] = live.vn_prev[c];
        if (history.rolling) roll[k] = live.roll[c];
        if (history.twisting) twist[k] = live.twist[c];
        break;
      }
    }
  }
}

void NeighbourList::save_live_contacts(size_t n, size_t old_n, const std::vector<uint32_t>& old_of_new,
                                       Live& sorted) const {
  sorted.clear();
  if (old_n == 0 || touching.empty()) return;
  Scratch& sc = *scratch_.p;
  std::vector<uint32_t>& new_of_old = sc.new_of_old;
  new_of_old.assign(old_n, kInvalid);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t o = old_of_new.empty() ? static_cast<uint32_t>(i) : old_of_new[i];
    if (o != kInvalid && o < old_n) new_of_old[o] = static_cast<uint32_t>(i);
  }
  Live& live = sc.sorted;  // in old order first
  live.clear();
  for (size_t oi = 0; oi < old_n; ++oi) {
    const uint32_t ni = new_of_old[oi];
    if (ni == kInvalid) continue;
    for (uint32_t k = row_start[oi]; k < row_start[oi + 1]; ++k) {
      if (!touching[k]) continue;
      const uint32_t nj = new_of_old[partner[k]];
      if (nj == kInvalid) continue;
      live.pair.push_back({ni, nj});
      live.shear.push_back(shear[k]);
      if (history.normal_velocity) live.vn_prev.push_back(vn_prev[k]);
      if (history.rolling) live.roll.push_back(roll[k]);
      if (history.twisting) live.twist.push_back(twist[k]);
    }
  }
  // by new owner, for the merge with the new rows (already so when the
  // spheres kept their order)
  std::vector<uint32_t>& order = sc.order;
  order.resize(live.pair.size());
  for (uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return live.pair[a].i < live.pair[b].i; });
  for (uint32_t k : order) {
    sorted.pair.push_back(live.pair[k]);
    sorted.shear.push_back(live.shear[k]);
    if (history.normal_velocity) sorted.vn_prev.push_back(live.vn_prev[k]);
    if (history.rolling) sorted.roll.push_back(live.roll[k]);
    if (history.twisting) sorted.twist.push_back(live.twist[k]);
  }
}

std::vector<PairRef> brute_force_pairs(const Particles& p, const Domain& domain, double range) {
  std::vector<PairRef> out;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < p.size(); ++j) {
      if (i == j || !owns(p.radius[i], p.id[i], p.radius[j], p.id[j])) continue;
      Vec3 d = p.x[j] - p.x[i];
      for (int k = 0; k < 3; ++k)
        if (domain.periodic[k]) {
          const double len = domain.length(k);
          d[k] -= len * std::round(d[k] / len);
        }
      const double cut = p.radius[i] + p.radius[j] + range;
      if (norm2(d) < cut * cut) out.push_back({p.id[i], p.id[j]});
    }
  return out;
}

}  // namespace demfem
