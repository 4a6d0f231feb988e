#include "demfem/coupling/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "demfem/core/law/normal_linear.hpp"
#include "demfem/core/law/rolling_epsd2.hpp"
#include "demfem/core/law/tangential_history.hpp"

namespace demfem::coupling {
namespace {

// Candidates closer than this (relative to the radius) share a point: the
// same contact seen from two segments (a shared edge or vertex).
constexpr double kSamePointTolerance = 1e-6;
// Normals within 15 degrees: one smooth patch (a flat surface split into
// triangles, or a gently curved mesh), where the sphere sees one surface.
const double kSamePatchCos = std::cos(15.0 * 3.14159265358979323846 / 180.0);
// History goes to the new contact whose normal is within 45 degrees of the
// old one (a sphere rolling from one segment to its neighbour keeps its spring).
const double kHistoryCos = std::cos(45.0 * 3.14159265358979323846 / 180.0);

double curve_at(const fem::Model& m, int curve, double t) {
  return curve >= 0 ? m.curves[static_cast<size_t>(curve)].eval(t) : 0.0;
}

}  // namespace

DeSurfaceCoupling::DeSurfaceCoupling(CouplingDefinition def, Simulation& dem, const fem::Structure& fem,
                                     BroadPhaseKind broad_phase)
    : def_(std::move(def)), broad_(make_broad_phase(broad_phase)) {
  const fem::Model& fm = fem.model();
  const Model& dm = dem.model();
  const std::string what = "*DEFINE_DE_TO_SURFACE_COUPLING " + std::to_string(def_.surfid);
  if (!(def_.frics >= 0.0) || !(def_.fricd >= 0.0))
    throw Error(Status::InvalidInput, what + ": FRICS and FRICD must not be negative");
  if (!(def_.damp >= 0.0 && def_.damp <= 1.0))
    throw Error(Status::InvalidInput, what + ": DAMP must lie in [0, 1]");
  if (!(def_.sfp > 0.0) || !(def_.sft >= 0.0))
    throw Error(Status::InvalidInput, what + ": SFP must be positive and SFT not negative");
  if (def_.bsort <= 0) def_.bsort = 100;
  std::sort(def_.spheres.begin(), def_.spheres.end());
  std::sort(def_.sphere_parts.begin(), def_.sphere_parts.end());
  for (int c : {def_.lcvx, def_.lcvy, def_.lcvz})
    if (c < -1 || c >= static_cast<int>(fm.curves.size()))
      throw Error(Status::InvalidInput, what + ": a belt velocity curve is not defined");
  // The segments of the surface parts.
  surface_of_part_.assign(fm.parts.size(), -1);
  for (int32_t part : def_.surface_parts) {
    if (part < 0 || part >= static_cast<int32_t>(fm.parts.size()))
      throw Error(Status::InvalidInput, what + ": a surface part is not an FE part");
    if (surface_of_part_[static_cast<size_t>(part)] >= 0) continue;
    surface_of_part_[static_cast<size_t>(part)] = static_cast<int32_t>(part_force_.size());
    part_force_.push_back({fm.parts[static_cast<size_t>(part)].id, {}});
  }
  // Rigid shapes stand for their part's surface: its shells give no segments.
  std::vector<uint8_t> shaped(fm.parts.size(), 0);
  for (const fem::RigidShape& sh : fm.shapes) {
    if (surface_of_part_[static_cast<size_t>(sh.part)] < 0) continue;
    const fem::RigidBody* body = fem.rigid_body_of_part(sh.part);
    size_t node = 0;
    bool found = false;
    for (const fem::ElementBlock& b : fm.blocks)
      if (b.part == sh.part && b.size() > 0) {
        node = static_cast<size_t>(b.node[0][0]);
        found = true;
      }
    if (!body || !found)
      throw Error(Status::InvalidInput, what + ": *DEMFEM_RIGID_SHAPE of part " +
                                            std::to_string(fm.parts[static_cast<size_t>(sh.part)].id) +
                                            " needs a rigid part with elements (its mass and inertia)");
    ShapeRef ref;
    ref.part = sh.part;
    ref.body = static_cast<size_t>(body - fem.rigid_bodies().data());
    ref.node = node;
    const bool box = sh.kind == fem::RigidShape::Kind::Box;
    ref.shape.kind = box ? ConvexShape::Kind::Box : ConvexShape::Kind::Cylinder;
    ref.shape.half_extents = 0.5 * sh.size;
    ref.shape.radius = sh.radius;
    ref.shape.half_length = 0.5 * sh.length;
    ref.offset = sh.centre - body->centre();
    ref.ez = sh.axis_z;
    ref.ex = sh.axis_x;
    ref.ey = cross(sh.axis_z, sh.axis_x);
    ref.bound = box ? norm(ref.shape.half_extents) : std::hypot(sh.radius, 0.5 * sh.length);
    shapes_.push_back(ref);
    shaped[static_cast<size_t>(sh.part)] = 1;
  }
  for (const fem::ElementBlock& b : fm.blocks) {
    if (surface_of_part_[static_cast<size_t>(b.part)] < 0 || shaped[static_cast<size_t>(b.part)]) continue;
    for (size_t k = 0; k < b.size(); ++k) {
      seg_node_.push_back(b.node[k]);
      seg_part_.push_back(b.part);
      seg_half_t_.push_back(0.5 * def_.sft * b.thickness[k]);
    }
  }
  // The nodes the surface moves with (segments and shapes): only their
  // motion can close a gap.
  for (const std::array<int32_t, 4>& nd : seg_node_)
    for (int32_t a : nd) surface_nodes_.push_back(static_cast<uint32_t>(a));
  for (const ShapeRef& sr : shapes_) surface_nodes_.push_back(static_cast<uint32_t>(sr.node));
  std::sort(surface_nodes_.begin(), surface_nodes_.end());
  surface_nodes_.erase(std::unique(surface_nodes_.begin(), surface_nodes_.end()), surface_nodes_.end());
  node_inv_mass_.resize(fem.nodes());
  for (size_t i = 0; i < fem.nodes(); ++i) node_inv_mass_[i] = fem.free_inverse_mass(i);
  // Contact constants: the sphere's material against the segment's.
  law_ = dm.de.law;
  normk_ = dm.de.normk;
  sheark_ = dm.de.sheark;
  dem_parts_ = static_cast<int>(dm.parts.size());
  const size_t fparts = fm.parts.size();
  // DAMP is a fraction of critical: Hertz's beta such that -sqrt(5/6) beta = DAMP.
  const double beta = -def_.damp / std::sqrt(5.0 / 6.0);
  for (const Part& dp : dm.parts) {
    const Material& ms = dm.materials[static_cast<size_t>(dp.material)];
    bulk_r_.push_back(ms.bulk_modulus());
    for (size_t b = 0; b < fparts; ++b) {
      const fem::Material& mf = fm.materials[static_cast<size_t>(fm.parts[b].material)];
      hertz_.push_back(law::hertz_constants(law::hertz_y_eff(ms.youngs, ms.poisson, mf.youngs, mf.poisson),
                                            law::hertz_g_eff(ms.youngs, ms.poisson, mf.youngs, mf.poisson),
                                            beta));
    }
  }
  // Friction and rolling resistance turn the spheres.
  if (def_.frics > 0.0 || def_.fricd > 0.0) dem.require_rotations();
  // The spheres' boxes are inflated by the DEM's own Verlet skin.
  margin_ = dem.neighbours().skin;
  const Particles& p = dem.particles();
  if (!(margin_ > 0.0)) {
    double rmin = std::numeric_limits<double>::infinity();
    for (double r : p.radius) rmin = std::min(rmin, r);
    margin_ = std::isfinite(rmin) ? 0.4 * rmin : 0.0;
  }
}

DeSurfaceCoupling::~DeSurfaceCoupling() = default;
DeSurfaceCoupling::DeSurfaceCoupling(DeSurfaceCoupling&&) noexcept = default;
DeSurfaceCoupling& DeSurfaceCoupling::operator=(DeSurfaceCoupling&&) noexcept = default;

double DeSurfaceCoupling::stable_time_step(const Simulation& dem) const {
  double inv_node = 0.0;  // of the lightest free node of the surface
  for (const std::array<int32_t, 4>& nd : seg_node_)
    for (int32_t a : nd) inv_node = std::max(inv_node, node_inv_mass_[static_cast<size_t>(a)]);
  if (!(inv_node > 0.0)) return std::numeric_limits<double>::infinity();
  const Particles& p = dem.particles();
  double omega2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!coupled(p, i)) continue;
    const double r = p.radius[i];
    const int a = p.part[i];
    double k = 0.0;
    if (law_ == NormalLaw::Hertz) {
      double y_max = 0.0;  // the stiffest surface part against this sphere
      for (size_t b = 0; b < surface_of_part_.size(); ++b)
        if (surface_of_part_[b] >= 0)
          y_max = std::max(y_max, hertz_[static_cast<size_t>(a) * surface_of_part_.size() + b].kn_coef);
      k = 1.5 * y_max * std::sqrt(r * 0.05 * r);  // tangent 2 Y* sqrt(R d) = 1.5 kn_coef sqrt(R d)
    } else {
      k = law::linear_stiffness(bulk_r_[static_cast<size_t>(a)] * r, std::numeric_limits<double>::infinity(),
                                normk_);
    }
    omega2 = std::max(omega2, def_.sfp * k * (p.inv_mass[i] + inv_node));
  }
  if (!(omega2 > 0.0)) return std::numeric_limits<double>::infinity();
  const double z = def_.damp;
  return dem.model().time.tssfac * 0.5 * 2.0 * (std::sqrt(1.0 + z * z) - z) / std::sqrt(omega2);
}

