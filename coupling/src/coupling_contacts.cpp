// One step of a DE-to-surface coupling: per coupled sphere, its contacts
// with the candidate segments (one per smooth patch) and with the rigid
// shapes, each through the pair's ContactModel, and the reactions on the
// FE nodes.
#include <algorithm>
#include <cmath>
#include <limits>

#include "demfem/coupling/coupling.hpp"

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
// A gap bound from triangle_gap_bound carries the rounding of its roots and
// products: the clearance it gives is shortened by this fraction of the reach.
constexpr double kBoundRounding = 1e-9;

double curve_at(const Loading& l, int curve, double t) { return l.curve_value(curve, t, 0.0); }

// A lower bound of the distance from the point xc to the triangle a-b-c
// less `reach`, when cheap tests before the exact closest point show the
// triangle beyond the reach: its plane further than reach, or the point
// outside an edge by s (in the plane) with sqrt(h^2 + s^2) past the reach
// (the tests without square roots: both sides scaled by |nrm|^2 |m|^2, m the
// edge's in-plane outward normal times |nrm| |e|; the roots only for the
// bound of a triangle found beyond). 0 when the tests cannot tell (maybe
// within reach).
double triangle_gap_bound(const Vec3& xc, const Vec3& a, const Vec3& b, const Vec3& c, double reach) {
  const Vec3 nrm = cross(b - a, c - a);
  const double nn = norm2(nrm);
  const double height = dot(xc - a, nrm);  // |nrm| times the height
  if (height * height >= reach * reach * nn) return std::fabs(height) / std::sqrt(nn) - reach;
  const double in_plane2 = reach * reach * nn - height * height;  // (reach^2 - h^2) |nrm|^2
  const Vec3* v[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const Vec3& p0 = *v[e];
    const Vec3 m = cross(*v[(e + 1) % 3] - p0, nrm);  // outward for a right-handed triangle
    const double sd = dot(xc - p0, m);                // s |m|
    const double mm = norm2(m);
    if (sd > 0.0 && sd * sd * nn >= in_plane2 * mm)
      return std::sqrt(height * height / nn + sd * sd / mm) - reach;
  }
  return 0.0;
}

}  // namespace

std::pair<DeSurfaceCoupling::HistoryIt, DeSurfaceCoupling::HistoryIt> DeSurfaceCoupling::history_of(
    uint32_t k, size_t& cursor) const {
  while (cursor < history_.size() && history_[cursor].k < k) ++cursor;
  size_t end = cursor;
  while (end < history_.size() && history_[end].k == k) ++end;
  return {history_.begin() + static_cast<std::ptrdiff_t>(cursor),
          history_.begin() + static_cast<std::ptrdiff_t>(end)};
}

void DeSurfaceCoupling::rekey_history(const Particles& p) {
  id_to_k_.resize(coupled_.size());
  for (size_t k = 0; k < coupled_.size(); ++k) id_to_k_[k] = {p.id[coupled_[k]], static_cast<uint32_t>(k)};
  std::sort(id_to_k_.begin(), id_to_k_.end());
  size_t kept = 0;
  for (const History& h : history_) {
    const auto it = std::lower_bound(id_to_k_.begin(), id_to_k_.end(), std::make_pair(h.id, uint32_t{0}));
    if (it == id_to_k_.end() || it->first != h.id) continue;  // removed, or no longer coupled
    history_[kept] = h;
    history_[kept++].k = it->second;
  }
  history_.resize(kept);
  std::stable_sort(history_.begin(), history_.end(),
                   [](const History& x, const History& y) { return x.k < y.k; });
}

