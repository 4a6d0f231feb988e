#pragma once
// A whole run's engine: the DEM, the FE structures, the DE-to-surface
// couplings and the surfaces a host code moves, stepped together with one
// time step, with the result files of `demfem run` on demand. run_case and
// the C API both drive one. One step:
//   DEM step -> FE step -> host surfaces placed at t + dt -> coupling forces
//   (on both sides, for the next kick).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/core/simulation.hpp"
#include "demfem/coupling/coupling.hpp"
#include "demfem/fem/structure.hpp"
#include "demfem/io/deck.hpp"

namespace demfem::io {

// A surface mesh whose motion a host code owns (the C API's host surface):
// *MAT_NULL segments of their own FE part whose nodes the host places, in a
// DE-to-surface coupling with the coupled spheres.
struct HostSurfaceSpec {
  int32_t sphere_part = -1;                      // index into Model::parts; -1: every sphere
  std::vector<Vec3> x0;                          // [n] initial node positions
  std::vector<std::array<int32_t, 4>> segments;  // [m] 0-based rows of x0; [2] == [3]: a triangle
  double thickness = 0.0;
  double youngs = 2.1e11, poisson = 0.3;  // for the Hertz law's E*
  coupling::CouplingDefinition
      coupling;  // friction, damping, belt, SFP, SFT, BSORT (parts and spheres filled in)
};

// A coupling defined by calls: the spheres of a part (-1: all), resolved to
// node ids when the world is built.
struct CouplingSpec {
  int32_t sphere_part = -1;
  coupling::CouplingDefinition coupling;
};

// The node ids of the spheres of a part (-1: all), ascending; the part
// indices the same selection names (for spheres injected later).
std::vector<int64_t> sphere_ids(const Particles& p, int32_t part);
std::vector<int32_t> sphere_parts(size_t parts, int32_t part);

class World {
 public:
  // Builds everything (throws demfem::Error naming what is wrong) and
  // computes the forces of t = 0 with the couplings.
  World(Deck deck, std::vector<HostSurfaceSpec> hosts = {}, std::vector<CouplingSpec> couplings = {},
        coupling::BroadPhaseKind broad_phase = coupling::BroadPhaseKind::FclTree);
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

  Simulation& dem() { return *sim_; }
  const Simulation& dem() const { return *sim_; }
  const fem::Structure* fem() const { return fem_ ? &*fem_ : nullptr; }
  const std::vector<coupling::DeSurfaceCoupling>& couplings() const { return couplings_; }
  double time() const { return sim_->time(); }
  double dt() const { return sim_->dt(); }
  double stable_dt() const { return stable_dt_; }
  int64_t steps() const { return sim_->steps(); }
  double end_time() const { return end_time_; }
  int64_t surface_contacts() const;
  const std::string& last_error() const { return error_; }

  // The result files (glstat.csv, states.h5 + xdmf, rbforc.csv, rcforc.csv)
  // in dir; write_output appends a glstat row and/or a state. Throw Error.
  void open_output(const std::string& dir);
  void write_output(bool glstat, bool state);
  void close_output();
  bool output_open() const { return output_ != nullptr; }

 private:
  struct Host {
    uint32_t first = 0, nodes = 0;  // FE node indices [first, first + nodes)
    size_t coupling = 0;            // index into couplings_
    std::vector<Vec3> x0, v0, x1, v1;
    double t0 = 0.0, t1 = 0.0;
    bool secant = false;             // no velocities given: (x1 - x0) / (t1 - t0)
    std::vector<Vec3> f_sum, m_sum;  // over the interval's steps
    int64_t f_count = 0;
  };
  void place_hosts();
  void add_host_forces();
  void reset_host_forces();
  Status step_once(bool energy);
  struct Output;

  std::optional<Simulation> sim_;
  std::optional<fem::Structure> fem_;
  std::vector<coupling::DeSurfaceCoupling> couplings_;
  std::vector<Host> hosts_;
  double stable_dt_ = 0.0;
  double end_time_ = 0.0;
  std::string error_;
  std::unique_ptr<Output> output_;
  BeforeStep before_step_ = nullptr;
  void* before_step_user_ = nullptr;
};

}  // namespace demfem::io