bool DeSurfaceCoupling::coupled(const Particles& p, size_t i) const {
  return std::binary_search(def_.sphere_parts.begin(), def_.sphere_parts.end(), p.part[i]) ||
         std::binary_search(def_.spheres.begin(), def_.spheres.end(), p.id[i]);
}

void DeSurfaceCoupling::refresh_coupled(const Particles& p) {
  coupled_.clear();
  for (size_t i = 0; i < p.size(); ++i)
    if (coupled(p, i)) coupled_.push_back(static_cast<uint32_t>(i));
  centre_.resize(coupled_.size());
  radius_.resize(coupled_.size());
}

bool DeSurfaceCoupling::within_reach(size_t k, uint32_t sg, const std::vector<Vec3>& x) const {
  const std::array<int32_t, 4>& nd = seg_node_[sg];
  const std::array<Vec3, 4> xs{x[static_cast<size_t>(nd[0])], x[static_cast<size_t>(nd[1])],
                               x[static_cast<size_t>(nd[2])], x[static_cast<size_t>(nd[3])]};
  return closest_point_segment(centre_[k], xs, nd[2] == nd[3]).distance <
         radius_[k] + seg_half_t_[sg] + margin_;
}

void DeSurfaceCoupling::remap_candidates(const Particles& p, const fem::Structure& fem,
                                         const std::vector<uint32_t>& map, size_t old_size) {
  old_coupled_.assign(coupled_.begin(), coupled_.end());
  refresh_coupled(p);
  remapped_.start.assign(coupled_.size() + 1, 0);
  remapped_.segment.clear();
  fresh_.clear();
  for (size_t k = 0; k < coupled_.size(); ++k) {
    remapped_.start[k] = static_cast<uint32_t>(remapped_.segment.size());
    const uint32_t o = map.empty() ? coupled_[k] : map[coupled_[k]];
    const auto it =
        o < old_size ? std::lower_bound(old_coupled_.begin(), old_coupled_.end(), o) : old_coupled_.end();
    if (it != old_coupled_.end() && *it == o) {
      const size_t j = static_cast<size_t>(it - old_coupled_.begin());
      remapped_.segment.insert(remapped_.segment.end(), cand_.segment.begin() + cand_.start[j],
                               cand_.segment.begin() + cand_.start[j + 1]);
    } else {
      fresh_.push_back(static_cast<uint32_t>(k));  // injected (or newly coupled): its own search below
    }
  }
  remapped_.start[coupled_.size()] = static_cast<uint32_t>(remapped_.segment.size());
  std::swap(cand_, remapped_);
  for (size_t k = 0; k < coupled_.size(); ++k) {
    centre_[k] = p.x[coupled_[k]];
    radius_[k] = p.radius[coupled_[k]];
  }
  if (fresh_.empty()) return;
  // The new spheres against the segment boxes of the last search: as good as
  // that search, since the displacement bounds since then still hold.
  std::vector<Vec3> c(fresh_.size());
  std::vector<double> r(fresh_.size());
  for (size_t f = 0; f < fresh_.size(); ++f) {
    c[f] = centre_[fresh_[f]];
    r[f] = radius_[fresh_[f]];
  }
  broad_->query(c.data(), r.data(), fresh_.size(), margin_, fresh_cand_);
  const std::vector<Vec3>& x = fem.positions();
  // Merge: rebuild the rows with the fresh spheres' pruned candidates in place.
  remapped_.start.assign(coupled_.size() + 1, 0);
  remapped_.segment.clear();
  size_t f = 0;
  for (size_t k = 0; k < coupled_.size(); ++k) {
    remapped_.start[k] = static_cast<uint32_t>(remapped_.segment.size());
    if (f < fresh_.size() && fresh_[f] == k) {
      for (uint32_t q = fresh_cand_.start[f]; q < fresh_cand_.start[f + 1]; ++q)
        if (within_reach(k, fresh_cand_.segment[q], x)) remapped_.segment.push_back(fresh_cand_.segment[q]);
      ++f;
    } else {
      remapped_.segment.insert(remapped_.segment.end(), cand_.segment.begin() + cand_.start[k],
                               cand_.segment.begin() + cand_.start[k + 1]);
    }
  }
  remapped_.start[coupled_.size()] = static_cast<uint32_t>(remapped_.segment.size());
  std::swap(cand_, remapped_);
}

