#pragma once
// The whole run: the DEM, the FE structures, the DE-to-surface couplings and
// the surfaces a host code moves, stepped together with one time step, and
// the schedule of the outputs. What a checkpoint saves and a domain
// decomposition divides. `demfem run` (io) and the C API both drive one.
// One step:
//   DEM step -> FE step -> host surfaces placed at t + dt -> coupling forces
//   (on both sides, for the next kick).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/core/simulation.hpp"
#include "demfem/coupling/coupling.hpp"
#include "demfem/fem/enclosed_volume.hpp"
#include "demfem/fem/structure.hpp"
#include "demfem/world/world_model.hpp"

namespace demfem::world {

// Which outputs are due now.
struct OutputsDue {
  bool glstat = false;           // glstat.csv, rbforc.csv, rcforc.csv
  bool states = false;           // states.h5
  std::vector<uint8_t> regions;  // [measure regions] measure_ID.csv
  std::vector<uint8_t> volumes;  // [volume measures] volume_ID.csv
  bool any() const {
    return glstat || states || std::find(regions.begin(), regions.end(), 1) != regions.end() ||
           std::find(volumes.begin(), volumes.end(), 1) != volumes.end();
  }
  // What this one has that `done` has not.
  OutputsDue except(const OutputsDue& done) const {
    OutputsDue rest{glstat && !done.glstat, states && !done.states, regions, volumes};
    for (size_t k = 0; k < rest.regions.size() && k < done.regions.size(); ++k)
      rest.regions[k] = regions[k] && !done.regions[k];
    for (size_t k = 0; k < rest.volumes.size() && k < done.volumes.size(); ++k)
      rest.volumes[k] = volumes[k] && !done.volumes[k];
    return rest;
  }
};

// More steps than any run needs: 1e10 steps of one sphere take hours.
inline constexpr double kMaxSteps = 1e10;

// The energy of the whole run and what came in from outside since the start
// (glstat.csv; the blow-up guard). Sums as LS-DYNA's total energy does:
// what the run holds plus what it is known to have dissipated.
struct EnergyBalance {
  double kinetic = 0.0;    // spheres (translation and rotation), FE nodes and rigid bodies
  double elastic = 0.0;    // springs of the spheres' contacts (each other, walls, surfaces) and bonds
  double capillary = 0.0;  // the capillary bridges' potential (<= 0)
  double internal = 0.0;   // FE element work (hourglass included)
  double damping = 0.0;    // dissipated by *DAMPING_GLOBAL and by breaking bonds
  double initial = 0.0;    // the total at the start (or when a host last wrote positions)
  // Done from outside: body loads, FE loads, constraints and prescribed
  // motions, host surfaces, belts, host-written velocities, the kinetic
  // energy injections bring in less that of the spheres removed.
  double external = 0.0;
  double total() const { return kinetic + elastic + capillary + internal + damping; }
  // What the contacts' dashpots and friction took (and the integration's
  // error): initial + external - total, >= 0 but for that error.
  double dissipated() const { return initial + external - total(); }
};

// The blow-up guard's energy test, at every energy step and at least every
// kEnergyCheckSteps steps: the run stops when the energy that appeared from
// nowhere (-dissipated) exceeds kEnergyGrowth times the most the run was
// ever given (|initial + external| at its largest), i.e. the run holds more
// than twice what it was given. A stable explicit run is off by the
// integration's error, a fraction of a percent.
inline constexpr int64_t kEnergyCheckSteps = 1000;
inline constexpr double kEnergyGrowth = 1.0;

class World {
 public:
  // Builds everything from the model (throws demfem::Error naming what is
  // wrong) and computes the forces of t = 0 with the couplings.
  explicit World(WorldModel model, coupling::BroadPhaseKind broad_phase = coupling::BroadPhaseKind::FclTree);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One step; `energy` also sums the contacts' elastic energy (for glstat).
  // Never throws; a failure leaves the message in last_error().
  Status step(bool energy = false);

  // Called at the start of every step() (not of advance()'s sub-steps) with
  // the step's dt: the C API's host callback sets the host targets there. A
  // failure (the hook's message through fail()) stops the step before it begins.
  using BeforeStep = Status (*)(void* user, World& world, double dt);
  void set_before_step(BeforeStep hook, void* user) {
    before_step_ = hook;
    before_step_user_ = user;
  }
  Status fail(Status s, const std::string& msg);

