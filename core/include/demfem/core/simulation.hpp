#pragma once
// The DEM world: a model, its spheres and their contacts, advanced by
// velocity Verlet in its leapfrog form. One step:
//   kick -> drift -> (rebuild the lists if a sphere may have moved half the
//   skin, or left the domain) -> forces (sphere-sphere, sphere-wall).
// The kick is a full step, v(t - dt/2) -> v(t + dt/2), except on the first
// step (a half step from the initial v(0)); the closing half-kick to v(t) is
// computed only when someone looks (synchronous_velocities(), energies()),
// so the trajectory never depends on what is written out, and the particle
// arrays are walked once per step. The forces are those of the last step
// (contacts and walls; body loads are applied as accelerations).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "demfem/base/state_archive.hpp"
#include "demfem/base/status.hpp"
#include "demfem/core/bonds.hpp"
#include "demfem/core/forces.hpp"
#include "demfem/core/injector.hpp"
#include "demfem/core/measure.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/neighbour_list.hpp"
#include "demfem/core/particles.hpp"
#include "demfem/core/wall_contacts.hpp"

namespace demfem {

struct Energies {
  double kinetic = 0.0;     // translational, 1/2 m v^2
  double rotational = 0.0;  // 1/2 I w^2
  double elastic = 0.0;     // in the contact springs and bonds (from the last energy step)
  double capillary = 0.0;   // the capillary bridges' potential, <= 0 (from the last energy step)
};

// The work done on the spheres from outside their contacts since the start,
// for the World's energy balance: the body loads' (each step m g . dx, with
// the drift's own displacement), the kinetic energy the injections brought
// in, and the kinetic energy the removed spheres took out (with the velocity
// they left with, a half step old), and the kinetic energy a host's
// set_velocity / set_angular_velocity added.
struct DeWork {
  double body = 0.0;
  double injected = 0.0;
  double removed = 0.0;
  double host = 0.0;
  // What growing the radii did (grow_radii): the contacts' normal forces
  // times the overlaps the growth added (by the trapezoidal rule: half with
  // the forces before it, half with those of the step after it), and the
  // kinetic energy the added mass carries at the velocities it was given.
  double growth = 0.0;
};

// The contact forces of one step, kept when asked: what a measurement
// (measure.hpp) needs, valid until the next step or refresh.
struct ContactForceRecord {
  std::vector<Vec3> pair;  // [neighbour pairs] on the owner from its partner (zero: none)
  std::vector<Vec3> wall;  // [wall candidates] on the sphere
  int64_t step = -1;       // Simulation::steps() when recorded
};

class Simulation {
 public:
  // Validates the model and the spheres (throws demfem::Error naming the
  // offending node or wall), builds the contact lists, computes the first
  // forces and the time step. `loading` (curves, body loads) and `time`
  // (DTINIT, TSSFAC, ENDTIM) are the run's, which a World shares with its
  // FE structures.
  Simulation(Model model, Particles particles, Loading loading = {}, TimeControl time = {});

  // Advances one step. With `energy`, this step's force pass also sums the
  // elastic energy of the contacts; with `record` (or after
  // record_contact_forces(true)) it keeps each contact's force. Never
  // throws; a blow-up returns NonFiniteState with a message in last_error().
  Status step(bool energy = false, bool record = false);
  // Keep the contact forces on every step (a host that measures at any
  // time); refresh() always keeps them.
  void record_contact_forces(bool every_step) { record_always_ = every_step; }
  const ContactForceRecord& contact_forces() const { return record_; }
  // Whether contact_forces() are those of the current state.
  bool contact_forces_current() const { return record_.step == steps_ && !locked_; }