void DeSurfaceCoupling::search(const Particles& p, const fem::Structure& fem) {
  const std::vector<Vec3>& x = fem.positions();
  boxes_.resize(seg_node_.size());
  for (size_t s = 0; s < seg_node_.size(); ++s) {
    Box b{x[static_cast<size_t>(seg_node_[s][0])], x[static_cast<size_t>(seg_node_[s][0])]};
    for (int32_t a : seg_node_[s])
      for (int k = 0; k < 3; ++k) {
        b.lo[k] = std::min(b.lo[k], x[static_cast<size_t>(a)][k]);
        b.hi[k] = std::max(b.hi[k], x[static_cast<size_t>(a)][k]);
      }
    const Vec3 h{seg_half_t_[s], seg_half_t_[s], seg_half_t_[s]};
    b.lo -= h;
    b.hi += h;
    boxes_[s] = b;
  }
  for (size_t k = 0; k < coupled_.size(); ++k) {
    centre_[k] = p.x[coupled_[k]];
    radius_[k] = p.radius[coupled_[k]];
  }
  broad_->set_segments(boxes_);
  broad_->query(centre_.data(), radius_.data(), coupled_.size(), margin_, cand_);
  // Keep only the segments that pass within reach + margin of the centre
  // (exact distance, not boxes): as safe as the box test, since nothing can
  // close a gap wider than the margin before the next search, and it leaves
  // the steps between searches a few candidates per sphere instead of the
  // dozen whose boxes overlap.
  // The pruned list is written over the front of the same array (it never
  // overtakes the reading position).
  size_t kept = 0;
  std::vector<uint32_t>& seg = cand_.segment;
  for (size_t k = 0; k < coupled_.size(); ++k) {
    const uint32_t first = cand_.start[k], last = cand_.start[k + 1];
    cand_.start[k] = static_cast<uint32_t>(kept);
    for (uint32_t c = first; c < last; ++c)
      if (within_reach(k, seg[c], x)) seg[kept++] = seg[c];
  }
  cand_.start[coupled_.size()] = static_cast<uint32_t>(kept);
  seg.resize(kept);
  moved_spheres_ = moved_nodes_ = 0.0;
  steps_since_search_ = 0;
  ++searches_;
}

