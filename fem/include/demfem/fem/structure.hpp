#pragma once
// The FE world: nodes, element blocks and rigid bodies advanced by central
// differences (the leapfrog form of the DEM core's velocity Verlet). One step:
//   kick (v += dt a, a half step on the first; rigid bodies as a whole;
//   constraints and prescribed motions) -> drift (x += dt v) -> forces
//   (external loads, then each element block's internal forces).
// External forces added between steps (by a coupling) go into
// external_force() / external_moment() after compute_forces() and before the
// next step(); they are cleared by the step.
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "demfem/base/state_archive.hpp"
#include "demfem/base/status.hpp"
#include "demfem/base/vec3.hpp"
#include "demfem/fem/discrete.hpp"
#include "demfem/fem/membrane.hpp"
#include "demfem/fem/model.hpp"
#include "demfem/fem/rigid_body.hpp"
#include "demfem/fem/shell_bt.hpp"

namespace demfem::fem {

// Energies since the start, by the trapezoidal rule on the work of each force
// over each step. Balance: internal + kinetic + damping - external = the
// initial kinetic energy plus the strain energy pre-tensioned discrete
// elements hold at t = 0 (OFFSET), which `internal` starts from.
struct FemEnergies {
  double internal = 0.0;   // work of the element forces (hourglass included), from the initial strain energy
  double hourglass = 0.0;  // work of the hourglass forces alone
  double kinetic = 0.0;    // of the deformable nodes and the rigid bodies, at time t
  double external = 0.0;   // work of loads, body loads, constraints and prescribed motions
  double damping = 0.0;    // dissipated by *DAMPING_GLOBAL
};

// The resultant of the forces and moments applied to a rigid part in the
// last force evaluation (loads and couplings, not the constraint reactions),
// the moment about its centre of mass (rbforc.csv).
struct RigidResultant {
  int64_t part_id = 0;
  Vec3 force;
  Vec3 moment;
};

class Structure {
 public:
  // Validates the model, builds the element blocks and rigid bodies, lumps
  // the masses, computes the first forces and the stable step. Throws
  // demfem::Error naming the element, node or part.
  // `loading` (curves, body loads) and `tssfac` are the run's, which a
  // World shares with the DEM.
  explicit Structure(Model model, Loading loading = {}, double tssfac = 0.9);

  // TSSFAC times the smallest element step (infinite with no deformable element).
  double stable_time_step() const;
  // The step used from now on (the DEM and FE share one: the smaller wins).
  // Subcycled membranes (*CONTROL_SUBCYCLE) update at the next step.
  void set_time_step(double dt) {
    if (dt != dt_) next_update_ = std::min(next_update_, steps_ + 1);
    dt_ = dt;
  }
  double dt() const { return dt_; }

  // Advances one step. Never throws; an inverted element or a non-finite
  // state returns a status with a message in last_error().
  Status step();