  // Host surfaces. set_host_target gives the nodes' positions and
  // velocities at the end of the next interval; begin_host_interval(h) makes
  // the nodes move linearly to them over [t, t + h] (velocities interpolated
  // too) and starts a new mean of their forces; past its end they stay at
  // the target with the target velocities.
  size_t host_surfaces() const { return hosts_.size(); }
  size_t host_nodes(size_t s) const { return hosts_[s].nodes; }
  // The nodes' current positions and velocities [3 n].
  void host_state(size_t s, double* x, double* v) const;
  // v may be nullptr: the secant over the interval. Checks finiteness.
  Status set_host_target(size_t s, const double* x, const double* v);
  void begin_host_interval(double h);
  // Sub-cycles over a host step h: ceil(h / stable dt) steps of equal length;
  // the step is the stable one again afterwards.
  Status advance(double h, int64_t& substeps);
  // The forces (and moments) the spheres put on the nodes: the mean over the
  // sub-steps of the last advance, or those of the last step() (of t = 0
  // before any).
  void host_forces(size_t s, double* f, double* m) const;

  // After the spheres' state was written between steps.
  Status particles_changed();

  // The output schedule (*DATABASE_GLSTAT, *DATABASE_BINARY_D3PLOT): what
  // is due at the current time (an interval of 0: never, the run writes the
  // start and the end); outputs_written() moves both streams past now.
  OutputsDue outputs_due() const;
  OutputsDue all_outputs() const;  // every stream (the start and the end of a run)
  void outputs_written(const OutputsDue& written);
  // Whether the next step ends on a glstat output or at the end time (it
  // then sums the contacts' elastic energy).
  bool energy_due_next() const;
  // From the energies of the last energy step (elastic, capillary) and the
  // current state.
  EnergyBalance energy_balance() const;
  // The kinetic energy a host's velocities add counts as its work
  // (Simulation::work); positions a host writes start the balance over
  // (particles_changed).

  // The measurement regions (*DEMFEM_MEASURE_REGION) and what region k
  // holds now, from the contact forces of the last step. Fails
  // (WrongPhase) when that step did not keep them: the World keeps them on
  // the steps a region is due and the last, or on every step with
  // WorldModel::measure_any_step.
  const std::vector<MeasureRegion>& measure_regions() const { return regions_; }

  // The servos (*DEMFEM_SERVO) and, for servo k, the contact force along
  // its DOF that set its velocity for the step to come, and that velocity.
  const std::vector<ServoDefinition>& servos() const { return servos_; }
  double servo_force(size_t k) const;
  double servo_velocity(size_t k) const { return fem_->servo_velocity(servo_motion_[k]); }
  Status measure(size_t k, Measurement& out) const;
  // The volume measures (*DEMFEM_MEASURE_VOLUME) and what k's surface encloses now.
  const std::vector<VolumeMeasure>& volume_measures() const { return volumes_; }
  fem::EnclosedVolume enclosed_volume(size_t k) const;
  // Region k's measurement, the contacts with FE surfaces included.
  Measurement measure(const MeasureRegion& region) const;

  // The radius expansion (*DEMFEM_RADIUS_EXPANSION): whether the model has
  // one, whether it still grows, when it reached its target (-1: not yet),
  // and the region's value at its last check.
  bool has_expansion() const { return expansion_.region_id != 0; }
  const RadiusExpansion& expansion() const { return expansion_; }
  // Still growing toward the target (a held stress no longer counts).
  bool expanding() const { return growing_ && expansion_reached_ < 0.0; }
  double expansion_reached_time() const { return expansion_reached_; }
  double expansion_value() const { return expansion_value_; }

  // Whether the end time, or the end cycle (ENDCYC), is reached.
  bool finished() const {
    return time() >= end_time() - 1e-9 * dt() ||
           (time_control_.end_cycle > 0 && steps() >= time_control_.end_cycle);
  }