DeSurfaceCoupling::ContactResult DeSurfaceCoupling::contact_law(Particles& p, uint32_t i,
                                                                const ContactKinematics& k, const Vec3& belt,
                                                                double dt, HistoryIt h0, HistoryIt h1) const {
  const Vec3& n = k.n;
  const double r = p.radius[i];
  const Vec3 vrel = p.v[i] - k.v_surface;
  const double vn = dot(vrel, n);
  // The belt's transport velocity counts in the slip (tangentially only: the
  // surface itself does not move with it).
  const Vec3 belt_t = belt - dot(belt, n) * n;
  const Vec3 vt = vrel - vn * n - belt_t - k.lever * cross(p.w[i], n);
  const double m_eff = 1.0 / (p.inv_mass[i] + k.inv_mass_surface);
  const size_t a = static_cast<size_t>(p.part[i]);
  law::SpringDashpots sd;
  if (law_ == NormalLaw::Hertz) {
    sd = law::hertz_contact(hertz_[a * surface_of_part_.size() + static_cast<size_t>(k.fem_part)],
                            std::sqrt(r * k.overlap), m_eff);
  } else {
    const double kn = law::linear_stiffness(bulk_r_[a] * r, std::numeric_limits<double>::infinity(), normk_);
    sd = law::linear_contact(law::linear_dashpots(def_.damp, def_.damp, sheark_), kn, m_eff);
  }
  // SFP scales the springs; the dashpots keep their fraction of critical.
  const double sqrt_sfp = std::sqrt(def_.sfp);
  sd.kn *= def_.sfp;
  sd.kt *= def_.sfp;
  sd.gn *= sqrt_sfp;
  sd.gt *= sqrt_sfp;
  const double fn = sd.kn * k.overlap - sd.gn * vn;
  ContactResult res;
  // The spring of the old contact nearest in direction, if any.
  double best = kHistoryCos;
  for (auto it = h0; it != h1; ++it)
    if (dot(it->normal, n) > best) {
      best = dot(it->normal, n);
      res.shear = it->shear;
      res.roll = it->roll;
    }
  res.force = fn * n;
  Vec3 torque;
  if (def_.frics > 0.0) {
    const Vec3 ft = law::tangential_force(res.shear, n, vt, sd.kt, sd.gt, def_.frics, fn, dt);
    res.force += ft;
    torque -= k.lever * cross(n, ft);
  }
  if (def_.fricd > 0.0) res.t_roll = law::rolling_torque(res.roll, n, p.w[i], sd.kn, def_.fricd, r, fn, dt);
  p.f[i] += res.force;
  p.t[i] += torque + res.t_roll;
  return res;
}