template <NormalLaw L>
DeSurfaceCoupling::ContactResult DeSurfaceCoupling::contact_law(Particles& p, uint32_t i,
                                                                const ContactKinematics& k, const Vec3& belt,
                                                                double dt, HistoryIt h0, HistoryIt h1) const {
  const Vec3& n = k.n;
  const double r = p.radius[i];
  const Vec3 vrel = p.v[i] - k.v_surface;
  const size_t a = static_cast<size_t>(p.part[i]);
  // The surface is a partner of infinite radius, of the inverse mass it
  // has at the point.
  ContactInput in;
  in.n = n;
  in.overlap = k.overlap;
  in.r_eff = r;
  in.m_eff = 1.0 / (p.inv_mass[i] + k.inv_mass_surface);
  in.vn = dot(vrel, n);
  in.r_i = r;
  in.r_j = std::numeric_limits<double>::infinity();
  in.kr_i = bulk_[a] * r;
  in.kr_j = std::numeric_limits<double>::infinity();
  // The belt's transport velocity counts in the slip (tangentially only: the
  // surface itself does not move with it).
  const Vec3 belt_t = belt - dot(belt, n) * n;
  const Vec3 vt = vrel - in.vn * n - belt_t - k.lever * cross(p.w[i], n);
  in.w_rel = p.w[i];
  ContactResult res;
  // The old contact nearest in direction gives its springs and its normal
  // velocity; none: this is the contact's first step (the linear dashpot's
  // onset, law/dashpot_step.hpp; surfaces get no exit impulse yet).
  double best = kHistoryCos;
  in.first = true;
  for (auto it = h0; it != h1; ++it)
    if (dot(it->normal, n) > best) {
      best = dot(it->normal, n);
      res.shear = it->shear;
      res.roll = it->roll;
      in.vn_prev = it->vn;
      in.first = false;
    }
  const ContactModel& m = models_[a * surface_of_part_.size() + static_cast<size_t>(k.fem_part)];
  double twist_off = 0.0;  // a coupling has no twisting resistance
  const ContactForces c = evaluate<L>(
      m, options_, in, [&] { return vt; }, &res.shear, &res.roll, &twist_off, 0, dt, true);
  res.force = c.force;
  res.vn = in.vn;
  res.energy = c.energy_n + c.energy_t;
  res.belt_power = dot(c.force, belt_t);
  res.t_roll = c.m_roll;
  Vec3 torque;
  if (options_.tangential) torque -= k.lever * cross(n, c.ft);
  p.f[i] += res.force;
  p.t[i] += torque + res.t_roll;
  return res;
}

bool DeSurfaceCoupling::closest_candidates(size_t k, const Vec3& xc, double r, const std::vector<Vec3>& xn) {
  scratch_.clear();
  scratch_seg_.clear();
  const double sphere_moved = sphere_moved_[k] + moved_everywhere_;
  // The least clearance left (a candidate within reach, or one whose gap
  // is not known: none), for the skip of the next steps.
  double least = std::numeric_limits<double>::infinity();
  for (uint32_t c = cand_.start[k]; c < cand_.start[k + 1]; ++c) {
    const uint32_t s = cand_.segment[c];
    // Still clear: its gap at the last exact distance exceeds the sphere's
    // and the segment's motion since.
    const double now = sphere_moved + seg_moved_[s];
    if (now < cand_clear_[c]) {
      least = std::min(least, cand_clear_[c]);
      continue;
    }
    least = std::min(least, now);  // until a gap is known below
    const std::array<int32_t, 4>& nd = seg_node_[s];
    const std::array<Vec3, 4> xs{xn[static_cast<size_t>(nd[0])], xn[static_cast<size_t>(nd[1])],
                                 xn[static_cast<size_t>(nd[2])], xn[static_cast<size_t>(nd[3])]};
    // Cheap rejections before the exact closest point: the segment's box,
    // grown by the contact reach, must hold the centre; its triangles must
    // pass within reach.
    const double reach = r + seg_half_t_[s];
    const bool triangle = nd[2] == nd[3];
    // The centre's distance outside the segment's box along an axis (the
    // first past the reach): a lower bound of its distance to the segment.
    double outside = 0.0;
    for (int ax = 0; ax < 3 && !(outside > reach); ++ax) {
      const double lo = std::min({xs[0][ax], xs[1][ax], xs[2][ax], xs[3][ax]});
      const double hi = std::max({xs[0][ax], xs[1][ax], xs[2][ax], xs[3][ax]});
      outside = std::max({outside, lo - xc[ax], xc[ax] - hi});
    }
    if (outside > reach) {
      // clear until the motion closes the gap to the box
      cand_clear_[c] = now + (outside - reach);
      least = std::min(least, cand_clear_[c]);
      continue;
    }
    // A quad is its two triangles 0-1-2 and 0-2-3 (closest_point_segment):
    // apart when both are. Apart, the candidate is clear until the motion
    // closes the bound of its gap (less a rounding margin).
    double beyond = triangle_gap_bound(xc, xs[0], xs[1], xs[2], reach);
    if (!triangle && beyond > 0.0)
      beyond = std::min(beyond, triangle_gap_bound(xc, xs[0], xs[2], xs[3], reach));
    if (beyond > 0.0) {
      cand_clear_[c] = now + (beyond - kBoundRounding * reach);
      least = std::min(least, cand_clear_[c]);
      continue;
    }
    const ClosestPoint cp = closest_point_segment(xc, xs, triangle);
    if (cp.distance >= reach) {
      cand_clear_[c] = now + (cp.distance - reach);  // clear again until the motion closes this gap
      least = std::min(least, cand_clear_[c]);
      continue;
    }
    scratch_.push_back(cp);
    scratch_seg_.push_back(s);
  }
  sphere_clear_[k] = least;
  if (scratch_.empty()) return false;
  // Nearest first (ties by segment: a total order, as the segments are
  // distinct). One to three points as a rule: an insertion sort.
  const auto before = [&](uint32_t a, uint32_t b) {
    return scratch_[a].distance < scratch_[b].distance ||
           (scratch_[a].distance == scratch_[b].distance && scratch_seg_[a] < scratch_seg_[b]);
  };
  order_.resize(scratch_.size());
  for (uint32_t q = 0; q < order_.size(); ++q) {
    uint32_t at = q;
    for (; at > 0 && before(q, order_[at - 1]); --at) order_[at] = order_[at - 1];
    order_[at] = q;
  }
  return true;
}