  double time() const { return time_; }
  int64_t steps() const { return steps_; }
  // Membrane quad integration points folded (turned against their element's
  // normal: a membrane folds as a fabric does) at the last force
  // computation, and the most at any step of the run.
  int64_t folded_points() const { return folded_points_; }
  // Steps between the membranes' force updates (*CONTROL_SUBCYCLE): 1
  // without subcycling; else the n of the current interval.
  int64_t membrane_substeps() const { return substeps_; }
  int64_t most_folded_points() const { return most_folded_points_; }
  const Loading& loading() const { return loading_; }
  const Model& model() const { return model_; }
  size_t nodes() const { return x_.size(); }
  // Positions at t; velocities at t - dt/2 once started (synchronous ones
  // by synchronous_velocity()).
  const std::vector<Vec3>& positions() const { return x_; }
  const std::vector<Vec3>& velocities() const { return v_; }
  const std::vector<Vec3>& angular_velocities() const { return w_; }
  Vec3 synchronous_velocity(size_t node) const;
  const std::vector<double>& nodal_mass() const { return mass_; }
  // 1 / the node's mass as a force on it sees it: 0 for a node that follows
  // a rigid body (the body's mass is far larger) or is fixed in x, y and z.
  double free_inverse_mass(size_t node) const {
    return body_of_node_[node] >= 0 || (fixed_[node] & 7u) == 7u ? 0.0 : inv_mass_[node];
  }
  // A node of a rigid body held in all six components and driven by no
  // prescribed motion (a hopper's wall): it never moves, and a force on it
  // does no work.
  bool node_anchored(size_t node) const {
    return body_of_node_[node] >= 0 && body_anchored_[static_cast<size_t>(body_of_node_[node])];
  }
  // For the stable step of contacts on the node: free_inverse_mass, and for a
  // node of a rigid body a bound on what a force there moves (1/M + d^2/I_min).
  double contact_inverse_mass(size_t node) const {
    return body_of_node_[node] >= 0 ? body_contact_inv_mass_[node] : free_inverse_mass(node);
  }
  // Forces (and moments) at t: internal (elements, as they act on the nodes)
  // and external (loads, couplings).
  const std::vector<Vec3>& internal_force() const { return fint_; }
  std::vector<Vec3>& external_force() { return fext_; }
  std::vector<Vec3>& external_moment() { return mext_; }
  const std::vector<Vec3>& external_force() const { return fext_; }
  const std::vector<Vec3>& external_moment() const { return mext_; }
  // Whoever adds external forces between steps adds the work of their second
  // half step too (dt/2 times their power with the current velocities): the
  // step counts the first half itself, as for every external force.
  void add_external_work(double work) { work_.external += work; }
  // The velocity of servo motion k (model().motions[k].servo) over the next
  // step; 0 until set.
  void set_servo_velocity(size_t motion, double v) { servo_velocity_[motion] = v; }
  double servo_velocity(size_t motion) const { return servo_velocity_[motion]; }
  // A node of a *MAT_NULL part that a host drives (fixed in x, y and z, so
  // the step never kicks it): its position and velocity, set after step().
  void drive_node(size_t node, const Vec3& x, const Vec3& v) {
    x_[node] = x;
    v_[node] = v;
  }

  const std::vector<MembraneBlock>& membranes() const { return membranes_; }
  const std::vector<ShellBlock>& shells() const { return shells_; }
  const std::vector<RigidBody>& rigid_bodies() const { return bodies_; }
  const DiscreteSet& discretes() const { return discretes_; }
  // The body a rigid part moves as; nullptr if the part is not a rigid body.
  const RigidBody* rigid_body_of_part(int32_t part) const {
    for (size_t b = 0; b < bodies_.size(); ++b)
      if (body_part_[b] == part) return &bodies_[b];
    return nullptr;
  }
  std::vector<RigidResultant> rigid_resultants() const;
  // Element k of model().blocks[block]: its stress and strain as the kernel
  // reports them (global axes: xx, yy, zz, xy, yz, zx); zero for rigid parts.
  void element_output(size_t block, size_t k, double stress[6], double strain[6]) const;
  // Total number of elements in all blocks.
  size_t elements() const;
  FemEnergies energies() const;

  bool locked() const { return locked_; }
  const std::string& last_error() const { return error_; }

  // The run state (base/state_archive.hpp): the nodes' positions and
  // velocities (at the half step once started), the forces of now the next
  // kick uses (the couplings' included), the subcycle's interval and held
  // forces, the servo velocities, the energy accumulators, and each
  // element block's and rigid body's own state. The masses, constraints and
  // reference geometry are the model's.
  template <class A>
  void archive(A& a) {
    a("time", time_);
    a("dt", dt_);
    a("steps", steps_);
    a("started", started_);
    a("x", x_);
    a("v", v_);
    a("w", w_);
    a("fint", fint_);
    a("mint", mint_);
    a("fext", fext_);
    a("mext", mext_);
    a("gravity", gravity_);
    a("servo_velocity", servo_velocity_);
    a("folded_points", folded_points_);
    a("most_folded_points", most_folded_points_);
    a("subcycle/substeps", substeps_);
    a("subcycle/next_update", next_update_);
    a("subcycle/last_update", last_update_);
    a("subcycle/fint_held", fint_held_);
    a("subcycle/fext_held", fext_held_);
    a("work/internal", work_.internal);
    a("work/hourglass", work_.hourglass);
    a("work/external", work_.external);
    a("work/damping", work_.damping);
    a("initial_kinetic", initial_kinetic_);
    for (size_t k = 0; k < membranes_.size(); ++k) {
      auto b = prefixed(a, "membranes/" + std::to_string(k) + "/");
      membranes_[k].archive(b);
    }
    for (size_t k = 0; k < shells_.size(); ++k) {
      auto b = prefixed(a, "shells/" + std::to_string(k) + "/");
      shells_[k].archive(b);
    }
    for (size_t k = 0; k < bodies_.size(); ++k) {
      auto b = prefixed(a, "rigid_bodies/" + std::to_string(k) + "/");
      bodies_[k].archive(b);
    }
  }

