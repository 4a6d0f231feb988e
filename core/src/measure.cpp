#include "demfem/core/measure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "demfem/core/simulation.hpp"

namespace demfem {

FieldCheck MeasureRegion::check() const {
  if (id <= 0) return FieldError{"ID", "must be a positive integer"};
  if (shape != Shape::Box && shape != Shape::Cylinder)
    return FieldError{"TYPE", "must be 1 (box) or 2 (cylinder)"};
  if (FieldCheck e = rule::not_negative("DT", dt)) return e;
  static const char* const corner[2][3] = {{"X1", "Y1", "Z1"}, {"X2", "Y2", "Z2"}};
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(a[k])) return FieldError{corner[0][k], "must be a finite number"};
    if (!std::isfinite(b[k])) return FieldError{corner[1][k], "must be a finite number"};
  }
  if (shape == Shape::Box) {
    for (int k = 0; k < 3; ++k)
      if (!(a[k] != b[k]))
        return FieldError{corner[1][k], std::string("must differ from ") + corner[0][k] +
                                            " (the box's opposite corners span a volume)"};
    return std::nullopt;
  }
  if (!(norm(b - a) > 0.0))
    return FieldError{"X2", "must differ from X1, Y1, Z1 (the ends of the cylinder's axis)"};
  return rule::positive("R", radius);
}

double MeasureRegion::volume() const {
  if (shape == Shape::Box) return std::abs((b.x - a.x) * (b.y - a.y) * (b.z - a.z));
  return std::numbers::pi * radius * radius * norm(b - a);
}

bool MeasureRegion::contains(const Vec3& x) const {
  if (shape == Shape::Box) {
    for (int k = 0; k < 3; ++k)
      if (x[k] < std::min(a[k], b[k]) || x[k] > std::max(a[k], b[k])) return false;
    return true;
  }
  const Vec3 axis = b - a;
  const double len2 = norm2(axis);
  const double s = dot(x - a, axis);
  if (s < 0.0 || s > len2) return false;
  const Vec3 radial = (x - a) - (s / len2) * axis;
  return norm2(radial) <= radius * radius;
}

namespace {

// sigma += arm (x) f, with arm = contact point - centre, f on the sphere.
void add_dyad(std::array<double, 9>& s, const Vec3& arm, const Vec3& f) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s[3 * r + c] += arm[r] * f[c];
}

bool nonzero(const Vec3& f) { return f.x != 0.0 || f.y != 0.0 || f.z != 0.0; }

// The non-rattler coordination: spheres with fewer than 2 contacts leave,
// their contacts leave their partners' counts, until none is left.
double mechanical_coordination(const Particles& p, const NeighbourList& nl, const ContactForceRecord& rec,
                               const std::vector<uint8_t>& inside, std::vector<uint32_t> count) {
  const size_t n = p.size();
  std::vector<uint8_t> gone(n, 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < n; ++i) {
      if (gone[i] || count[i] >= 2) continue;
      gone[i] = 1;
      changed = true;
    }
    if (!changed) break;
    // Recount among the spheres that stay.
    std::fill(count.begin(), count.end(), 0u);
    for (size_t i = 0; i < n; ++i)
      for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
        const uint32_t j = nl.partner[k];
        if (!nl.touching[k] || !nonzero(rec.pair[k]) || gone[i] || gone[j]) continue;
        ++count[i];
        ++count[j];
      }
  }
  double sum = 0.0;
  int64_t spheres = 0;
  for (size_t i = 0; i < n; ++i)
    if (inside[i] && !gone[i]) {
      sum += count[i];
      ++spheres;
    }
  return spheres > 0 ? sum / static_cast<double>(spheres) : 0.0;
}

}  // namespace