template <NormalLaw L>
void DeSurfaceCoupling::segment_contacts(Step& st) {
  Particles& p = st.p;
  const std::vector<Vec3>& xn = st.fem.positions();
  const std::vector<Vec3>& vnode = st.fem.velocities();
  const std::vector<Vec3>& wnode = st.fem.angular_velocities();
  std::vector<Vec3>& fext = st.fem.external_force();
  std::vector<Vec3>& mext = st.fem.external_moment();
  size_t cursor = 0;
  const bool still = surface_still_;
  // Any segment has moved at most moved_nodes_ since the last search.
  const double moved_all = moved_everywhere_ + moved_nodes_;
  // The spheres to look at: those whose candidates may no longer all be
  // clear by the last look (the others are not read). Listed first without
  // a branch (which of them moves is a coin toss), so that the loop below
  // can ask for the next ones' data before it needs them: the spheres it
  // reads are scattered over the DEM's arrays, each a wait on memory.
  visit_.resize(active_.size());
  size_t visits = 0;
  for (const uint32_t k : active_) {
    visit_[visits] = k;
    visits += !(sphere_moved_[k] + moved_all < sphere_clear_[k]);
  }
  constexpr size_t kAhead = 4;
  const auto ask = [&](uint32_t k) {
    const uint32_t i = coupled_[k];
    __builtin_prefetch(&p.x[i]);
    __builtin_prefetch(&p.v[i]);
    __builtin_prefetch(&p.w[i]);
    __builtin_prefetch(&p.f[i], 1);
    __builtin_prefetch(&p.t[i], 1);
    __builtin_prefetch(&p.radius[i]);
    __builtin_prefetch(&p.inv_mass[i]);
    __builtin_prefetch(&p.id[i]);
  };
  for (size_t v = 0; v < std::min(visits, kAhead); ++v) ask(visit_[v]);
  for (size_t v = 0; v < visits; ++v) {
    const uint32_t k = visit_[v];
    if (v + kAhead < visits) ask(visit_[v + kAhead]);
    const uint32_t i = coupled_[k];
    const double r = p.radius[i];
    if (!closest_candidates(k, p.x[i], r, xn)) continue;
    const int64_t id = p.id[i];
    const auto [h0, h1] = history_of(k, cursor);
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
      if (!still)
        for (int c = 0; c < nodes; ++c)
          v_surface +=
              cp.weight[static_cast<size_t>(c)] * vnode[static_cast<size_t>(nd[static_cast<size_t>(c)])];
      // The dashpots see the reduced mass of the sphere and the surface at the
      // point (1/m_s = sum of w^2 / m over its free nodes): sized by the
      // sphere alone they overdamp light membrane nodes past the explicit
      // limit. A rigid or fixed surface is infinitely heavy.
      double inv_surface = 0.0;
      if (!surface_heavy_)
        for (int c = 0; c < nodes; ++c)
          inv_surface += cp.weight[static_cast<size_t>(c)] * cp.weight[static_cast<size_t>(c)] *
                         node_inv_mass_[static_cast<size_t>(nd[static_cast<size_t>(c)])];
      const ContactResult res = contact_law<L>(
          p, i, {n, overlap, lever, v_surface, inv_surface, seg_part_[s]}, st.belt, st.dt, h0, h1);
      const Vec3& force = res.force;
      const double fn = dot(force, n);
      // The reaction on the segment's nodes, by the weights of the contact
      // point; the moment the mid-plane point misses (the thickness offset of
      // the friction force, the rolling resistance) goes to the nodes' moments.
      const Vec3 moment = -(h * cross(n, force - fn * n) + res.t_roll);
      for (int c = 0; c < nodes; ++c) {
        const size_t node = static_cast<size_t>(nd[static_cast<size_t>(c)]);
        const double w = cp.weight[static_cast<size_t>(c)];
        fext[node] -= w * force;
        mext[node] += w * moment;
        if (!still) st.power -= w * (dot(force, vnode[node]) - dot(moment, wnode[node]));
      }
      // Kept for the work of the next call, unless the surface never moves
      // (a triangle's unused fourth node and weight 0: a checkpoint's bytes
      // do not depend on what the memory held).
      if (!surface_anchored_) {
        const bool quad = nodes == 4;
        reactions_.push_back(
            {.node = {static_cast<uint32_t>(nd[0]), static_cast<uint32_t>(nd[1]),
                      static_cast<uint32_t>(nd[2]), quad ? static_cast<uint32_t>(nd[3]) : 0u},
             .weight = {cp.weight[0], cp.weight[1], cp.weight[2], quad ? cp.weight[3] : 0.0},
             .nodes = static_cast<uint32_t>(nodes),
             .force = force,
             .moment = moment});
      }
      elastic_energy_ += res.energy;
      st.belt_power += res.belt_power;
      if (record_points_) point_contacts_.push_back({i, force, -lever * n});
      part_force_[static_cast<size_t>(surface_of_part_[static_cast<size_t>(seg_part_[s])])].force -= force;
      next_history_.push_back({k, id, n, res.shear, res.roll, res.vn});
      note_overlap(id, seg_part_[s], overlap, r);
      ++contacts_;
    }
  }
}

