#include "demfem/coupling/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "demfem/core/law/normal_linear.hpp"

namespace demfem::coupling {

DeSurfaceCoupling::DeSurfaceCoupling(CouplingDefinition def, Simulation& dem, const fem::Structure& fem,
                                     BroadPhaseKind broad_phase)
    : def_(std::move(def)), broad_(make_broad_phase(broad_phase)) {
  const fem::Model& fm = fem.model();
  const Model& dm = dem.model();
  const std::string what = "*DEFINE_DE_TO_SURFACE_COUPLING " + std::to_string(def_.surfid);
  if (def_.bsort <= 0) def_.bsort = 100;
  if (FieldCheck e = def_.check()) throw Error(Status::InvalidInput, what + ": " + e->field + " " + e->rule);
  std::sort(def_.spheres.begin(), def_.spheres.end());
  std::sort(def_.sphere_parts.begin(), def_.sphere_parts.end());
  for (int c : {def_.lcvx, def_.lcvy, def_.lcvz})
    if (!fem.loading().has_curve(c))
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
  node_speed_.assign(fem.nodes(), 0.0);
  surface_heavy_ = surface_anchored_ = true;
  for (uint32_t a : surface_nodes_) {
    surface_heavy_ = surface_heavy_ && node_inv_mass_[a] == 0.0;
    surface_anchored_ = surface_anchored_ && fem.node_anchored(a);
  }
  contact_inv_mass_.resize(fem.nodes());
  for (size_t i = 0; i < fem.nodes(); ++i) contact_inv_mass_[i] = fem.contact_inverse_mass(i);
  // The contact models: the sphere's material against the segment's, with
  // the coupling's coefficients. DAMP is a fraction of critical damping
  // (LS-DYNA), with the Hertz law on the tangent stiffness.
  law_ = dm.de.law;
  normk_ = dm.de.normk * def_.sfp;
  const size_t fparts = fm.parts.size();
  PairCoefficients c;
  c.fric = def_.frics;
  c.fricr = def_.fricd;
  c.ndamp = c.tdamp = def_.damp;
  c.beta = damping_ratio_beta(def_.damp);
  for (const Part& dp : dm.parts) {
    const Material& ms = dm.materials[static_cast<size_t>(dp.material)];
    bulk_.push_back(ms.bulk_modulus());
    for (size_t b = 0; b < fparts; ++b) {
      const fem::Material& mf = fm.materials[static_cast<size_t>(fm.parts[b].material)];
      models_.push_back(make_contact_model(
          c, dm.de.normk, dm.de.sheark, law::hertz_y_eff(ms.youngs, ms.poisson, mf.youngs, mf.poisson),
          law::hertz_g_eff(ms.youngs, ms.poisson, mf.youngs, mf.poisson), def_.sfp));
    }
  }
  options_.tangential = def_.frics > 0.0;
  options_.rolling = def_.fricd > 0.0;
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
  double inv_node = 0.0;  // of the lightest node of the surface (a rigid body's: a bound)
  for (const std::array<int32_t, 4>& nd : seg_node_)
    for (int32_t a : nd) inv_node = std::max(inv_node, contact_inv_mass_[static_cast<size_t>(a)]);
  if (!(inv_node > 0.0)) return std::numeric_limits<double>::infinity();
  const Particles& p = dem.particles();
  double omega2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!coupled(p, i)) continue;
    const double r = p.radius[i];
    const int a = p.part[i];
    // The contact springs as the law has them (SFP folded in).
    double k = 0.0;
    if (law_ == NormalLaw::Hertz) {
      double y_max = 0.0;  // the stiffest surface part against this sphere
      for (size_t b = 0; b < surface_of_part_.size(); ++b)
        if (surface_of_part_[b] >= 0)
          y_max =
              std::max(y_max, models_[static_cast<size_t>(a) * surface_of_part_.size() + b].hertz.kn_coef);
      k = 1.5 * y_max * std::sqrt(r * 0.05 * r);  // tangent 2 Y* sqrt(R d) = 1.5 kn_coef sqrt(R d)
    } else {
      k = law::linear_stiffness(bulk_[static_cast<size_t>(a)] * r, std::numeric_limits<double>::infinity(),
                                normk_);
    }
    omega2 = std::max(omega2, k * (p.inv_mass[i] + inv_node));
  }
  if (!(omega2 > 0.0)) return std::numeric_limits<double>::infinity();
  const double z = def_.damp;
  return dem.time_control().tssfac * 0.5 * 2.0 * (std::sqrt(1.0 + z * z) - z) / std::sqrt(omega2);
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