  const Model& model() const { return model_; }
  const Loading& loading() const { return loading_; }
  const TimeControl& time_control() const { return time_control_; }
  // The raw state: x(t), and v, w at t - dt/2 once the run has started.
  const Particles& particles() const { return p_; }
  // For couplings, between two step() calls: add to the forces f and torques
  // t of the step just computed (they drive the next kick). Never move,
  // add or reorder spheres through it.
  Particles& particles_for_coupling() { return p_; }
  // For hosts that edit the state between steps (the C API): set sphere i's
  // synchronous velocity v(t) or angular velocity w(t) (stored as the
  // leapfrog values that close to them), or its position; after positions
  // changed, refresh() rebuilds the lists and recomputes the forces of t
  // (couplings then add theirs again). Never throw.
  void set_velocity(size_t i, const Vec3& v);
  void set_angular_velocity(size_t i, const Vec3& w);
  void set_position(size_t i, const Vec3& x) { p_.x[i] = x; }
  Status refresh();
  // Radius expansion (specimen preparation, *DEMFEM_RADIUS_EXPANSION): every
  // radius times `factor` (in (0.5, 2); below 1 shrinks), mass and inertia with it at the same
  // density, velocities kept. Between steps, with the contact forces of now
  // kept (contact_forces_current(); `surface` the contacts with FE
  // surfaces): half their work through the added overlaps goes to
  // work().growth; after the step, count_growth_work() adds the other half
  // with the forces of the grown spheres (a contact the growth closes gets
  // its spring's energy counted, as a first-order count would not: from an
  // unloaded packing it saw energy from nowhere). The lists stay valid: the growth counts as displacement
  // toward the Verlet skin. The time step is not changed: the stable step grows with the radius under both
  // laws, so the step of the smaller spheres holds.
  Status grow_radii(double factor, const std::vector<PointContact>& surface);
  // The second half of the last growth's work, with the contact forces of
  // the step after it (kept) and `surface` those with FE surfaces; nothing
  // when no growth is pending.
  void count_growth_work(const std::vector<PointContact>& surface);
  // Integrate the spheres' rotation even when the DEM's own laws do not turn
  // them (a coupling with friction or rolling resistance does).
  void require_rotations() { rotations_ = true; }
  size_t size() const { return p_.size(); }
  // v(t) and w(t), closing the leapfrog half step: of all spheres, or of
  // `count` spheres from `first` into v[0..count) and w[0..count).
  void synchronous_velocities(std::vector<Vec3>& v, std::vector<Vec3>& w) const;
  void synchronous_velocities(size_t first, size_t count, Vec3* v, Vec3* w) const;
  const NeighbourList& neighbours() const { return nl_; }
  const WallContacts& wall_contacts() const { return wc_; }
  const ContactParameters& contact_parameters() const { return cp_; }

  double time() const { return time_; }
  double dt() const { return dt_; }
  // The step from now on: the DEM and the FE structures share one, the
  // smaller of their stable steps (set by whoever runs both).
  void set_time_step(double dt) { dt_ = dt; }
  int64_t steps() const { return steps_; }
  int64_t contacts() const { return last_.contacts; }
  int64_t wall_contact_count() const { return last_wall_.contacts; }
  int64_t bridges() const { return last_.bridges; }
  int64_t removed() const { return removed_; }  // left the domain or the active region
  double removed_mass() const { return removed_mass_; }
  const DeWork& work() const { return work_; }
  // Spheres the injections (*DEFINE_DE_INJECTION) have put in, and their mass.
  int64_t injected() const;
  double injected_mass() const;
  const std::vector<Injector>& injectors() const { return injectors_; }
  // The parallel bonds (*DEFINE_DE_BOND) and their counts.
  const Bonds& bonds() const { return bonds_; }
  int64_t rebuilds() const { return nl_.builds; }
  // Counts the changes of the local order or of the set of spheres (a
  // re-sort, a removal, an injection, positions written by a host): what
  // invalidates anything kept by local index. Most rebuilds change neither.
  int64_t layout_changes() const { return layout_changes_; }
  // How the layout of this step came from that of the step before, when
  // `from` is that step's count and the change is only a reorder, a removal
  // or an injection: *map (new index -> index before this step, beyond
  // old_size: injected; empty: the identity) and old_size. False otherwise
  // (positions were written, or `from` is older).
  bool layout_map(int64_t from, const std::vector<uint32_t>*& map, size_t& old_size) const {
    if (from != layout_before_step_ || !layout_remappable_) return false;
    map = &layout_map_;
    old_size = layout_old_size_;
    return true;
  }
  bool locked() const { return locked_; }
  // What the set-up found worth a word (initial overlaps deeper than PENTOL).
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::string& last_error() const { return error_; }

  // Whether positions, velocities and energies are all finite (what is
  // worth writing out after a failure).
  bool state_finite() const;