  Simulation& dem() { return *sim_; }
  const Simulation& dem() const { return *sim_; }
  const fem::Structure* fem() const { return fem_ ? &*fem_ : nullptr; }
  const std::vector<coupling::DeSurfaceCoupling>& couplings() const { return couplings_; }
  const std::string& title() const { return title_; }
  // The deck's files the model was read from (WorldModel::sources).
  const std::vector<DeckSource>& deck_sources() const { return sources_; }
  double time() const { return sim_->time(); }
  double dt() const { return sim_->dt(); }
  double stable_dt() const { return stable_dt_; }
  int64_t steps() const { return sim_->steps(); }
  double end_time() const { return time_control_.end_time; }
  const TimeControl& time_control() const { return time_control_; }
  const OutputSchedule& output_schedule() const { return output_; }
  int64_t surface_contacts() const;
  // Wall-clock seconds the steps spent in each phase so far (LS-DYNA's
  // timing summary): the DEM (neighbour search, sphere contacts, walls,
  // integration), the FE structures, the couplings; the rest of a step
  // (servos, growth, hosts, the energy check) is the step's total less these.
  struct PhaseSeconds {
    double dem = 0.0, fe = 0.0, coupling = 0.0, total = 0.0;
  };
  const PhaseSeconds& phase_seconds() const { return phase_; }
  const std::string& last_error() const { return error_; }
  // What the set-up found worth a word (initial penetrations).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // The run state a checkpoint holds (base/state_archive.hpp): the DEM's
  // (under dem/), the FE structure's (fem/), each coupling's
  // (couplings/K/), the host surfaces' intervals and force sums, the radius
  // expansion's progress, the output clocks and the energy balance's
  // accumulators. A checkpoint read into a World built from the same model
  // continues the run as it would have gone on.
  template <class A>
  void archive(A& a) {
    a("clocks/glstat", glstat_clock_.next);
    a("clocks/states", states_clock_.next);
    for (size_t k = 0; k < region_clocks_.size(); ++k)
      a(("clocks/region_" + std::to_string(k)).c_str(), region_clocks_[k].next);
    for (size_t k = 0; k < volume_clocks_.size(); ++k)
      a(("clocks/volume_" + std::to_string(k)).c_str(), volume_clocks_[k].next);
    a("energy/initial", initial_energy_);
    a("energy/host_surface_work", host_surface_work_);
    a("energy/peak_given", peak_given_);
    a("expansion/growing", growing_);
    a("expansion/reached", expansion_reached_);
    a("expansion/value", expansion_value_);
    a("expansion/error", growth_error_);
    for (size_t k = 0; k < hosts_.size(); ++k) archive_host(a, k);
    auto dem = prefixed(a, "dem/");
    sim_->archive(dem);
    if (fem_) {
      auto fe = prefixed(a, "fem/");
      fem_->archive(fe);
    }
    for (size_t k = 0; k < couplings_.size(); ++k) {
      auto c = prefixed(a, "couplings/" + std::to_string(k) + "/");
      couplings_[k].archive(c);
    }
  }
  // After a checkpoint was read into the state (io::read_checkpoint).
  void restored() {
    sim_->restored();
    if (fem_) fem_->restored();
    for (coupling::DeSurfaceCoupling& c : couplings_) c.restored();
  }

