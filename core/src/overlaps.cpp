#include "demfem/core/overlaps.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demfem {

OverlapReport find_overlaps(const Particles& p, const NeighbourList& nl, const WallContacts& wc,
                            const std::vector<PlanarWall>& walls, double fraction) {
  OverlapReport rep;
  auto note = [&](const Overlap& o) {
    if (!(o.ratio > fraction)) return;
    ++rep.count;
    if (rep.count == 1 || o.ratio > rep.worst.ratio) rep.worst = o;
  };
  const size_t n = p.size();
  for (size_t i = 0; i + 1 < nl.row_start.size() && i < n; ++i)
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const uint32_t j = nl.partner[k];
      const double dist = norm(p.x[i] - (p.x[j] + nl.shift[nl.image[k]]));
      Overlap o;
      o.id_i = std::min(p.id[i], p.id[j]);
      o.id_j = std::max(p.id[i], p.id[j]);
      o.depth = p.radius[i] + p.radius[j] - dist;
      o.ratio = o.depth / std::min(p.radius[i], p.radius[j]);
      note(o);
    }
  for (size_t c = 0; c < wc.size(); ++c) {
    const uint32_t i = wc.sphere[c];
    const PlanarWall& w = walls[wc.wall[c]];
    Overlap o;
    o.id_i = p.id[i];
    o.wall = wc.wall[c];
    o.depth = p.radius[i] - dot(p.x[i] - w.point, w.normal);
    o.ratio = o.depth / p.radius[i];
    note(o);
  }
  return rep;
}

std::string describe(const Overlap& o) {
  std::ostringstream os;
  os.precision(4);
  if (o.wall >= 0)
    os << "node " << o.id_i << " overlaps *RIGIDWALL_PLANAR " << o.wall + 1 << " by " << o.depth << " ("
       << 100.0 * o.ratio << " % of its radius)";
  else
    os << "nodes " << o.id_i << " and " << o.id_j << " overlap by " << o.depth << " (" << 100.0 * o.ratio
       << " % of the smaller radius)";
  return os.str();
}

}  // namespace demfem