void DeSurfaceCoupling::list_active() {
  sphere_clear_.assign(coupled_.size(), -std::numeric_limits<double>::infinity());
  active_.clear();
  for (size_t k = 0; k < coupled_.size(); ++k)
    if (cand_.start[k + 1] > cand_.start[k]) active_.push_back(static_cast<uint32_t>(k));
}

void DeSurfaceCoupling::add_local_motion(const Particles& p, const fem::Structure& fem, double dt,
                                         bool surface_still) {
  double* __restrict moved = sphere_moved_.data();
  const Vec3* __restrict v = p.v.data();
  if (coupled_.size() == p.size()) {  // every sphere coupled (ascending: k is i): a loop GCC vectorizes
    for (size_t k = 0; k < coupled_.size(); ++k) moved[k] += dt * norm(v[k]);
  } else {
    for (size_t k = 0; k < coupled_.size(); ++k) moved[k] += dt * norm(v[coupled_[k]]);
  }
  if (surface_still) return;  // no node moves: no segment's bound grows
  // A segment's points are convex combinations of its nodes: none moves
  // further than its fastest node.
  const std::vector<Vec3>& vel = fem.velocities();
  for (uint32_t a : surface_nodes_) node_speed_[a] = norm(vel[a]);
  for (size_t s = 0; s < seg_node_.size(); ++s) {
    const std::array<int32_t, 4>& nd = seg_node_[s];
    seg_moved_[s] +=
        dt * std::max({node_speed_[static_cast<size_t>(nd[0])], node_speed_[static_cast<size_t>(nd[1])],
                       node_speed_[static_cast<size_t>(nd[2])], node_speed_[static_cast<size_t>(nd[3])]});
  }
}

double DeSurfaceCoupling::gap(size_t k, uint32_t sg, const std::vector<Vec3>& x) const {
  const std::array<int32_t, 4>& nd = seg_node_[sg];
  const std::array<Vec3, 4> xs{x[static_cast<size_t>(nd[0])], x[static_cast<size_t>(nd[1])],
                               x[static_cast<size_t>(nd[2])], x[static_cast<size_t>(nd[3])]};
  return closest_point_segment(centre_[k], xs, nd[2] == nd[3]).distance - (radius_[k] + seg_half_t_[sg]);
}

void DeSurfaceCoupling::remap_candidates(const Particles& p, const fem::Structure& fem,
                                         const std::vector<uint32_t>& map, size_t old_size) {
  old_coupled_.assign(coupled_.begin(), coupled_.end());
  refresh_coupled(p);
  remapped_.start.assign(coupled_.size() + 1, 0);
  remapped_.segment.clear();
  remapped_clear_.clear();
  fresh_.clear();
  remapped_moved_.assign(coupled_.size(), 0.0);  // a fresh sphere's own bound starts at 0
  for (size_t k = 0; k < coupled_.size(); ++k) {
    remapped_.start[k] = static_cast<uint32_t>(remapped_.segment.size());
    const uint32_t o = map.empty() ? coupled_[k] : map[coupled_[k]];
    const auto it =
        o < old_size ? std::lower_bound(old_coupled_.begin(), old_coupled_.end(), o) : old_coupled_.end();
    if (it != old_coupled_.end() && *it == o) {
      const size_t j = static_cast<size_t>(it - old_coupled_.begin());
      remapped_moved_[k] = sphere_moved_[j];
      remapped_.segment.insert(remapped_.segment.end(), cand_.segment.begin() + cand_.start[j],
                               cand_.segment.begin() + cand_.start[j + 1]);
      remapped_clear_.insert(remapped_clear_.end(), cand_clear_.begin() + cand_.start[j],
                             cand_clear_.begin() + cand_.start[j + 1]);
    } else {
      fresh_.push_back(static_cast<uint32_t>(k));  // injected (or newly coupled): its own search below
    }
  }
  remapped_.start[coupled_.size()] = static_cast<uint32_t>(remapped_.segment.size());
  std::swap(cand_, remapped_);
  std::swap(cand_clear_, remapped_clear_);
  std::swap(sphere_moved_, remapped_moved_);
  for (size_t k = 0; k < coupled_.size(); ++k) {
    centre_[k] = p.x[coupled_[k]];
    radius_[k] = p.radius[coupled_[k]];
  }
  query_fresh(fem, true);
}