template <NormalLaw L>
void DeSurfaceCoupling::shape_contacts(Step& st) {
  Particles& p = st.p;
  const std::vector<Vec3>& xn = st.fem.positions();
  std::vector<Vec3>& fext = st.fem.external_force();
  std::vector<Vec3>& mext = st.fem.external_moment();
  for (const ShapeRef& sr : shapes_) {
    // The shape in its pose of this step.
    const fem::RigidBody& body = st.fem.rigid_bodies()[sr.body];
    const Vec3 bc = body.centre();
    ConvexShape shape = sr.shape;
    shape.centre = body.point(sr.offset);
    const Vec3 ex = body.point(sr.ex) - bc, ey = body.point(sr.ey) - bc, ez = body.point(sr.ez) - bc;
    shape.rotation = {Vec3{ex.x, ey.x, ez.x}, Vec3{ex.y, ey.y, ez.y}, Vec3{ex.z, ey.z, ez.z}};
    const Vec3 vb = body.velocity(), wb = body.angular_velocity();
    SurfaceForce& on_part = part_force_[static_cast<size_t>(surface_of_part_[static_cast<size_t>(sr.part)])];
    size_t cursor = 0;
    for (uint32_t k = 0; k < coupled_.size(); ++k) {
      const uint32_t i = coupled_[k];
      const double r = p.radius[i];
      const double reach = r + sr.bound;
      if (norm2(p.x[i] - shape.centre) >= reach * reach) continue;
      const ShapeContact c = sphere_shape_contact(p.x[i], r, shape);
      if (!c.touching) continue;
      const Vec3 v_surface = vb + cross(wb, c.point - bc);
      const int64_t id = p.id[i];
      const auto [h0, h1] = history_of(k, cursor);
      const ContactResult res = contact_law<L>(
          p, i, {c.normal, c.depth, r - c.depth, v_surface, 0.0, sr.part}, st.belt, st.dt, h0, h1);
      // The reaction at the contact point, carried to the body through one
      // of its nodes with the moment that moves it there; the rolling
      // resistance's reaction as a moment.
      const Vec3 moment = cross(c.point - xn[sr.node], -res.force) - res.t_roll;
      fext[sr.node] -= res.force;
      mext[sr.node] += moment;
      st.power -= dot(res.force, v_surface) + dot(res.t_roll, wb);
      // (weight 1: -1 times the force is its negation, exactly)
      if (!surface_anchored_)
        reactions_.push_back({.node = {static_cast<uint32_t>(sr.node), 0, 0, 0},
                              .weight = {1.0, 0.0, 0.0, 0.0},
                              .nodes = 1,
                              .force = res.force,
                              .moment = moment});
      elastic_energy_ += res.energy;
      st.belt_power += res.belt_power;
      if (record_points_) point_contacts_.push_back({i, res.force, c.point - p.x[i]});
      on_part.force -= res.force;
      next_history_.push_back({k, id, c.normal, res.shear, res.roll, res.vn});
      note_overlap(id, sr.part, c.depth, r);
      ++contacts_;
    }
  }
}

