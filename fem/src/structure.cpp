#include "demfem/fem/structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "demfem/fem/segment_pressure.hpp"

namespace demfem::fem {
namespace {

std::string node_name(const Model& m, size_t i) { return "node " + std::to_string(m.node_id[i]); }

double curve_value(const Loading& l, int curve, double t) { return l.curve_value(curve, t, 1.0); }

// LS-DYNA dof 1-3 / 5-7 -> (rotation?, axis).
int dof_axis(int dof) { return dof <= 3 ? dof - 1 : dof - 5; }
bool dof_rotation(int dof) { return dof >= 5; }

bool active(const PrescribedMotion& pm, double t) { return t >= pm.birth && t <= pm.death; }

// The velocity a prescribed motion asks for over the step [t, t + dt]:
// VAD 0 the curve at mid-step, VAD 2 the secant of the displacement (so the
// position follows the curve exactly), VAD 1 the current value kicked by
// the curve's acceleration.
double prescribed_velocity(const Loading& m, const PrescribedMotion& pm, double t, double kick, double dt,
                           double current) {
  switch (pm.vad) {
    case 0:
      return pm.scale * curve_value(m, pm.curve, t + 0.5 * dt);
    case 2:
      return pm.scale * (curve_value(m, pm.curve, t + dt) - curve_value(m, pm.curve, t)) / dt;
    default:
      return current + kick * pm.scale * curve_value(m, pm.curve, t);
  }
}

}  // namespace

Structure::Structure(Model model, Loading loading, double tssfac)
    : model_(std::move(model)), loading_(std::move(loading)), tssfac_(tssfac) {
  model_.validate(loading_);
  if (!(tssfac_ > 0.0 && tssfac_ <= 1.0))
    throw Error(Status::InvalidInput, "*CONTROL_TIMESTEP: TSSFAC must lie in (0, 1]");
  const size_t n = model_.nodes();
  x_ = model_.x0;
  v_ = model_.v0;
  w_ = model_.w0;
  fint_.assign(n, {});
  mint_.assign(n, {});
  fext_.assign(n, {});
  mext_.assign(n, {});
  mass_.assign(n, 0.0);
  servo_velocity_.assign(model_.motions.size(), 0.0);
  rot_inertia_.assign(n, 0.0);
  fixed_.assign(n, 0u);
  body_of_node_.assign(n, -1);
  offset_.assign(n, {});

  std::vector<std::vector<uint32_t>> nodes_of_body;
  for (const ElementBlock& block : model_.blocks) {
    const Part& part = model_.parts[static_cast<size_t>(block.part)];
    const Material& mat = model_.materials[static_cast<size_t>(part.material)];
    if (mat.kind == MaterialKind::Null) {
      block_kernel_.emplace_back(3, 0);  // a contact surface: no forces, no mass
    } else if (mat.kind == MaterialKind::Rigid) {
      MassProperties mp;
      if (part.given_inertia) {
        mp.mass = part.mass;
        mp.centre = part.centre;
        mp.inertia = part.inertia;
      } else {
        mp = shell_mass_properties(block, mat.density, x_.data());
      }
      const int32_t b = static_cast<int32_t>(bodies_.size());
      block_kernel_.emplace_back(2, bodies_.size());
      bodies_.emplace_back(mp);
      body_part_.push_back(block.part);
      body_fixed_t_.push_back(mat.cmo == 1 ? axis_mask(mat.con1) : 0u);
      body_fixed_r_.push_back(mat.cmo == 1 ? axis_mask(mat.con2) : 0u);
      body_driven_.push_back(body_fixed_t_.back() != 0 || body_fixed_r_.back() != 0);
      nodes_of_body.emplace_back();
      for (size_t k = 0; k < block.size(); ++k) {
        // Lumped shares only weigh the initial velocity and carry no force.
        const double share = mat.density * block.thickness[k] / (block.triangle(k) ? 3.0 : 4.0);
        (void)share;
        for (int32_t a : block.node[k]) {
          const int32_t other = body_of_node_[static_cast<size_t>(a)];
          if (other >= 0 && other != b)
            throw Error(
                Status::InvalidInput,
                node_name(model_, static_cast<size_t>(a)) + " belongs to two rigid parts (" +
                    std::to_string(
                        model_.parts[static_cast<size_t>(body_part_[static_cast<size_t>(other)])].id) +
                    " and " + std::to_string(part.id) + "); merge them into one part");
          if (other < 0) nodes_of_body.back().push_back(static_cast<uint32_t>(a));
          body_of_node_[static_cast<size_t>(a)] = b;
        }
      }
    } else if (part.formulation == Formulation::Membrane) {
      block_kernel_.emplace_back(0, membranes_.size());
      membranes_.emplace_back(block, mat, x_.data());
      membranes_.back().lump_mass(mass_.data());
    } else {
      block_kernel_.emplace_back(1, shells_.size());
      shells_.emplace_back(block, mat, part.section, part.hourglass, x_.data(), model_.bulk_viscosity);
      shells_.back().lump_mass(mass_.data(), rot_inertia_.data());
    }
  }
  mark_held_pressures();
  // The nodes of each body, in CSR; their offsets in the reference orientation.
  body_start_.assign(1, 0);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    std::sort(nodes_of_body[b].begin(), nodes_of_body[b].end());
    Vec3 momentum, spin;
    double weight = 0.0;
    for (uint32_t i : nodes_of_body[b]) {
      body_nodes_.push_back(i);
      offset_[i] = x_[i] - bodies_[b].centre();
      momentum += v_[i];
      spin += w_[i];
      weight += 1.0;
    }
    body_start_.push_back(static_cast<uint32_t>(body_nodes_.size()));
    // Initial motion: the mean of the nodes' initial velocities (a uniform
    // *INITIAL_VELOCITY) and angular velocities (INITIAL_VELOCITY_GENERATION).
    if (weight > 0.0) {
      bodies_[b].set_velocity_components((1.0 / weight) * momentum, 7u);
      bodies_[b].set_angular_velocity_components((1.0 / weight) * spin, 7u);
    }
    const Vec3 v = bodies_[b].velocity(), w = bodies_[b].angular_velocity();
    Vec3 vh = v, wh = w;
    for (int k = 0; k < 3; ++k) {
      if (body_fixed_t_[b] & (1u << k)) vh[k] = 0.0;
      if (body_fixed_r_[b] & (1u << k)) wh[k] = 0.0;
    }
    bodies_[b].set_velocity_components(vh, 7u);
    bodies_[b].set_angular_velocity_components(wh, 7u);
    for (uint32_t i : nodes_of_body[b]) {
      v_[i] = bodies_[b].point_velocity(offset_[i]);
      w_[i] = bodies_[b].angular_velocity();
    }
  }
  for (const NodeConstraint& c : model_.constraints) {
    if (body_of_node_[static_cast<size_t>(c.node)] >= 0)
      throw Error(Status::InvalidInput, "*BOUNDARY_SPC: " + node_name(model_, static_cast<size_t>(c.node)) +
                                            " belongs to a rigid part; constrain the part with CON1/CON2 of "
                                            "*MAT_RIGID");
    fixed_[static_cast<size_t>(c.node)] |= c.fixed;
  }
  for (const PrescribedMotion& pm : model_.motions) {
    if (pm.rigid_part >= 0) {
      for (size_t b = 0; b < bodies_.size(); ++b)
        if (body_part_[b] == pm.rigid_part) body_driven_[b] = 1;
    } else if (body_of_node_[static_cast<size_t>(pm.node)] >= 0) {
      throw Error(Status::InvalidInput,
                  "*BOUNDARY_PRESCRIBED_MOTION_NODE: " + node_name(model_, static_cast<size_t>(pm.node)) +
                      " belongs to a rigid part; use *BOUNDARY_PRESCRIBED_MOTION_RIGID");
    }
  }
  // A body held in all six components and driven by no prescribed motion
  // never moves (a hopper's or a chute's wall): its step is skipped, and
  // its nodes, at rest, do no work.
  body_anchored_.assign(bodies_.size(), 0);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    bool prescribed = false;
    for (const PrescribedMotion& pm : model_.motions)
      prescribed = prescribed || pm.rigid_part == body_part_[b];
    body_anchored_[b] = body_fixed_t_[b] == 7u && body_fixed_r_[b] == 7u && !prescribed;
  }
  moving_nodes_.clear();
  for (size_t i = 0; i < n; ++i)
    if (body_of_node_[i] < 0 || !body_anchored_[static_cast<size_t>(body_of_node_[i])])
      moving_nodes_.push_back(static_cast<uint32_t>(i));
  // What a contact force on a node of a free rigid body moves: at most
  // 1/M + d^2 / I_min (d its distance from the centre), each term only where
  // the body may translate or turn (constraints and prescribed motions hold
  // it). The stable step of the contacts needs it: a light body beside stiff
  // spheres went unstable while the step took it for infinitely heavy.
  body_contact_inv_mass_.assign(n, 0.0);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    unsigned hold_t = body_fixed_t_[b], hold_r = body_fixed_r_[b];
    for (const PrescribedMotion& pm : model_.motions)
      if (pm.rigid_part == body_part_[b]) (dof_rotation(pm.dof) ? hold_r : hold_t) |= 1u << dof_axis(pm.dof);
    const RigidBody& body = bodies_[b];
    for (size_t i = 0; i < n; ++i)
      if (body_of_node_[i] == static_cast<int32_t>(b))
        body_contact_inv_mass_[i] =
            (hold_t == 7u ? 0.0 : 1.0 / body.mass()) +
            (hold_r == 7u ? 0.0 : norm2(x_[i] - body.centre()) / body.smallest_moment());
  }
  inv_mass_.assign(n, 0.0);
  inv_rot_inertia_.assign(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (body_of_node_[i] >= 0) continue;
    if (mass_[i] > 0.0) inv_mass_[i] = 1.0 / mass_[i];
    if (rot_inertia_[i] > 0.0) {
      inv_rot_inertia_[i] = 1.0 / rot_inertia_[i];
    } else {
      w_[i] = {};  // membrane nodes carry no rotation
    }
    for (int k = 0; k < 3; ++k) {
      if (fixed_[i] & (1u << k)) v_[i][k] = 0.0;
      if (fixed_[i] & (8u << k)) w_[i][k] = 0.0;
    }
  }
  // The discrete elements: their nodes must carry mass (of the shells or
  // rigid bodies they join; a spring or dashpot has none).
  discretes_ = DiscreteSet(model_.discretes, model_.discrete_materials, loading_.curves, x_);
  for (const DiscreteElement& e : model_.discretes)
    for (const int32_t a : {e.n1, e.n2}) {
      const size_t i = static_cast<size_t>(a);
      if (body_of_node_[i] < 0 && mass_[i] == 0.0 && (fixed_[i] & 7u) != 7u)
        throw Error(Status::InvalidInput, "discrete element " + std::to_string(e.id) + ": " +
                                              node_name(model_, i) +
                                              " has no mass (no shell, membrane or rigid part uses it; a "
                                              "spring or damper adds none)");
    }
  // The first forces at dt = 0: the elements take no rate increment from
  // initial velocities before any node has moved.
  dt_ = 0.0;
  const Status s = compute_forces();
  if (s != Status::Ok) throw Error(s, error_);
  dt_ = stable_time_step();
  initial_internal_ = discretes_.initial_energy();
  initial_kinetic_ = energies().kinetic;
}