  // The run state (base/state_archive.hpp): the spheres, their lists and
  // histories, the counters, clocks and accumulators, as the integrator
  // keeps them (velocities at the half step once started), the sources'
  // random streams and totals, the bonds' forces and breaks. What the model
  // gives (laws, walls, the domain, the skin, the bonds' constants) is not
  // listed.
  template <class A>
  void archive(A& a) {
    a("time", time_);
    a("dt", dt_);
    a("steps", steps_);
    a("last_sort_step", last_sort_step_);
    a("removed", removed_);
    a("layout_changes", layout_changes_);
    a("layout_before_step", layout_before_step_);
    a("layout_old_size", layout_old_size_);
    a("layout_map", layout_map_);
    a("layout_remappable", layout_remappable_);
    a("removed_mass", removed_mass_);
    a("work/body", work_.body);
    a("work/injected", work_.injected);
    a("work/removed", work_.removed);
    a("work/host", work_.host);
    a("work/growth", work_.growth);
    a("growth_pending", growth_pending_);
    a("next_id", next_id_);
    for (auto [name, s] : {std::pair{"last_pairs/", &last_}, std::pair{"last_walls/", &last_wall_}}) {
      auto b = prefixed(a, name);
      b("contacts", s->contacts);
      b("bridges", s->bridges);
      b("elastic_energy", s->elastic_energy);
      b("deep", s->deep);
    }
    a("record/pair", record_.pair);
    a("record/wall", record_.wall);
    a("record/step", record_.step);
    a("record_always", record_always_);
    a("capillary_energy", capillary_energy_);
    a("elastic_energy", elastic_energy_);
    a("momentum", momentum_);
    a("mass_total", mass_total_);
    a("moved_bound", moved_bound_);
    a("grown_since_build", grown_since_build_);
    a("half_skin", half_skin_);
    a("started", started_);
    a("gravity", gravity_);
    a("rotations", rotations_);
    a("r_min", r_min_);
    a("particles/id", p_.id);
    a("particles/part", p_.part);
    a("particles/radius", p_.radius);
    a("particles/inv_mass", p_.inv_mass);
    a("particles/inv_inertia", p_.inv_inertia);
    a("particles/x", p_.x);
    a("particles/v", p_.v);
    a("particles/w", p_.w);
    a("particles/f", p_.f);
    a("particles/t", p_.t);
    auto nl = prefixed(a, "neighbours/");
    nl_.archive(nl);
    auto wc = prefixed(a, "wall_contacts/");
    wc_.archive(wc);
    for (size_t k = 0; k < injectors_.size(); ++k) {
      auto in = prefixed(a, "sources/" + std::to_string(k) + "/");
      injectors_[k].archive(in);
    }
    auto bonds = prefixed(a, "bonds/");
    bonds_.archive(bonds);
  }
  // After a checkpoint was read into the state: what follows from it.
  void restored() { bonds_.restored(); }
  // From the synchronous velocities.
  Energies energies() const;
  Vec3 linear_momentum() const;
  Vec3 angular_momentum() const;  // about the origin, orbital + spin

 private:
  void validate() const;
  void rebuild(bool force_sort);
  // The spheres [old_n, n) a source just appended into the lists without
  // a rebuild; false where a rebuild must take them.
  bool add_injected(size_t old_n);
  bool inject();  // the injections' spheres of this step; true if any
  void compute_forces(bool energy, bool record);
  Status fail(Status s, std::string msg);
  // The blow-up guard: a contact deeper than kDeepOverlap of the radius.
  std::string deep_overlap_message() const;
  // Warns about (or refuses, with PENCHK = 1 or beyond kDeepOverlap) the
  // overlaps deeper than PENTOL at the start.
  void check_initial_overlaps();

  Model model_;
  Loading loading_;
  TimeControl time_control_;
  Particles p_;
  ContactParameters cp_;
  NeighbourList nl_;
  WallContacts wc_;
  double time_ = 0.0;
  double dt_ = 0.0;
  int64_t steps_ = 0;
  int64_t last_sort_step_ = 0;
  int64_t removed_ = 0;
  int64_t layout_changes_ = 0;
  int64_t layout_before_step_ = 0;  // layout_changes_ when this step began
  size_t layout_old_size_ = 0;      // spheres when this step began
  std::vector<uint32_t> layout_map_;
  bool layout_remappable_ = true;
  double removed_mass_ = 0.0;
  DeWork work_;
  std::vector<Injector> injectors_;
  Bonds bonds_;
  int64_t next_id_ = 1;  // of the next injected sphere
  ForceStats last_, last_wall_;
  ContactForceRecord record_;
  bool record_always_ = false;
  double capillary_energy_ = 0.0;  // of the last energy step
  double elastic_energy_ = 0.0;    // of the last energy step (contacts, walls, bonds)
  // Sum of m v over the spheres (v as stored: after the kick, the drift's
  // velocity) and of m, kept by the kick from the sum of the forces and
  // counted anew at every list build.
  Vec3 momentum_;
  double mass_total_ = 0.0;
  void count_momentum();
  // Verlet-skin check without storing positions: the sum over steps of
  // dt * max|v| bounds how far any sphere moved since the last build.
  double moved_bound_ = 0.0;
  double grown_since_build_ = 0.0;  // the part of moved_bound_ the radii's growth made
  // The last growth's relative radius change, as the grown radii see it
  // (dr / (1 + dr)), until count_growth_work counts its second half; and
  // the contacts' normal force through the overlap a relative growth `dr`
  // of the current radii adds (grow_radii).
  double growth_pending_ = 0.0;
  double growth_contact_work(double dr, const std::vector<PointContact>& surface) const;
  double half_skin_ = 0.0;
  bool started_ = false;  // v holds half-step values
  Vec3 gravity_;          // body acceleration of the last force evaluation
  bool rotations_ = true;
  bool locked_ = false;
  std::string error_;
  std::vector<std::string> warnings_;
  double r_min_ = 0.0;  // smallest radius: the cell of the spatial sort
  Vec3 synchronous_v(size_t i) const;
  Vec3 synchronous_w(size_t i) const;
};

}  // namespace demfem
