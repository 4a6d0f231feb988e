#include "demfem/core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <sstream>

#include "demfem/core/spatial_sort.hpp"
#include "demfem/core/time_step.hpp"

namespace demfem {
namespace {

std::string node(int64_t id) { return "node " + std::to_string(id); }

// x - x is 0 for a finite x and NaN for an inf or a NaN: a position that
// overflowed (x += dt v with dt v = inf) is caught with the velocities.
inline bool finite_fast(const Vec3& x) { return (x.x - x.x) + (x.y - x.y) + (x.z - x.z) == 0.0; }

}  // namespace

Simulation::Simulation(Model model, Particles particles, Loading loading, TimeControl time)
    : model_(std::move(model)), loading_(std::move(loading)), time_control_(time), p_(std::move(particles)) {
  validate();
  cp_ = ContactParameters::from(model_);
  rotations_ = cp_.options.tangential || cp_.options.rolling || cp_.options.twisting;
  for (size_t k = 0; k < model_.injections.size(); ++k) injectors_.emplace_back(model_, k, loading_);
  if (!model_.bonds.empty()) {
    bonds_.form(model_, p_);
    nl_.excluded = &bonds_.intact_pairs();
    rotations_ = true;  // bonds carry moments
  }
  double rmin = std::numeric_limits<double>::infinity(), rmax = 0.0;
  for (double r : p_.radius) {
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
  }
  // The lists and the step are sized for the spheres still to come, too.
  for (const Injection& in : model_.injections) {
    rmin = std::min(rmin, in.r_min);
    rmax = std::max(rmax, in.r_max);
  }
  if (p_.size() == 0 && model_.injections.empty()) rmin = rmax = 0.0;
  next_id_ = std::max<int64_t>(model_.first_injected_id, 1);
  for (int64_t id : p_.id) next_id_ = std::max(next_id_, id + 1);
  r_min_ = rmin;
  nl_.skin = model_.skin_fraction * 2.0 * rmin;
  nl_.extra_range = cp_.capillary_reach(rmax);
  nl_.history.rolling = wc_.rolling = cp_.options.rolling;
  nl_.history.twisting = wc_.twisting = cp_.options.twisting;
  nl_.history.normal_velocity = cp_.law == NormalLaw::Linear;
  half_skin_ = 0.5 * nl_.skin;
  nl_.adaptive_skin = true;
  rebuild(true);
  if (injectors_.empty()) {
    dt_ = stable_time_step(model_, cp_, p_, time_control_, loading_.body_acceleration(0.0));
  } else {
    // The smallest sphere of each injection, at its speed, limits the step too.
    Particles probe = p_;
    for (const Injection& in : model_.injections) {
      const double rho =
          model_.materials[static_cast<size_t>(model_.parts[static_cast<size_t>(in.part)].material)].density;
      const double m = sphere_mass(in.r_min, rho);
      probe.add(0, in.part, in.r_min, m, 0.0, in.centre, in.velocity);
    }
    dt_ = stable_time_step(model_, cp_, probe, time_control_, loading_.body_acceleration(0.0));
  }
  if (!bonds_.empty() && time_control_.dtinit <= 0.0)
    dt_ = std::min(dt_, time_control_.tssfac * bonds_.stable_time_step(p_));
  if (!(dt_ > 0.0) || !std::isfinite(dt_)) {
    if (p_.size() == 0 && time_control_.dtinit <= 0.0)
      dt_ = time_control_.end_time > 0 ? time_control_.end_time : 1.0;
    else
      throw Error(Status::InvalidInput,
                  "could not determine a positive time step; set DTINIT in *CONTROL_TIMESTEP");
  }
  for (size_t i = 0; i < p_.size(); ++i) p_.f[i] = p_.t[i] = {};
  compute_forces(true, true);
  for (const Material& m : model_.materials)
    if (std::optional<std::string> w = rule::implausible_material(m.id, m.youngs, m.density))
      warnings_.push_back(*w);
  check_initial_overlaps();
}

void Simulation::validate() const {
  const size_t n = p_.size();
  if (model_.parts.empty() && n > 0) throw Error(Status::InvalidInput, "spheres given but no *PART");
  for (const Part& part : model_.parts) {
    if (part.material < 0 || part.material >= static_cast<int>(model_.materials.size()))
      throw Error(Status::InvalidInput, "part " + std::to_string(part.id) + " has no material");
  }
  for (const Material& m : model_.materials)
    if (FieldCheck e = m.check())
      throw Error(Status::InvalidInput, "material " + std::to_string(m.id) + ": " + e->field + " " + e->rule);
  if (FieldCheck e = model_.de.check())
    throw Error(Status::InvalidInput,
                "*CONTROL_DISCRETE_ELEMENT / *DEMFEM_DE_MODEL: " + e->field + " " + e->rule);
  if (FieldCheck e = time_control_.check())
    throw Error(Status::InvalidInput,
                "*CONTROL_TERMINATION / *CONTROL_TIMESTEP: " + e->field + " " + e->rule);
  for (const BodyLoad& b : loading_.body_loads)
    if (b.axis < 0 || b.axis > 2 || !loading_.has_curve(b.curve) || !std::isfinite(b.scale))
      throw Error(Status::InvalidInput, "*LOAD_BODY: an axis, curve or scale is not valid");
  std::string what;
  if (const int32_t k = model_.check_pairs(what); k >= 0)
    throw Error(Status::InvalidInput, "*DEMFEM_DE_PAIR " + std::to_string(k + 1) + ": " + what);
  const Domain& d = model_.domain;
  if (d.bounded)
    for (int k = 0; k < 3; ++k)
      if (!(d.hi[k] > d.lo[k]) || !std::isfinite(d.length(k)))
        throw Error(Status::InvalidInput, "*DEMFEM_DOMAIN: max must exceed min along " +
                                              std::string(1, "xyz"[k]) + ", by a finite length");
  for (size_t i = 0; i < n; ++i) {
    const int64_t id = p_.id[i];
    if (!(p_.radius[i] > 0.0) || !std::isfinite(p_.radius[i]))
      throw Error(Status::InvalidInput, node(id) + ": radius must be positive and finite");
    if (!(p_.mass(i) > 0.0) || !std::isfinite(p_.mass(i)))
      throw Error(Status::InvalidInput, node(id) + ": mass must be positive and finite");
    if (!(p_.inertia(i) > 0.0) || !std::isfinite(p_.inertia(i)))
      throw Error(Status::InvalidInput, node(id) + ": inertia must be positive and finite");
    if (!finite(p_.x[i]) || !finite(p_.v[i]) || !finite(p_.w[i]))
      throw Error(Status::InvalidInput, node(id) + ": position or velocity is not finite");
    // Its energy must be a number too (a velocity of 1e200 squares to inf).
    if (!std::isfinite(p_.mass(i) * norm2(p_.v[i]) + p_.inertia(i) * norm2(p_.w[i])))
      throw Error(Status::InvalidInput,
                  node(id) + ": its kinetic energy overflows (velocity or mass too large)");
    if (p_.part[i] < 0 || p_.part[i] >= static_cast<int>(model_.parts.size()))
      throw Error(Status::InvalidInput, node(id) + ": unknown part");
    for (size_t w = 0; w < model_.walls.size(); ++w)
      if ((model_.walls[w].nodes.empty() ||
           std::binary_search(model_.walls[w].nodes.begin(), model_.walls[w].nodes.end(), id)) &&
          dot(p_.x[i] - model_.walls[w].point, model_.walls[w].normal) < 0.0)
        throw Error(Status::InvalidInput, node(id) + " lies behind *RIGIDWALL_PLANAR " +
                                              std::to_string(w + 1) +
                                              " (its centre is on the far side of the wall)");
    if (d.bounded)
      for (int k = 0; k < 3; ++k)
        if (!d.periodic[k] && (p_.x[i][k] < d.lo[k] || p_.x[i][k] > d.hi[k]))
          throw Error(Status::InvalidInput, node(id) + " lies outside *DEMFEM_DOMAIN");
  }
  std::vector<int64_t> ids = p_.id;
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  if (dup != ids.end()) throw Error(Status::InvalidInput, node(*dup) + " is defined twice");
}

void Simulation::rebuild(bool force_sort) {
  const Domain& d = model_.domain;
  const size_t old_n = p_.size();
  std::vector<uint32_t> old_of_new;
  // Periodic wrap and removal of spheres that left a non-periodic side or
  // the active region.
  const ActiveRegion& region = model_.active_region;
  if (d.bounded || region.active) {
    std::vector<uint8_t> keep(old_n, 1);
    size_t kept = 0;
    for (size_t i = 0; i < old_n; ++i) {
      Vec3& x = p_.x[i];
      for (int k = 0; k < 3 && d.bounded; ++k) {
        if (d.periodic[k]) {
          const double len = d.length(k);
          x[k] -= len * std::floor((x[k] - d.lo[k]) / len);
          if (x[k] >= d.hi[k]) x[k] = d.lo[k];
        } else if (x[k] < d.lo[k] || x[k] > d.hi[k]) {
          keep[i] = 0;
        }
      }
      if (region.active)
        for (int k = 0; k < 3; ++k)
          if (x[k] < region.lo[k] || x[k] > region.hi[k]) keep[i] = 0;
      if (!keep[i]) {
        removed_mass_ += p_.mass(i);
        work_.removed += 0.5 * (p_.mass(i) * norm2(p_.v[i]) + p_.inertia(i) * norm2(p_.w[i]));
      }
      kept += keep[i];
    }
    if (kept != old_n) {
      old_of_new.reserve(kept);
      for (size_t i = 0; i < old_n; ++i)
        if (keep[i]) old_of_new.push_back(static_cast<uint32_t>(i));
      p_.compact(keep);
      removed_ += static_cast<int64_t>(old_n - kept);
    }
  }
  // Re-sort by cell for locality, now and then, before the build (so the
  // lists are built once, for the new order).
  if (force_sort || steps_ - last_sort_step_ >= model_.sort_interval) {
    std::vector<uint32_t> order = spatial_sort_order(p_, d, 2.0 * r_min_ + nl_.skin);
    bool identity = true;
    for (size_t k = 0; k < order.size() && identity; ++k) identity = order[k] == k;
    if (!identity) {
      p_.permute(order);
      // compose with the compaction: where each sphere was at the last build
      if (old_of_new.empty()) {
        old_of_new = order;
      } else {
        for (uint32_t& o : order) o = old_of_new[o];
        old_of_new = order;
      }
    }
    last_sort_step_ = steps_;
  }
  if (!old_of_new.empty()) {
    ++layout_changes_;
    // Injection only appends, so this map already leads to the step's start.
    layout_map_ = old_of_new;
  }
  bonds_.remap(p_);
  nl_.build(p_, d, old_of_new);
  wc_.build(p_, model_.walls, nl_.half_skin, old_of_new, old_n);
  moved_bound_ = 0.0;
  grown_since_build_ = 0.0;
  // Anew at every build (spheres came or left): no drift of the sums.
  count_momentum();
}

void Simulation::compute_forces(bool energy, bool record) {
  // f and t were zeroed by the kick-drift pass (or the constructor).
  gravity_ = loading_.body_acceleration(time_);
  Vec3* pair_record = nullptr;
  Vec3* wall_record = nullptr;
  if (record) {  // no allocation once the arrays have grown to the lists
    record_.pair.resize(nl_.pairs());
    record_.wall.resize(wc_.size());
    record_.step = steps_;
    pair_record = record_.pair.data();
    wall_record = record_.wall.data();
  }
  last_ = pair_forces(cp_, p_, nl_, dt_, energy, pair_record);
  last_wall_ =
      model_.walls.empty() ? ForceStats{} : wall_forces(cp_, model_.walls, p_, wc_, dt_, energy, wall_record);
  if (!bonds_.empty()) {
    bonds_.add_forces(p_, dt_, energy);
    if (energy) last_.elastic_energy += bonds_.stats().elastic_energy;
  }
  if (energy) {
    last_.elastic_energy += last_wall_.elastic_energy;
    elastic_energy_ = last_.elastic_energy;  // kept to the next energy step
    capillary_energy_ = capillary_energy(cp_, p_, nl_);
  }
}

Status Simulation::fail(Status s, std::string msg) {
  error_ = std::move(msg);
  locked_ = false;
  return s;
}

Status Simulation::step(bool energy, bool record) {
  locked_ = true;
  layout_before_step_ = layout_changes_;
  layout_old_size_ = p_.size();
  layout_map_.clear();
  layout_remappable_ = true;
  const size_t n = p_.size();
  const double kick = started_ ? dt_ : 0.5 * dt_;
  const Vec3 g = gravity_;
  Vec3* __restrict x = p_.x.data();
  Vec3* __restrict v = p_.v.data();
  Vec3* __restrict w = p_.w.data();
  Vec3* __restrict f = p_.f.data();
  Vec3* __restrict t = p_.t.data();
  const double* __restrict im = p_.inv_mass.data();
  const double* __restrict ii = p_.inv_inertia.data();
  double vmax2 = 0.0;
  Vec3 force_sum;           // changes the momentum (the body load's work) without a division per sphere
  bool non_finite = false;  // std::max drops a NaN: this flag keeps it
  // One pass: kick, drift, clear the force for the next evaluation. A
  // sphere that left the domain or the active region goes at the next
  // build of the lists (rebuild), as LAMMPS and LIGGGHTS drop lost atoms
  // when they reneighbour: a discharge does not rebuild on every sphere
  // that leaves.
  if (rotations_) {
    for (size_t i = 0; i < n; ++i) {
      v[i] += kick * (im[i] * f[i] + g);
      w[i] += (kick * ii[i]) * t[i];
      x[i] += dt_ * v[i];
      force_sum += f[i];
      f[i] = t[i] = {};
      const double v2 = norm2(v[i]);
      vmax2 = std::max(vmax2, v2);
      // Bitwise on purpose (no branch in the loop): ints, not bools.
      non_finite |= static_cast<int>(!(v2 <= std::numeric_limits<double>::max())) |
                    static_cast<int>(!finite_fast(x[i]));
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      v[i] += kick * (im[i] * f[i] + g);
      x[i] += dt_ * v[i];
      force_sum += f[i];
      f[i] = {};
      const double v2 = norm2(v[i]);
      vmax2 = std::max(vmax2, v2);
      // Bitwise on purpose (no branch in the loop): ints, not bools.
      non_finite |= static_cast<int>(!(v2 <= std::numeric_limits<double>::max())) |
                    static_cast<int>(!finite_fast(x[i]));
    }
  }
  started_ = true;
  // The drift moved the centre of mass by dt P / M: the body load's work
  // is dt g . P, P the momentum of the drift's velocities.
  momentum_ += kick * (force_sum + mass_total_ * g);
  work_.body += dt_ * dot(g, momentum_);
  if (non_finite) {
    for (size_t i = 0; i < n; ++i)
      if (!finite(x[i]) || !(norm2(v[i]) <= std::numeric_limits<double>::max())) {
        std::ostringstream os;
        os << "node " << p_.id[i] << " has a non-finite position or velocity at step " << steps_ + 1
           << ", time " << time_ << " (the time step " << dt_ << " may be too large)";
        return fail(Status::NonFiniteState, os.str());
      }
  }
  moved_bound_ += dt_ * std::sqrt(vmax2);
  bool injected = false;
  const size_t before_injection = p_.size();
  if (!injectors_.empty()) {
    try {
      injected = inject();
    } catch (const std::exception& e) {  // std::bad_alloc
      return fail(Status::OutOfMemory, std::string("injection failed: ") + e.what());
    }
  }
  // A bond that broke lets its pair into the list: the contact takes over.
  // The bound on every sphere's displacement passed the smallest half skin:
  // a rebuild, unless the spheres have skins of their own (fast ones wider)
  // and each is still within its own.
  const bool outrun = moved_bound_ > half_skin_ && (nl_.uniform_skin || nl_.outrun(p_, grown_since_build_));
  // New spheres alone join the lists as they stand (neighbour_insert.cpp);
  // a rebuild when one is due anyway, or where they cannot.
  if (outrun || injected || bonds_.changed()) {
    try {
      if (outrun || bonds_.changed() || !add_injected(before_injection)) rebuild(false);
    } catch (const Error& e) {
      return fail(e.status(), e.what());
    } catch (const std::exception& e) {  // std::bad_alloc: the step still never throws
      return fail(Status::OutOfMemory, std::string("neighbour list rebuild failed: ") + e.what());
    }
  }
  time_ += dt_;
  ++steps_;
  compute_forces(energy, record || record_always_);
  if (last_.deep > 0.0 || last_wall_.deep > 0.0) return fail(Status::NonFiniteState, deep_overlap_message());
  locked_ = false;
  return Status::Ok;
}

std::string Simulation::deep_overlap_message() const {
  const OverlapReport r = find_overlaps(p_, nl_, wc_, model_.walls, kDeepOverlap);
  double vmax = 0.0;
  for (size_t i = 0; i < p_.size(); ++i) vmax = std::max(vmax, norm(p_.v[i]));
  std::ostringstream os;
  os << describe(r.worst) << " at step " << steps_ << ", time " << time_
     << ": deeper than any contact law models. Likely causes: a time step too large for the stiffness (dt "
     << dt_ << "), a sphere driven through another or through a wall (the fastest moves at " << vmax
     << "), or spheres placed inside each other";
  return os.str();
}

void Simulation::check_initial_overlaps() {
  const OverlapReport r = find_overlaps(p_, nl_, wc_, model_.walls, model_.de.pentol);
  if (r.count == 0) return;
  std::ostringstream os;
  os << r.count << " initial overlap" << (r.count > 1 ? "s" : "")
     << " deeper than PENTOL = " << 100.0 * model_.de.pentol
     << " % of the smaller radius; the deepest: " << describe(r.worst);
  if (model_.de.penchk == 1 || r.worst.ratio > kDeepOverlap)
    throw Error(Status::InvalidInput,
                os.str() + (model_.de.penchk == 1
                                ? " (refused: PENCHK = 1 in *DEMFEM_DE_MODEL)"
                                : " (refused: a sphere whose centre lies inside another is never run; move "
                                  "the spheres apart)"));
  warnings_.push_back(os.str() +
                      " (they push apart at the first step; PENCHK = 1 in *DEMFEM_DE_MODEL refuses them)");
}

bool Simulation::add_injected(size_t old_n) {
  if (!nl_.insert(p_, model_.domain, old_n)) return false;
  wc_.build(p_, model_.walls, nl_.half_skin, {}, old_n);
  count_momentum();  // the new spheres' momentum
  return true;
}

bool Simulation::inject() {
  // The spheres appear at the end of the step (t + dt), at rest relative to
  // the injection velocity: their leapfrog velocity closes to it at t + dt
  // under the body load (they touch nothing).
  const double t = time_ + dt_;
  const Vec3 g = loading_.body_acceleration(t);
  bool any = false;
  for (Injector& inj : injectors_) {
    const size_t before = p_.size();
    if (inj.inject(model_, t, dt_, p_, next_id_) == 0) continue;
    any = true;
    ++layout_changes_;
    for (size_t i = before; i < p_.size(); ++i) {
      work_.injected += 0.5 * (p_.mass(i) * norm2(p_.v[i]) + p_.inertia(i) * norm2(p_.w[i]));
      p_.v[i] -= (0.5 * dt_) * g;
    }
  }
  return any;
}

int64_t Simulation::injected() const {
  int64_t n = 0;
  for (const Injector& inj : injectors_) n += inj.injected();
  return n;
}

double Simulation::injected_mass() const {
  double m = 0.0;
  for (const Injector& inj : injectors_) m += inj.injected_mass();
  return m;
}

void Simulation::set_velocity(size_t i, const Vec3& v) {
  const Vec3 old = p_.v[i];
  work_.host += 0.5 * p_.mass(i) * (norm2(v) - norm2(synchronous_v(i)));
  p_.v[i] = started_ ? v - (0.5 * dt_) * (p_.inv_mass[i] * p_.f[i] + gravity_) : v;
  momentum_ += p_.mass(i) * (p_.v[i] - old);
}

void Simulation::count_momentum() {
  momentum_ = {};
  mass_total_ = 0.0;
  for (size_t i = 0; i < p_.size(); ++i) {
    momentum_ += p_.mass(i) * p_.v[i];
    mass_total_ += p_.mass(i);
  }
}

void Simulation::set_angular_velocity(size_t i, const Vec3& w) {
  work_.host += 0.5 * p_.inertia(i) * (norm2(w) - norm2(synchronous_w(i)));
  p_.w[i] = started_ && rotations_ ? w - (0.5 * dt_ * p_.inv_inertia[i]) * p_.t[i] : w;
}

Status Simulation::refresh() {
  for (size_t i = 0; i < p_.size(); ++i) {
    if (!finite(p_.x[i]) || !finite(p_.v[i]) || !finite(p_.w[i]))
      return fail(Status::InvalidArgument,
                  "node " + std::to_string(p_.id[i]) + ": the position or velocity written is not finite");
    p_.f[i] = p_.t[i] = {};
  }
  ++layout_changes_;  // the spheres jumped: searches by displacement bounds start over
  layout_remappable_ = false;
  try {
    rebuild(false);
  } catch (const Error& e) {
    return fail(e.status(), e.what());
  } catch (const std::exception& e) {
    return fail(Status::OutOfMemory, std::string("neighbour list rebuild failed: ") + e.what());
  }
  compute_forces(true, true);  // the elastic energy too: the World's balance starts over here
  if (last_.deep > 0.0 || last_wall_.deep > 0.0)
    return fail(Status::InvalidArgument,
                "the positions written put spheres inside each other or a wall: " +
                    describe(find_overlaps(p_, nl_, wc_, model_.walls, kDeepOverlap).worst));
  return Status::Ok;
}

Vec3 Simulation::synchronous_v(size_t i) const {
  if (!started_) return p_.v[i];
  return p_.v[i] + (0.5 * dt_) * (p_.inv_mass[i] * p_.f[i] + gravity_);
}

Vec3 Simulation::synchronous_w(size_t i) const {
  if (!started_ || !rotations_) return p_.w[i];
  return p_.w[i] + (0.5 * dt_ * p_.inv_inertia[i]) * p_.t[i];
}

void Simulation::synchronous_velocities(std::vector<Vec3>& v, std::vector<Vec3>& w) const {
  v.resize(p_.size());
  w.resize(p_.size());
  synchronous_velocities(0, p_.size(), v.data(), w.data());
}

void Simulation::synchronous_velocities(size_t first, size_t count, Vec3* v, Vec3* w) const {
  for (size_t k = 0; k < count; ++k) {
    v[k] = synchronous_v(first + k);
    w[k] = synchronous_w(first + k);
  }
}

bool Simulation::state_finite() const {
  for (size_t i = 0; i < p_.size(); ++i)
    if (!finite(p_.x[i]) || !finite(p_.v[i]) || !finite(p_.w[i]) || !finite(p_.f[i])) return false;
  const Energies e = energies();
  return std::isfinite(e.kinetic + e.rotational + e.elastic);
}

Energies Simulation::energies() const {
  Energies e;
  for (size_t i = 0; i < p_.size(); ++i) {
    e.kinetic += 0.5 * p_.mass(i) * norm2(synchronous_v(i));
    e.rotational += 0.5 * p_.inertia(i) * norm2(synchronous_w(i));
  }
  e.elastic = elastic_energy_;
  e.capillary = capillary_energy_;
  return e;
}

Vec3 Simulation::linear_momentum() const {
  Vec3 s;
  for (size_t i = 0; i < p_.size(); ++i) s += p_.mass(i) * synchronous_v(i);
  return s;
}

Vec3 Simulation::angular_momentum() const {
  Vec3 s;
  for (size_t i = 0; i < p_.size(); ++i)
    s += p_.mass(i) * cross(p_.x[i], synchronous_v(i)) + p_.inertia(i) * synchronous_w(i);
  return s;
}

}  // namespace demfem