 private:
  struct Host {
    uint32_t first = 0, nodes = 0;  // FE node indices [first, first + nodes)
    size_t coupling = 0;            // index into couplings_
    std::vector<Vec3> x0, v0, x1, v1;
    double t0 = 0.0, t1 = 0.0;
    bool secant = false;             // no velocities given: (x1 - x0) / (t1 - t0)
    std::vector<Vec3> f_sum, m_sum;  // over the interval's steps
    int64_t f_count = 0;
    // For the work the host does through the nodes (the energy balance):
    // where they were last placed, how far that moved them, the force the
    // spheres put on them before.
    std::vector<Vec3> placed, moved, f_last;
  };
  template <class A>
  void archive_host(A& a, size_t k) {
    Host& h = hosts_[k];
    auto b = prefixed(a, "hosts/" + std::to_string(k) + "/");
    b("x0", h.x0);
    b("v0", h.v0);
    b("x1", h.x1);
    b("v1", h.v1);
    b("t0", h.t0);
    b("t1", h.t1);
    b("secant", h.secant);
    b("f_sum", h.f_sum);
    b("m_sum", h.m_sum);
    b("f_count", h.f_count);
    b("placed", h.placed);
    b("moved", h.moved);
    b("f_last", h.f_last);
  }
  // An output stream's next time (0 at the start).
  struct Clock {
    double interval = 0.0;
    double next = 0.0;
    bool due(double t, double dt) const { return interval > 0.0 && t >= next - 1e-6 * dt; }
    // In steps of the interval, as always; when the interval is lost in
    // next's rounding (1e-30 s at t = 1 s) or next is far behind (an
    // interval much shorter than the step), straight past now.
    void advance(double t, double dt) {
      if (!(interval > 0.0)) return;
      const double now = t + 1e-6 * dt;
      for (int k = 0; next <= now; ++k) {
        const double after = next + interval;
        if (after == next || k == 1000) {
          next = std::max((std::floor(now / interval) + 1.0) * interval,
                          std::nextafter(now, std::numeric_limits<double>::infinity()));
          return;
        }
        next = after;
      }
    }
  };
  // Refuses a run that ends before its first step or needs more than
  // kMaxSteps (an ENDTIM, a DTINIT or a modulus off by orders of magnitude).
  void check_run_length() const;
  static void check_node_ids(const WorldModel& m);
  // "node 7 overlaps the surface of FE part 2 by ..." for c's deepest contact.
  std::string surface_overlap(const coupling::DeSurfaceCoupling& c) const;
  // The initial penetrations of a coupling's spheres (PENTOL, PENCHK).
  void check_initial_surface_overlaps(const coupling::DeSurfaceCoupling& c);
  void place_hosts();
  void add_host_forces();
  void reset_host_forces();
  Status step_once(bool energy);
  // After an energy step: the energies finite, and none from nowhere.
  Status check_energy();
  // Who holds the most kinetic energy: "node 12 (part 3), 4.1 J".
  std::string largest_kinetic_energy() const;

  std::string title_;
  TimeControl time_control_;
  OutputSchedule output_;
  std::vector<DeckSource> sources_;
  std::optional<Simulation> sim_;
  std::optional<fem::Structure> fem_;
  std::vector<coupling::DeSurfaceCoupling> couplings_;
  std::vector<Host> hosts_;
  double stable_dt_ = 0.0;
  PhaseSeconds phase_;
  Clock glstat_clock_, states_clock_;
  std::vector<ServoDefinition> servos_;
  std::vector<size_t> servo_motion_;  // [servos] index into the FE model's motions
  // Sets each servo's velocity for the next step from the forces of now.
  void drive_servos();
  void add_servo_motions(fem::Model& fm);
  std::vector<MeasureRegion> regions_;
  std::vector<VolumeMeasure> volumes_;
  std::vector<Clock> volume_clocks_;
  RadiusExpansion expansion_;
  size_t expansion_region_ = 0;  // index into regions_
  bool growing_ = false;
  double expansion_reached_ = -1.0, expansion_value_ = 0.0;
  double growth_error_ = 1.0;  // a held stress: the relative error of the last check, in [-1, 1]
  void start_expansion();
  Status grow();           // before a step
  void check_expansion();  // after a step
  std::vector<Clock> region_clocks_;
  bool measure_any_step_ = false;
  // Whether the step after this one ends on a region's output (or the run's end).
  bool measure_due_next() const;
  // The contacts of every coupling's last call, as the spheres feel them,
  // into `out` (cleared first).
  void surface_contacts(std::vector<PointContact>& out) const;
  std::vector<PointContact> growth_contacts_;  // scratch of grow(), kept between steps
  std::string error_;
  std::vector<std::string> warnings_;
  double initial_energy_ = 0.0;  // EnergyBalance::initial
  // The host surfaces' work on the spheres, by the trapezoidal rule on the
  // nodes' displacements (not their velocities: a host may give velocities
  // that are not its motion).
  double host_surface_work_ = 0.0;
  double peak_given_ = 0.0;  // the largest |initial + external| at a check
  BeforeStep before_step_ = nullptr;
  void* before_step_user_ = nullptr;
};

}  // namespace demfem::world