double Structure::stable_time_step() const {
  double dt = std::numeric_limits<double>::infinity();
  for (const MembraneBlock& b : membranes_) dt = std::min(dt, b.stable_time_step(x_.data()));
  for (const ShellBlock& b : shells_) dt = std::min(dt, b.stable_time_step(x_.data()));
  if (discretes_.size() > 0) {
    std::vector<double> inverse_mass(x_.size());
    std::vector<int64_t> unit(x_.size());  // the mass a node moves with: its body's, or its own
    for (size_t i = 0; i < x_.size(); ++i) {
      inverse_mass[i] = contact_inverse_mass(i);
      unit[i] = body_of_node_[i] >= 0 ? -1 - body_of_node_[i] : static_cast<int64_t>(i);
    }
    dt = std::min(dt, discretes_.stable_time_step(inverse_mass, unit));
  }
  return tssfac_ * dt;
}

Status Structure::fail(Status s, std::string msg) {
  error_ = std::move(msg);
  locked_ = false;
  return s;
}

void Structure::body_resultant(size_t b, Vec3& force, Vec3& moment) const {
  force = {};
  moment = {};
  const Vec3 c = bodies_[b].centre();
  for (uint32_t k = body_start_[b]; k < body_start_[b + 1]; ++k) {
    const uint32_t i = body_nodes_[k];
    const Vec3 f = fint_[i] + fext_[i];
    force += f;
    moment += cross(x_[i] - c, f) + mint_[i] + mext_[i];
  }
}