  // After a checkpoint was read into the state: what follows from it.
  void restored() {
    for (RigidBody& b : bodies_) b.restored();
  }

  // Recomputes the forces at the current state (loads, then elements); a
  // coupling or a host that changed positions may call it. Subcycled
  // membranes (*CONTROL_SUBCYCLE) start a new interval here.
  Status compute_forces();

 private:
  Status fail(Status s, std::string msg);
  // The forces of the step (new_interval false: subcycled membranes update
  // when their interval is over) or of compute_forces (true).
  Status evaluate_forces(bool new_interval);
  // Sum over the nodes of f . v + m . w: internal (element forces) and
  // external (loads, couplings, gravity) power at the current arrays.
  void add_half_step_work();
  void body_resultant(size_t b, Vec3& force, Vec3& moment) const;
  // *CONTROL_SUBCYCLE (structure_subcycle.cpp): the pressures it holds, the
  // steps of the next interval, and the membranes' forces and held
  // pressures at the positions predicted half an interval ahead, into
  // fint_held_ and fext_held_, when an interval starts.
  void mark_held_pressures();
  int64_t choose_substeps() const;
  Status update_held_forces();
  Vec3 synchronous_angular_velocity(size_t node) const;

  Model model_;
  Loading loading_;
  double tssfac_ = 0.9;
  std::vector<MembraneBlock> membranes_;
  std::vector<ShellBlock> shells_;
  DiscreteSet discretes_;  // *ELEMENT_DISCRETE springs and dashpots
  std::vector<RigidBody> bodies_;
  std::vector<int32_t> body_part_;  // [bodies] part index
  // [blocks] which kernel holds the block: 0 membrane, 1 shell, 2 rigid; and its index.
  std::vector<std::pair<int, size_t>> block_kernel_;
  // Per node: -1 deformable, else the rigid body it follows.
  std::vector<int32_t> body_of_node_;
  std::vector<Vec3> offset_;                       // [n] reference offset from the body centre (rigid nodes)
  std::vector<uint32_t> body_start_, body_nodes_;  // CSR: the nodes of each body
  std::vector<unsigned> body_fixed_t_, body_fixed_r_;  // [bodies] CON1/CON2 masks
  std::vector<uint8_t> body_driven_;                   // [bodies] constrained or prescribed
  std::vector<uint8_t> body_anchored_;  // [bodies] held in all six components, no prescribed motion
  std::vector<uint32_t> moving_nodes_;  // the nodes not of an anchored body, ascending
  std::vector<Vec3> x_, v_, w_;
  std::vector<Vec3> fint_, mint_, fext_, mext_;
  std::vector<double> mass_, inv_mass_, rot_inertia_, inv_rot_inertia_;
  std::vector<double> body_contact_inv_mass_;  // [n] for nodes of rigid bodies (contact_inverse_mass)
  std::vector<unsigned> fixed_;                // [n] constraint bits
  std::vector<double> q_before_;        // [motions] scratch: a nodal motion's component before the kick
  std::vector<double> servo_velocity_;  // [motions] of the servo motions
  Vec3 gravity_;                        // body acceleration of the last force evaluation
  double dt_ = 0.0;
  double time_ = 0.0;
  int64_t steps_ = 0;
  int64_t folded_points_ = 0, most_folded_points_ = 0;
  // Subcycling: steps per interval, the step the next interval starts and
  // the last one started; the membranes' forces and the held pressures of
  // the interval; scratch positions; [pressures] held (all nodes on membranes).
  int64_t substeps_ = 1, next_update_ = 0, last_update_ = 0;
  std::vector<Vec3> fint_held_, fext_held_, x_ahead_;
  std::vector<uint8_t> held_pressure_;
  bool subcycled_ = false;  // K > 1 and a membrane
  bool started_ = false;
  bool locked_ = false;
  std::string error_;
  FemEnergies work_;  // accumulated (kinetic filled in by energies())
  double initial_kinetic_ = 0.0;
  double initial_internal_ = 0.0;  // the strain energy discrete elements hold at t = 0 (OFFSET)
};

}  // namespace demfem::fem