void DeSurfaceCoupling::query_fresh(const fem::Structure& fem, bool rows_changed) {
  if (fresh_.empty()) {
    if (rows_changed) list_active();
    return;
  }
  // The spheres of fresh_ against the segment boxes of the last search,
  // inflated by how far any node may have moved since: every segment now
  // within the margin of such a sphere is found, and the exact gaps keep
  // those within it. Each starts its own displacement bound here.
  fresh_centre_.resize(fresh_.size());
  fresh_radius_.resize(fresh_.size());
  for (size_t f = 0; f < fresh_.size(); ++f) {
    fresh_centre_[f] = centre_[fresh_[f]];
    fresh_radius_[f] = radius_[fresh_[f]];
    sphere_moved_[fresh_[f]] = 0.0;
    if (fresh_[f] < sphere_clear_.size()) sphere_clear_[fresh_[f]] = -std::numeric_limits<double>::infinity();
  }
  broad_->query(fresh_centre_.data(), fresh_radius_.data(), fresh_.size(), margin_ + moved_nodes_,
                fresh_cand_);
  const std::vector<Vec3>& x = fem.positions();
  // The fresh spheres' pruned candidates, staged.
  staged_.start.assign(fresh_.size() + 1, 0);
  staged_.segment.clear();
  staged_clear_.clear();
  bool same_rows = true;
  for (size_t f = 0; f < fresh_.size(); ++f) {
    const uint32_t k = fresh_[f];
    staged_.start[f] = static_cast<uint32_t>(staged_.segment.size());
    for (uint32_t q = fresh_cand_.start[f]; q < fresh_cand_.start[f + 1]; ++q) {
      const uint32_t sg = fresh_cand_.segment[q];
      if (const double g = gap(k, sg, x); g < margin_) {
        staged_.segment.push_back(sg);
        staged_clear_.push_back(moved_everywhere_ + seg_moved_[sg] + g);
      }
    }
    const uint32_t n_new = static_cast<uint32_t>(staged_.segment.size()) - staged_.start[f];
    same_rows = same_rows && n_new == cand_.start[k + 1] - cand_.start[k] &&
                std::equal(staged_.segment.begin() + staged_.start[f], staged_.segment.end(),
                           cand_.segment.begin() + cand_.start[k]);
  }
  staged_.start[fresh_.size()] = static_cast<uint32_t>(staged_.segment.size());
  if (same_rows) {
    // The usual case (a sphere falling clear of the surface, one sliding
    // along it): the same candidates with new clearances, in place.
    for (size_t f = 0; f < fresh_.size(); ++f)
      std::copy(staged_clear_.begin() + staged_.start[f], staged_clear_.begin() + staged_.start[f + 1],
                cand_clear_.begin() + cand_.start[fresh_[f]]);
    if (rows_changed) list_active();
    return;
  }
  // Merge: rebuild the rows with the fresh spheres' staged rows in place.
  remapped_.start.assign(coupled_.size() + 1, 0);
  remapped_.segment.clear();
  remapped_clear_.clear();
  size_t f = 0;
  for (size_t k = 0; k < coupled_.size(); ++k) {
    remapped_.start[k] = static_cast<uint32_t>(remapped_.segment.size());
    const bool fresh = f < fresh_.size() && fresh_[f] == k;
    const Candidates& from = fresh ? staged_ : cand_;
    const std::vector<double>& clear = fresh ? staged_clear_ : cand_clear_;
    const size_t row = fresh ? f++ : k;
    remapped_.segment.insert(remapped_.segment.end(), from.segment.begin() + from.start[row],
                             from.segment.begin() + from.start[row + 1]);
    remapped_clear_.insert(remapped_clear_.end(), clear.begin() + from.start[row],
                           clear.begin() + from.start[row + 1]);
  }
  remapped_.start[coupled_.size()] = static_cast<uint32_t>(remapped_.segment.size());
  std::swap(cand_, remapped_);
  std::swap(cand_clear_, remapped_clear_);
  list_active();
}