std::vector<RigidResultant> Structure::rigid_resultants() const {
  std::vector<RigidResultant> out(bodies_.size());
  for (size_t b = 0; b < bodies_.size(); ++b) {
    out[b].part_id = model_.parts[static_cast<size_t>(body_part_[b])].id;
    body_resultant(b, out[b].force, out[b].moment);
  }
  return out;
}

void Structure::add_half_step_work() {
  double p_int = 0.0, p_ext = 0.0;
  for (const uint32_t i : moving_nodes_) {
    p_int += dot(fint_[i], v_[i]) + dot(mint_[i], w_[i]);
    p_ext += dot(fext_[i], v_[i]) + dot(mext_[i], w_[i]);
  }
  for (const RigidBody& body : bodies_) p_ext += body.mass() * dot(gravity_, body.velocity());
  // Internal forces restore: the energy they store is minus their work.
  work_.internal -= 0.5 * dt_ * p_int;
  work_.external += 0.5 * dt_ * p_ext;
}

Status Structure::step() {
  locked_ = true;
  const double t = time_;
  const double kick = started_ ? dt_ : 0.5 * dt_;
  const size_t n = x_.size();
  const double damping = model_.damping.value * curve_value(loading_, model_.damping.curve, t);
  // Mass-proportional damping taken implicitly: v' = ((1 - c) v + kick a) / (1 + c).
  const double c_damp = 0.5 * damping * kick;
  double constraint_work = 0.0, damping_work = 0.0, vmax2 = 0.0;
  // The work of a reaction (a constraint or prescribed motion), counted as
  // every force is: its force R = J / kick times the half steps of motion on
  // either side of t (only the one after t on the first step).
  const double before = started_ ? 0.5 * dt_ / kick : 0.0, after = 0.5 * dt_ / kick;
  auto reaction_work = [&](const auto& impulse, const auto& q_old, const auto& q_new) {
    if constexpr (std::is_same_v<std::decay_t<decltype(impulse)>, double>)
      return impulse * (before * q_old + after * q_new);
    else
      return dot(impulse, before * q_old + after * q_new);
  };
  // The prescribed nodal components before the kick, for their reactions
  // (only those: copying every node's velocity each step cost more than
  // the kick of a large membrane).
  q_before_.resize(model_.motions.size());
  for (size_t m = 0; m < model_.motions.size(); ++m) {
    const PrescribedMotion& pm = model_.motions[m];
    if (pm.rigid_part >= 0) continue;
    const size_t i = static_cast<size_t>(pm.node);
    q_before_[m] = (dof_rotation(pm.dof) ? w_[i] : v_[i])[dof_axis(pm.dof)];
  }
  for (size_t i = 0; i < n; ++i) {
    if (body_of_node_[i] >= 0 || inv_mass_[i] == 0.0) continue;
    const Vec3 v_old = v_[i];
    Vec3 v =
        ((1.0 - c_damp) * v_old + (kick * inv_mass_[i]) * (fint_[i] + fext_[i])) * (1.0 / (1.0 + c_damp));
    if (damping > 0.0) {
      const Vec3 mid = 0.5 * (v + v_old);
      damping_work += damping * mass_[i] * norm2(mid) * kick;
    }
    if (fixed_[i] & 7u) {
      const Vec3 v_free = v;
      for (int k = 0; k < 3; ++k)
        if (fixed_[i] & (1u << k)) v[k] = 0.0;
      constraint_work += reaction_work(mass_[i] * (v - v_free), v_old, v);
    }
    v_[i] = v;
    vmax2 = std::max(vmax2, norm2(v));
    if (inv_rot_inertia_[i] > 0.0) {
      const Vec3 w_old = w_[i];
      Vec3 w = w_old + (kick * inv_rot_inertia_[i]) * (mint_[i] + mext_[i]);
      if (fixed_[i] & 56u) {
        const Vec3 w_free = w;
        for (int k = 0; k < 3; ++k)
          if (fixed_[i] & (8u << k)) w[k] = 0.0;
        constraint_work += reaction_work(rot_inertia_[i] * (w - w_free), w_old, w);
      }
      w_[i] = w;
    }
  }
  // Prescribed nodal motion overrides the kicked velocity.
  for (const PrescribedMotion& pm : model_.motions) {
    if (pm.rigid_part >= 0 || !active(pm, t)) continue;
    const size_t i = static_cast<size_t>(pm.node);
    const int k = dof_axis(pm.dof);
    double& q = dof_rotation(pm.dof) ? w_[i][k] : v_[i][k];
    const double m = dof_rotation(pm.dof) ? rot_inertia_[i] : mass_[i];
    const double target = pm.servo ? servo_velocity_[static_cast<size_t>(&pm - model_.motions.data())]
                                   : prescribed_velocity(loading_, pm, t, kick, dt_, q);
    const double q_old = q_before_[static_cast<size_t>(&pm - model_.motions.data())];
    constraint_work += reaction_work(m * (target - q), q_old, target);
    q = target;
  }
  // Rigid bodies: kick with the resultant of their nodes' forces and gravity,
  // hold constrained and prescribed components, drift.
  for (size_t b = 0; b < bodies_.size(); ++b) {
    if (body_anchored_[b]) continue;
    RigidBody& body = bodies_[b];
    Vec3 force, moment;
    body_resultant(b, force, moment);
    force += body.mass() * gravity_;
    unsigned hold_t = body_fixed_t_[b], hold_r = body_fixed_r_[b];
    const double ke0 = body_driven_[b] ? body.kinetic_energy() : 0.0;
    for (const PrescribedMotion& pm : model_.motions) {
      if (pm.rigid_part != body_part_[b] || !active(pm, t)) continue;
      const int k = dof_axis(pm.dof);
      auto target = [&](double current) {
        return pm.servo ? servo_velocity_[static_cast<size_t>(&pm - model_.motions.data())]
                        : prescribed_velocity(loading_, pm, t, kick, dt_, current);
      };
      if (dof_rotation(pm.dof)) {
        Vec3 w = body.angular_velocity();
        w[k] = target(w[k]);
        body.set_angular_velocity_components(w, 1u << k);
        hold_r |= 1u << k;
      } else {
        Vec3 v = body.velocity();
        v[k] = target(v[k]);
        body.set_velocity_components(v, 1u << k);
        hold_t |= 1u << k;
      }
    }
    const Vec3 v0 = body.velocity(), w0 = body.angular_velocity();
    body.kick_drift(force, moment, kick, dt_, hold_t, hold_r);
    if (body_driven_[b]) {
      // What the constraints and prescribed motions did: the change of
      // kinetic energy beyond the work of the applied resultant.
      const Vec3 vm = 0.5 * (v0 + body.velocity()), wm = 0.5 * (w0 + body.angular_velocity());
      constraint_work += body.kinetic_energy() - ke0 - kick * (dot(force, vm) + dot(moment, wm));
    }
    vmax2 = std::max(vmax2, norm2(body.velocity()));
    const Vec3 w = body.angular_velocity();
    for (uint32_t k = body_start_[b]; k < body_start_[b + 1]; ++k) {
      const uint32_t i = body_nodes_[k];
      x_[i] = body.point(offset_[i]);
      v_[i] = body.point_velocity(offset_[i]);
      w_[i] = w;
    }
  }
  started_ = true;
  if (!(vmax2 <= std::numeric_limits<double>::max())) {
    for (size_t i = 0; i < n; ++i)
      if (!finite(v_[i]) || !finite(w_[i])) {
        std::ostringstream os;
        os << node_name(model_, i) << " has a non-finite velocity at step " << steps_ + 1 << ", time " << t
           << " (the time step " << dt_ << " may be too large)";
        return fail(Status::NonFiniteState, os.str());
      }
  }
  work_.external += constraint_work;
  work_.damping += damping_work;
  add_half_step_work();  // forces of t with the velocities of t + dt/2
  for (size_t i = 0; i < n; ++i)
    if (body_of_node_[i] < 0) x_[i] += dt_ * v_[i];
  time_ += dt_;
  ++steps_;
  const Status s = evaluate_forces(false);
  if (s != Status::Ok) return s;
  add_half_step_work();  // forces of t + dt with the same velocities
  locked_ = false;
  return Status::Ok;
}

