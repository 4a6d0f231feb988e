#include "demfem/fem/enclosed_volume.hpp"

#include <algorithm>

namespace demfem::fem {

EnclosedVolume enclosed_volume(const Structure& s, const std::vector<int32_t>& parts) {
  EnclosedVolume out;
  const std::vector<Vec3>& x = s.positions();
  for (const ElementBlock& b : s.model().blocks) {
    if (std::find(parts.begin(), parts.end(), b.part) == parts.end()) continue;
    for (size_t k = 0; k < b.size(); ++k) {
      const auto& n = b.node[k];
      const Vec3 &a = x[static_cast<size_t>(n[0])], &p = x[static_cast<size_t>(n[1])],
                 &c = x[static_cast<size_t>(n[2])], &d = x[static_cast<size_t>(n[3])];
      // (a, p, c) and, for a quad, (a, c, d).
      double v = dot(cross(a, p), c);
      double area = 0.5 * norm(cross(p - a, c - a));
      if (n[2] != n[3]) {
        v += dot(cross(a, c), d);
        area += 0.5 * norm(cross(c - a, d - a));
      }
      out.volume += v / 6.0;
      out.area += area;
      out.inner += 0.5 * b.thickness[k] * area;  // the half thicknesses' volume, for now
    }
  }
  // Inside the faces: |V| less the half thicknesses, with V's sign.
  out.inner = out.volume >= 0.0 ? out.volume - out.inner : out.volume + out.inner;
  return out;
}

}  // namespace demfem::fem