void DeSurfaceCoupling::requery_moved(const Particles& p, const fem::Structure& fem) {
  fresh_.clear();
  const double limit = 0.5 * margin_;
  for (size_t k = 0; k < coupled_.size(); ++k)
    if (sphere_moved_[k] > limit) fresh_.push_back(static_cast<uint32_t>(k));
  if (fresh_.empty()) return;
  for (const uint32_t k : fresh_) {
    centre_[k] = p.x[coupled_[k]];
    radius_[k] = p.radius[coupled_[k]];
  }
  query_fresh(fem, false);
  requeries_ += static_cast<int64_t>(fresh_.size());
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
  // Each kept candidate's gap starts its clearance (moved() is 0 from here).
  size_t kept = 0;
  std::vector<uint32_t>& seg = cand_.segment;
  cand_clear_.resize(seg.size());
  for (size_t k = 0; k < coupled_.size(); ++k) {
    const uint32_t first = cand_.start[k], last = cand_.start[k + 1];
    cand_.start[k] = static_cast<uint32_t>(kept);
    for (uint32_t c = first; c < last; ++c)
      if (const double g = gap(k, seg[c], x); g < margin_) {
        cand_clear_[kept] = g;
        seg[kept++] = seg[c];
      }
  }
  cand_.start[coupled_.size()] = static_cast<uint32_t>(kept);
  seg.resize(kept);
  cand_clear_.resize(kept);
  moved_spheres_ = moved_nodes_ = moved_everywhere_ = 0.0;
  sphere_moved_.assign(coupled_.size(), 0.0);
  seg_moved_.assign(seg_node_.size(), 0.0);
  list_active();
  steps_since_search_ = 0;
  ++searches_;
}

Status DeSurfaceCoupling::update_candidates(Simulation& dem, const fem::Structure& fem) {
  const Particles& p = dem.particles();
  const double dt = dem.dt();
  try {
    bool order_changed = false;
    if (dem.layout_changes() != seen_layout_) {  // the DEM reordered, removed or added spheres
      const std::vector<uint32_t>* map = nullptr;
      size_t old_size = 0;
      if (searches_ > 0 && dem.layout_map(seen_layout_, map, old_size)) {
        remap_candidates(p, fem, *map, old_size);
      } else {
        refresh_coupled(p);
        order_changed = true;  // search again for the new order
      }
      rekey_history(p);
      seen_layout_ = dem.layout_changes();
    }
    // How far the surface may have moved since the last search (its
    // fastest node); each sphere keeps its own bound (add_local_motion).
    double vn2 = 0.0;
    const std::vector<Vec3>& vel = fem.velocities();
    for (uint32_t a : surface_nodes_) vn2 = std::max(vn2, norm2(vel[a]));
    moved_nodes_ += dt * std::sqrt(vn2);
    surface_still_ = vn2 == 0.0;
    if (surface_still_) {
      const std::vector<Vec3>& spin = fem.angular_velocities();
      for (uint32_t a : surface_nodes_) surface_still_ = surface_still_ && norm2(spin[a]) == 0.0;
    }
    ++steps_since_search_;
    // A segment left out of a sphere's candidates was a margin away when
    // the sphere was last looked up: the list holds while the sphere's own
    // bound and the surface's (with any growth of the radii) stay under half
    // of it each. The surface past its half: every sphere searched again;
    // a sphere past its own: that sphere alone, so that the fastest sphere
    // (one falling out of a hopper) does not search the slow bulk again.
    // Every BSORT steps a surface that has moved at all is searched again
    // (its bound reset, the clearances tightened); a still one (fixed, or
    // an anchored rigid part: a hopper's wall, a box's floor) never needs
    // it: its candidates hold until a sphere moves, and a sphere that moves
    // is looked up alone.
    const bool bsort_due = steps_since_search_ >= def_.bsort && moved_nodes_ > 0.0;
    if (searches_ == 0 || order_changed || bsort_due || moved_nodes_ + moved_spheres_ > 0.5 * margin_) {
      search(p, fem);
    } else {
      add_local_motion(p, fem, dt, vn2 == 0.0);
      requery_moved(p, fem);
    }
  } catch (const std::exception& e) {  // bad_alloc in the search: the step still never throws
    error_ = std::string("DE-to-surface coupling search failed: ") + e.what();
    return Status::OutOfMemory;
  }
  return Status::Ok;
}

}  // namespace demfem::coupling

namespace demfem::coupling {

void DeSurfaceCoupling::restored() {
  if (!boxes_.empty()) broad_->set_segments(boxes_);
  centre_.resize(coupled_.size());
  radius_.resize(coupled_.size());
  list_active();
}

}  // namespace demfem::coupling