Status Structure::compute_forces() { return evaluate_forces(true); }

Status Structure::evaluate_forces(bool new_interval) {
  const size_t n = x_.size();
  const bool subcycled = subcycled_;
  if (subcycled) {
    if (new_interval || steps_ >= next_update_)
      if (const Status s = update_held_forces(); s != Status::Ok) return s;
    std::copy(fint_held_.begin(), fint_held_.end(), fint_.begin());
    std::copy(fext_held_.begin(), fext_held_.end(), fext_.begin());
  } else {
    std::fill(fint_.begin(), fint_.end(), Vec3{});
    std::fill(fext_.begin(), fext_.end(), Vec3{});
  }
  std::fill(mint_.begin(), mint_.end(), Vec3{});
  std::fill(mext_.begin(), mext_.end(), Vec3{});
  const double t = time_;
  gravity_ = loading_.body_acceleration(t);
  if (norm2(gravity_) > 0.0)
    for (size_t i = 0; i < n; ++i)
      if (body_of_node_[i] < 0) fext_[i] += mass_[i] * gravity_;
  for (const PointLoad& l : model_.point_loads) {
    const double value = l.scale * curve_value(loading_, l.curve, t);
    const size_t i = static_cast<size_t>(l.node);
    (dof_rotation(l.dof) ? mext_[i] : fext_[i])[dof_axis(l.dof)] += value;
  }
  for (const SegmentPressure& s : model_.pressures) {
    if (t < s.arrival) continue;
    if (subcycled && held_pressure_[static_cast<size_t>(&s - model_.pressures.data())]) continue;
    // The curve starts at the arrival time (a pressure pulse arriving at AT).
    const double p = s.scale * curve_value(loading_, s.curve, t - s.arrival);
    const Vec3 &x1 = x_[static_cast<size_t>(s.node[0])], &x2 = x_[static_cast<size_t>(s.node[1])],
               &x3 = x_[static_cast<size_t>(s.node[2])], &x4 = x_[static_cast<size_t>(s.node[3])];
    // The follower load, conservative however the segment warps (segment_pressure.hpp).
    const bool tri = s.node[2] == s.node[3];
    Vec3 f[4];
    add_segment_pressure(x1, x2, x3, x4, tri, p, f);
    for (int a = 0; a < (tri ? 3 : 4); ++a)
      fext_[static_cast<size_t>(s.node[static_cast<size_t>(a)])] += f[a];
  }
  ForceTotals totals;
  ElementFailure failure;
  if (!subcycled)
    for (MembraneBlock& b : membranes_)
      if (!b.add_forces(x_.data(), v_.data(), dt_, fint_.data(), totals, failure))
        return fail(Status::InvertedElement, failure.message);
  for (ShellBlock& b : shells_)
    if (!b.add_forces(x_.data(), v_.data(), w_.data(), dt_, fint_.data(), mint_.data(), totals, failure))
      return fail(Status::InvertedElement, failure.message);
  if (const int64_t bad = discretes_.add_forces(x_.data(), v_.data(), fint_.data()); bad >= 0)
    return fail(Status::NonFiniteState, "discrete element " +
                                            std::to_string(model_.discretes[static_cast<size_t>(bad)].id) +
                                            ": its force is not finite at time " + std::to_string(time_) +
                                            " (its nodes met, or the time step is too large)");
  if (started_) work_.hourglass -= dt_ * totals.hourglass_power;
  if (subcycled) return Status::Ok;  // the folds are counted at the interval's start
  folded_points_ = totals.folded_points;
  most_folded_points_ = std::max(most_folded_points_, folded_points_);
  return Status::Ok;
}