Status DeSurfaceCoupling::add_forces(Simulation& dem, fem::Structure& fem) {
  Particles& p = dem.particles_for_coupling();
  const double t = dem.time(), dt = dem.dt();
  for (SurfaceForce& f : part_force_) f.force = {};
  contacts_ = 0;
  if (t < def_.birth || t > def_.death || (seg_node_.empty() && shapes_.empty())) return Status::Ok;
  try {
    if (dem.layout_changes() != seen_layout_) {  // the DEM reordered, removed or added spheres
      const std::vector<uint32_t>* map = nullptr;
      size_t old_size = 0;
      if (searches_ > 0 && dem.layout_map(seen_layout_, map, old_size)) {
        remap_candidates(p, fem, *map, old_size);
      } else {
        refresh_coupled(p);
        steps_since_search_ = def_.bsort;  // search again for the new order
      }
      seen_layout_ = dem.layout_changes();
    }
    // How far anything may have moved since the last search.
    double vs2 = 0.0, vn2 = 0.0;
    for (uint32_t i : coupled_) vs2 = std::max(vs2, norm2(p.v[i]));
    const std::vector<Vec3>& vel = fem.velocities();
    for (uint32_t a : surface_nodes_) vn2 = std::max(vn2, norm2(vel[a]));
    moved_spheres_ += dt * std::sqrt(vs2);
    moved_nodes_ += dt * std::sqrt(vn2);
    ++steps_since_search_;
    if (searches_ == 0 || steps_since_search_ >= def_.bsort ||
        std::max(moved_spheres_, moved_nodes_) > 0.5 * margin_)
      search(p, fem);
  } catch (const std::exception& e) {  // bad_alloc in the search: the step still never throws
    error_ = std::string("DE-to-surface coupling search failed: ") + e.what();
    return Status::OutOfMemory;
  }

  const fem::Model& fm = fem.model();
  const std::vector<Vec3>& xn = fem.positions();
  const std::vector<Vec3>& vnode = fem.velocities();
  std::vector<Vec3>& fext = fem.external_force();
  std::vector<Vec3>& mext = fem.external_moment();
  const Vec3 belt{curve_at(fm, def_.lcvx, t), curve_at(fm, def_.lcvy, t), curve_at(fm, def_.lcvz, t)};
  const std::vector<Vec3>& wnode = fem.angular_velocities();
  double power = 0.0;  // of the forces put on the structure, for its energy balance
  next_history_.clear();
  for (size_t k = 0; k < coupled_.size(); ++k) {
    const uint32_t i = coupled_[k];
    const Vec3 xc = p.x[i];
    const double r = p.radius[i];
    // The candidates' closest points, nearest first.
    scratch_.clear();
    scratch_seg_.clear();
    for (uint32_t c = cand_.start[k]; c < cand_.start[k + 1]; ++c) {
      const uint32_t s = cand_.segment[c];
      const std::array<int32_t, 4>& nd = seg_node_[s];
      const std::array<Vec3, 4> xs{xn[static_cast<size_t>(nd[0])], xn[static_cast<size_t>(nd[1])],
                                   xn[static_cast<size_t>(nd[2])], xn[static_cast<size_t>(nd[3])]};
      // Cheap rejections before the exact closest point: the segment's box,
      // grown by the contact reach, must hold the centre; a triangle's plane
      // must pass within reach.
      const double reach = r + seg_half_t_[s];
      const bool triangle = nd[2] == nd[3];
      bool apart = false;
      for (int ax = 0; ax < 3 && !apart; ++ax) {
        const double lo = std::min({xs[0][ax], xs[1][ax], xs[2][ax], xs[3][ax]});
        const double hi = std::max({xs[0][ax], xs[1][ax], xs[2][ax], xs[3][ax]});
        apart = xc[ax] < lo - reach || xc[ax] > hi + reach;
      }
      if (apart) continue;
      if (triangle) {
        const Vec3 nrm = cross(xs[1] - xs[0], xs[2] - xs[0]);
        const double nn = norm2(nrm);
        const double height = dot(xc - xs[0], nrm);  // |nrm| times the height
        if (height * height >= reach * reach * nn) continue;
        // Outside an edge by s (in the plane), the point is at least
        // sqrt(h^2 + s^2) away: reject without the exact closest point when
        // that passes the reach (no square roots: both sides scaled by
        // |nrm|^2 |m|^2, m the edge's in-plane outward normal times |nrm| |e|).
        const double in_plane2 = reach * reach * nn - height * height;  // (reach^2 - h^2) |nrm|^2
        bool outside = false;
        for (int e = 0; e < 3 && !outside; ++e) {
          const Vec3& p0 = xs[static_cast<size_t>(e)];
          const Vec3 m =
              cross(xs[static_cast<size_t>((e + 1) % 3)] - p0, nrm);  // outward for a right-handed triangle
          const double sd = dot(xc - p0, m);                          // s |m|
          outside = sd > 0.0 && sd * sd * nn >= in_plane2 * norm2(m);
        }
        if (outside) continue;
      }
      const ClosestPoint cp = closest_point_segment(xc, xs, triangle);
      if (cp.distance >= reach) continue;
      scratch_.push_back(cp);
      scratch_seg_.push_back(s);
    }
    if (scratch_.empty()) continue;
    order_.resize(scratch_.size());
    for (uint32_t q = 0; q < order_.size(); ++q) order_[q] = q;
    std::sort(order_.begin(), order_.end(), [&](uint32_t a, uint32_t b) {
      return scratch_[a].distance < scratch_[b].distance ||
             (scratch_[a].distance == scratch_[b].distance && scratch_seg_[a] < scratch_seg_[b]);
    });
    // History of this sphere: records [h0, h1) of the sorted old list.
    const int64_t id = p.id[i];
    const auto h0 = std::lower_bound(history_.begin(), history_.end(), id,
                                     [](const History& h, int64_t v) { return h.id < v; });
    auto h1 = h0;
    while (h1 != history_.end() && h1->id == id) ++h1;
    accepted_.clear();
    for (uint32_t q : order_) {
      const ClosestPoint& cp = scratch_[q];
      bool duplicate = false;
      for (uint32_t q2 : accepted_)
        duplicate = duplicate || same_patch(scratch_[q2], cp, kSamePointTolerance * r, kSamePatchCos);
      if (duplicate) continue;
      accepted_.push_back(q);
      const uint32_t s = scratch_seg_[q];
      const std::array<int32_t, 4>& nd = seg_node_[s];
      const int nodes = nd[2] == nd[3] ? 3 : 4;
      const Vec3 n = cp.normal;
      const double h = seg_half_t_[s];
      const double overlap = r + h - cp.distance;
      const double lever = cp.distance - h;  // centre to the surface the sphere touches
      // The surface's velocity at the point.
      Vec3 v_surface;
      for (int c = 0; c < nodes; ++c)
        v_surface +=
            cp.weight[static_cast<size_t>(c)] * vnode[static_cast<size_t>(nd[static_cast<size_t>(c)])];
      // The dashpots see the reduced mass of the sphere and the surface at the
      // point (1/m_s = sum of w^2 / m over its free nodes): sized by the
      // sphere alone they overdamp light membrane nodes past the explicit
      // limit. A rigid or fixed surface is infinitely heavy.
      double inv_surface = 0.0;
      for (int c = 0; c < nodes; ++c)
        inv_surface += cp.weight[static_cast<size_t>(c)] * cp.weight[static_cast<size_t>(c)] *
                       node_inv_mass_[static_cast<size_t>(nd[static_cast<size_t>(c)])];
      const ContactResult res =
          contact_law(p, i, {n, overlap, lever, v_surface, inv_surface, seg_part_[s]}, belt, dt, h0, h1);
      const Vec3& force = res.force;
      const Vec3& t_roll = res.t_roll;
      const double fn = dot(force, n);
      const Vec3& shear = res.shear;
      const Vec3& roll = res.roll;
      // The reaction on the segment's nodes, by the weights of the contact
      // point; the moment the mid-plane point misses (the thickness offset of
      // the friction force, the rolling resistance) goes to the nodes' moments.
      const Vec3 moment = -(h * cross(n, force - fn * n) + t_roll);
      for (int c = 0; c < nodes; ++c) {
        const size_t node = static_cast<size_t>(nd[static_cast<size_t>(c)]);
        const double w = cp.weight[static_cast<size_t>(c)];
        fext[node] -= w * force;
        mext[node] += w * moment;
        power -= w * (dot(force, vnode[node]) - dot(moment, wnode[node]));
      }
      part_force_[static_cast<size_t>(surface_of_part_[static_cast<size_t>(seg_part_[s])])].force -= force;
      next_history_.push_back({id, n, shear, roll});
      ++contacts_;
    }
  }
  // Rigid shapes, in their pose of this step.
  for (const ShapeRef& sr : shapes_) {
    const fem::RigidBody& body = fem.rigid_bodies()[sr.body];
    const Vec3 bc = body.centre();
    ConvexShape shape = sr.shape;
    shape.centre = body.point(sr.offset);
    const Vec3 ex = body.point(sr.ex) - bc, ey = body.point(sr.ey) - bc, ez = body.point(sr.ez) - bc;
    shape.rotation = {Vec3{ex.x, ey.x, ez.x}, Vec3{ex.y, ey.y, ez.y}, Vec3{ex.z, ey.z, ez.z}};
    const Vec3 vb = body.velocity(), wb = body.angular_velocity();
    SurfaceForce& on_part = part_force_[static_cast<size_t>(surface_of_part_[static_cast<size_t>(sr.part)])];
    for (uint32_t i : coupled_) {
      const double r = p.radius[i];
      const double reach = r + sr.bound;
      if (norm2(p.x[i] - shape.centre) >= reach * reach) continue;
      const ShapeContact c = sphere_shape_contact(p.x[i], r, shape);
      if (!c.touching) continue;
      const Vec3 v_surface = vb + cross(wb, c.point - bc);
      const int64_t id = p.id[i];
      const auto h0 = std::lower_bound(history_.begin(), history_.end(), id,
                                       [](const History& h, int64_t v) { return h.id < v; });
      auto h1 = h0;
      while (h1 != history_.end() && h1->id == id) ++h1;
      const ContactResult res =
          contact_law(p, i, {c.normal, c.depth, r - c.depth, v_surface, 0.0, sr.part}, belt, dt, h0, h1);
      // The reaction at the contact point, carried to the body through one
      // of its nodes with the moment that moves it there; the rolling
      // resistance's reaction as a moment.
      fext[sr.node] -= res.force;
      mext[sr.node] += cross(c.point - xn[sr.node], -res.force) - res.t_roll;
      power -= dot(res.force, v_surface) + dot(res.t_roll, wb);
      on_part.force -= res.force;
      next_history_.push_back({id, c.normal, res.shear, res.roll});
      ++contacts_;
    }
  }
  // The new history, by sphere id for the lookups of the next call.
  std::sort(next_history_.begin(), next_history_.end(),
            [](const History& x, const History& y) { return x.id < y.id; });
  history_.swap(next_history_);
  fem.add_external_work(0.5 * dt * power);
  return Status::Ok;
}

}  // namespace demfem::coupling
