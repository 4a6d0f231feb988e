#include "demfem/core/wall_contacts.hpp"

#include <algorithm>
#include <limits>

namespace demfem {

void WallContacts::build(const Particles& p, const std::vector<PlanarWall>& walls,
                         const std::vector<double>& half_skin, const std::vector<uint32_t>& old_of_new,
                         size_t old_n) {
  constexpr uint32_t kInvalid = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> new_sphere;
  std::vector<uint16_t> new_wall;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t w = 0; w < walls.size(); ++w)
      if ((walls[w].nodes.empty() ||
           std::binary_search(walls[w].nodes.begin(), walls[w].nodes.end(), p.id[i])) &&
          dot(p.x[i] - walls[w].point, walls[w].normal) < p.radius[i] + 2.0 * half_skin[i]) {
        new_sphere.push_back(static_cast<uint32_t>(i));
        new_wall.push_back(static_cast<uint16_t>(w));
      }
  const size_t m = new_sphere.size();
  std::vector<uint8_t> new_touching(m, 0);
  std::vector<Vec3> new_shear(m), new_roll(rolling ? m : 0);
  std::vector<double> new_vn_prev(m, 0.0);
  std::vector<double> new_twist(twisting ? m : 0);

  if (!touching.empty()) {
    std::vector<uint32_t> new_of_old(old_n, kInvalid);
    for (size_t i = 0; i < p.size(); ++i) {
      const uint32_t o = old_of_new.empty() ? static_cast<uint32_t>(i) : old_of_new[i];
      if (o != kInvalid && o < old_n) new_of_old[o] = static_cast<uint32_t>(i);
    }
    for (size_t k = 0; k < sphere.size(); ++k) {
      if (!touching[k] || sphere[k] >= old_n) continue;
      const uint32_t ni = new_of_old[sphere[k]];
      if (ni == kInvalid) continue;
      auto it = std::lower_bound(new_sphere.begin(), new_sphere.end(), ni);
      for (; it != new_sphere.end() && *it == ni; ++it) {
        const size_t kn = static_cast<size_t>(it - new_sphere.begin());
        if (new_wall[kn] != wall[k]) continue;
        new_touching[kn] = 1;
        new_shear[kn] = shear[k];
        new_vn_prev[kn] = vn_prev[k];
        if (rolling) new_roll[kn] = roll[k];
        if (twisting) new_twist[kn] = twist[k];
      }
    }
  }
  sphere.swap(new_sphere);
  wall.swap(new_wall);
  touching.swap(new_touching);
  shear.swap(new_shear);
  vn_prev.swap(new_vn_prev);
  roll.swap(new_roll);
  twist.swap(new_twist);
}

}  // namespace demfem