Measurement measure(const MeasureRegion& region, const Simulation& sim,
                    const std::vector<PointContact>& surface_contacts) {
  const Particles& p = sim.particles();
  const NeighbourList& nl = sim.neighbours();
  const WallContacts& wc = sim.wall_contacts();
  const ContactForceRecord& rec = sim.contact_forces();
  const size_t n = p.size();
  Measurement out;
  out.time = sim.time();
  std::vector<uint8_t> inside(n, 0);
  double solid = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (!region.contains(p.x[i])) continue;
    inside[i] = 1;
    ++out.spheres;
    const double r = p.radius[i];
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const double volume = region.volume();
  out.solid_fraction = solid / volume;

  std::array<double, 9> s{};
  std::vector<uint32_t> count(n, 0u);
  for (size_t i = 0; i < n; ++i)
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const Vec3& f = rec.pair[k];  // on i, from j
      if (!nonzero(f)) continue;
      const uint32_t j = nl.partner[k];
      if (nl.touching[k]) {
        ++count[i];
        ++count[j];
      }
      if (!inside[i] && !inside[j]) continue;
      const Vec3 l = p.x[i] - (p.x[j] + nl.shift[nl.image[k]]);  // from j to i
      if (inside[i] && inside[j]) {
        add_dyad(s, -1.0 * l, f);
        continue;
      }
      // One centre inside: its sphere's share, to the contact point (the
      // middle of the overlap, or of the gap of a capillary bridge).
      const double dist = norm(l);
      const Vec3 nrm = (1.0 / dist) * l;
      const double ri = p.radius[i], rj = p.radius[j];
      const double to_point_i = ri - 0.5 * (ri + rj - dist);  // from x_i toward x_j
      if (inside[i])
        add_dyad(s, -to_point_i * nrm, f);
      else
        add_dyad(s, (dist - to_point_i) * nrm, -1.0 * f);
    }
  const std::vector<PlanarWall>& walls = sim.model().walls;
  for (size_t c = 0; c < wc.size(); ++c) {
    const uint32_t i = wc.sphere[c];
    if (!inside[i] || !nonzero(rec.wall[c])) continue;
    const PlanarWall& wall = walls[wc.wall[c]];
    const double dist = dot(p.x[i] - wall.point, wall.normal);
    add_dyad(s, -dist * wall.normal, rec.wall[c]);  // to the wall's plane
  }
  for (const PointContact& c : surface_contacts)
    if (c.sphere < n && inside[c.sphere]) add_dyad(s, c.arm, c.force);
  // Bonds act on their spheres as contacts at the middle of the gap (their
  // springs' force; the ALPHA dashpot's share is not kept by the bond).
  const Bonds& bonds = sim.bonds();
  for (size_t k = 0; k < bonds.size(); ++k) {
    if (bonds.broken()[k]) continue;
    const uint32_t a = bonds.a()[k], b = bonds.b()[k];
    if (a >= n || b >= n || (!inside[a] && !inside[b])) continue;
    const Vec3 ab = p.x[b] - p.x[a];
    const double d = norm(ab);
    const Vec3 nrm = (1.0 / d) * ab;
    const Vec3 f_b = bonds.spring_force_on_b(k, nrm);
    const double to_point_a = p.radius[a] + 0.5 * (d - p.radius[a] - p.radius[b]);
    if (inside[a]) add_dyad(s, to_point_a * nrm, -1.0 * f_b);
    if (inside[b]) add_dyad(s, (to_point_a - d) * nrm, f_b);
  }
  const double inv_v = 1.0 / volume;
  out.stress = {inv_v * s[0],
                inv_v * s[4],
                inv_v * s[8],
                0.5 * inv_v * (s[1] + s[3]),
                0.5 * inv_v * (s[5] + s[7]),
                0.5 * inv_v * (s[2] + s[6])};

  double sum = 0.0;
  for (size_t i = 0; i < n; ++i)
    if (inside[i]) sum += count[i];
  out.coordination = out.spheres > 0 ? sum / static_cast<double>(out.spheres) : 0.0;
  out.coordination_mech = mechanical_coordination(p, nl, rec, inside, std::move(count));
  return out;
}

}  // namespace demfem