void Structure::element_output(size_t block, size_t k, double stress[6], double strain[6]) const {
  const auto [kind, index] = block_kernel_[block];
  if (kind == 0) return membranes_[index].element_output(k, x_.data(), stress, strain);
  if (kind == 1) return shells_[index].element_output(k, x_.data(), stress, strain);
  for (int c = 0; c < 6; ++c) stress[c] = strain[c] = 0.0;
}

size_t Structure::elements() const {
  size_t m = 0;
  for (const ElementBlock& b : model_.blocks) m += b.size();
  return m;
}

Vec3 Structure::synchronous_velocity(size_t i) const {
  if (!started_ || body_of_node_[i] >= 0 || inv_mass_[i] == 0.0) return v_[i];
  Vec3 v = v_[i] + (0.5 * dt_ * inv_mass_[i]) * (fint_[i] + fext_[i]);
  for (int k = 0; k < 3; ++k)
    if (fixed_[i] & (1u << k)) v[k] = 0.0;
  return v;
}

Vec3 Structure::synchronous_angular_velocity(size_t i) const {
  if (!started_ || body_of_node_[i] >= 0 || inv_rot_inertia_[i] == 0.0) return w_[i];
  Vec3 w = w_[i] + (0.5 * dt_ * inv_rot_inertia_[i]) * (mint_[i] + mext_[i]);
  for (int k = 0; k < 3; ++k)
    if (fixed_[i] & (8u << k)) w[k] = 0.0;
  return w;
}

FemEnergies Structure::energies() const {
  FemEnergies e = work_;
  e.internal += initial_internal_;
  e.kinetic = 0.0;
  for (size_t i = 0; i < x_.size(); ++i) {
    if (body_of_node_[i] >= 0) continue;
    e.kinetic += 0.5 * mass_[i] * norm2(synchronous_velocity(i)) +
                 0.5 * rot_inertia_[i] * norm2(synchronous_angular_velocity(i));
  }
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& body = bodies_[b];
    Vec3 force, moment;
    body_resultant(b, force, moment);
    force += body.mass() * gravity_;
    Vec3 v = started_ ? body.velocity() + (0.5 * dt_ / body.mass()) * force : body.velocity();
    for (int k = 0; k < 3; ++k)
      if (body_fixed_t_[b] & (1u << k)) v[k] = 0.0;
    e.kinetic +=
        0.5 * body.mass() * norm2(v) + (body.kinetic_energy() - 0.5 * body.mass() * norm2(body.velocity()));
  }
  return e;
}

}  // namespace demfem::fem