void DeSurfaceCoupling::note_overlap(int64_t sphere, int32_t fem_part, double overlap, double r) {
  const double ratio = overlap / r;
  if (ratio > deep_fraction_) ++deep_contacts_;
  if (!(ratio > deepest_.ratio)) return;
  deepest_.id_i = sphere;
  deepest_.id_j = fem_part;  // an index here; World names the part
  deepest_.depth = overlap;
  deepest_.ratio = ratio;
}

void DeSurfaceCoupling::count_first_half_work(const fem::Structure& fem, double dt) {
  // The last call's forces drove the step just taken: the first half of
  // their work, with its velocities (the structure counted it the same way).
  // No step since (a host moved spheres): they were never applied.
  if (fem.steps() != reactions_fem_step_) {
    const std::vector<Vec3>& v = fem.velocities();
    const std::vector<Vec3>& w = fem.angular_velocities();
    double power = 0.0;
    for (const Reaction& r : reactions_)
      for (uint32_t c = 0; c < r.nodes; ++c) {
        const double wc = r.weight[c];
        // (the products as the contact put them on the node: the same bits)
        power += dot(-wc * r.force, v[r.node[c]]) + dot(wc * r.moment, w[r.node[c]]);
      }
    work_on_surface_ += 0.5 * dt * power;
    belt_work_ += 0.5 * dt * belt_power_;
  }
  reactions_.clear();
  reactions_fem_step_ = fem.steps();
  belt_power_ = 0.0;
}

Status DeSurfaceCoupling::add_forces(Simulation& dem, fem::Structure& fem) {
  const double t = dem.time(), dt = dem.dt();
  count_first_half_work(fem, dt);
  elastic_energy_ = 0.0;
  for (SurfaceForce& f : part_force_) f.force = {};
  point_contacts_.clear();
  contacts_ = 0;
  deepest_ = {};
  deep_contacts_ = 0;
  if (t < def_.birth || t > def_.death || (seg_node_.empty() && shapes_.empty())) return Status::Ok;
  if (const Status s = update_candidates(dem, fem); s != Status::Ok) return s;
  const Loading& fm = fem.loading();
  Step st{dem.particles_for_coupling(),
          fem,
          t,
          dt,
          {curve_at(fm, def_.lcvx, t), curve_at(fm, def_.lcvy, t), curve_at(fm, def_.lcvz, t)}};
  next_history_.clear();
  if (law_ == NormalLaw::Hertz) {
    segment_contacts<NormalLaw::Hertz>(st);
    shape_contacts<NormalLaw::Hertz>(st);
  } else {
    segment_contacts<NormalLaw::Linear>(st);
    shape_contacts<NormalLaw::Linear>(st);
  }
  // The new history by k for the lookups of the next call: the segments'
  // contacts came in ascending k, each shape's after them.
  const auto by_k = [](const History& x, const History& y) { return x.k < y.k; };
  if (!std::is_sorted(next_history_.begin(), next_history_.end(), by_k))
    std::stable_sort(next_history_.begin(), next_history_.end(), by_k);
  history_.swap(next_history_);
  fem.add_external_work(0.5 * dt * st.power);
  work_on_surface_ += 0.5 * dt * st.power;
  // The belt's work by the trapezoidal rule, as the forces': half now, half
  // at the next call.
  belt_power_ = st.belt_power;
  belt_work_ += 0.5 * dt * belt_power_;
  return Status::Ok;
}

}  // namespace demfem::coupling
