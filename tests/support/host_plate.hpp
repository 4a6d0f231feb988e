#pragma once
// A host surface for the World's tests: a 2 x 2 quad plate of side 0.1 in
// the plane z = 0, centred at the origin (nodes 0.05 apart).
#include "demfem/world/world_model.hpp"

namespace demfem::test {

inline world::HostSurfaceSpec host_plate() {
  world::HostSurfaceSpec plate;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) plate.x0.push_back({0.05 * (i - 1), 0.05 * (j - 1), 0.0});
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int32_t n = 3 * j + i;
      plate.segments.push_back({n, n + 1, n + 4, n + 3});
    }
  return plate;
}

}  // namespace demfem::test
