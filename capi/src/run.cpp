// The running phase: initialize, step, the host coupling (push cycle and
// callback), global quantities and output.
#include <algorithm>
#include <cmath>

#include "demfem/io/run_case.hpp"
#include "handle.hpp"

namespace demfem::capi {
namespace {

// World's before-step hook: asks the host, surface by surface, where its
// nodes will be at t + dt, handing it the forces of the last step.
Status ask_host(void* user, world::World& world, double dt) {
  Handle* w = static_cast<Handle*>(user);
  for (size_t s = 0; s < world.host_surfaces(); ++s) {
    const size_t n = world.host_nodes(s);
    w->cb_forces.resize(3 * n);
    w->cb_x.resize(3 * n);
    w->cb_v.resize(3 * n);
    world.host_forces(s, w->cb_forces.data(), nullptr);
    world.host_state(s, w->cb_x.data(), w->cb_v.data());
    w->locked = true;
    const demfem_status st =
        w->callback(w->callback_user, make_id(w, Kind::HostSurface, s), world.time(), dt,
                    static_cast<int64_t>(n), w->cb_forces.data(), w->cb_x.data(), w->cb_v.data());
    w->locked = false;
    if (st != DEMFEM_STATUS_OK)
      return world.fail(Status::CallbackFailed,
                        "the host callback for surface " + std::to_string(s + 1) + " returned status " +
                            std::to_string(st) + " (" + demfem_status_message(st) + ") at step " +
                            std::to_string(world.steps() + 1) + ", time " + std::to_string(world.time()) +
                            "; the step was not taken");
    const Status target = world.set_host_target(s, w->cb_x.data(), w->cb_v.data());
    if (target != Status::Ok) return target;
  }
  world.begin_host_interval(dt);
  return Status::Ok;
}

void step_or_fail(world::World& world, bool energy) {
  const Status s = world.step(energy);
  if (s != Status::Ok) fail(to_c(s), world.last_error());
}

size_t host_index(const Handle* w, demfem_id surface) {
  return index_of(w, surface, Kind::HostSurface, w->world ? w->world->host_surfaces() : w->model.hosts.size(),
                  "surface");
}

void need_node_count(const world::World& world, size_t s, int64_t count) {
  if (count != static_cast<int64_t>(world.host_nodes(s)))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, "count is " + std::to_string(count) + ", the surface has " +
                                             std::to_string(world.host_nodes(s)) + " nodes");
}

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_world_initialize(demfem_world* c_world) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_initialize", [&] {
    need_building(world);
    // A copy: on failure the world stays in the building phase with its model.
    world::WorldModel model = world->model;
    // A host measures when it likes: the contact forces of every step are kept.
    model.measure_any_step = !model.measure_regions.empty();
    // The couplings added by calls: their spheres are the parts they name,
    // those injected later included.
    for (const CouplingSpec& c : world->couplings) {
      model.couplings.push_back(c.coupling);
      model.couplings.back().sphere_parts = world::sphere_parts(model.dem.parts.size(), c.sphere_part);
    }
    world->world = std::make_unique<world::World>(std::move(model), world->broad_phase);
    if (world->callback) world->world->set_before_step(ask_host, world);
    // The model now lives in the engine.
    world->model = world::WorldModel{};
    world->couplings.clear();
  });
}

demfem_status demfem_world_step(demfem_world* c_world, int64_t steps) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_step", [&] {
    world::World& w = need_running_unlocked(world);
    need_count(steps, "steps");
    // The last step sums the contacts' elastic energy, so demfem_world_stats has it.
    for (int64_t k = 0; k < steps; ++k) step_or_fail(w, k + 1 == steps);
  });
}

demfem_status demfem_world_step_to(demfem_world* c_world, double time, int64_t* steps_taken) {
  auto* world = handle(c_world);
  if (steps_taken) *steps_taken = 0;
  return guard(world, "demfem_world_step_to", [&] {
    world::World& w = need_running_unlocked(world);
    need_finite(time, "time");
    while (w.time() < time - 1e-9 * w.dt()) {
      const bool last = w.time() + w.dt() >= time - 1e-9 * w.dt();
      step_or_fail(w, last);
      if (steps_taken) ++*steps_taken;
    }
  });
}

demfem_status demfem_world_run(demfem_world* c_world, const char* out_dir) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_run", [&] {
    world::World& w = need_running_unlocked(world);
    need(out_dir, "out_dir");
    io::RunOptions opt;
    opt.out_dir = out_dir;
    const io::Summary s = io::run_world(w, opt);
    if (s.status != "ok") fail(to_c(s.code == Status::Ok ? Status::InternalError : s.code), s.message);
  });
}

demfem_status demfem_world_time(const demfem_world* c_world, double* time) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_time", [&] {
    const world::World& w = need_running(world);
    need(time, "time");
    *time = w.time();
  });
}

demfem_status demfem_world_time_step(const demfem_world* c_world, double* dt) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_time_step", [&] {
    const world::World& w = need_running(world);
    need(dt, "dt");
    *dt = w.dt();
  });
}

demfem_status demfem_world_steps(const demfem_world* c_world, int64_t* steps) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_steps", [&] {
    const world::World& w = need_running(world);
    need(steps, "steps");
    *steps = w.steps();
  });
}

demfem_status demfem_world_stats(const demfem_world* c_world, demfem_stats* stats) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_stats", [&] {
    const world::World& w = need_running(world);
    need(stats, "stats");
    if (stats->size < static_cast<int64_t>(sizeof(int64_t)) ||
        stats->size > static_cast<int64_t>(sizeof(demfem_stats)))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "stats->size must be set to sizeof(demfem_stats)");
    const Simulation& dem = w.dem();
    const Energies e = dem.energies();
    const fem::FemEnergies fe = w.fem() ? w.fem()->energies() : fem::FemEnergies{};
    demfem_stats s{};
    s.size = stats->size;
    s.time = w.time();
    s.steps = w.steps();
    s.particles = static_cast<int64_t>(dem.size());
    s.contacts = dem.contacts();
    s.wall_contacts = dem.wall_contact_count();
    s.surface_contacts = w.surface_contacts();
    s.removed = dem.removed();
    s.kinetic_energy = e.kinetic;
    s.rotational_energy = e.rotational;
    s.elastic_energy = e.elastic;
    s.fe_internal_energy = fe.internal;
    s.fe_kinetic_energy = fe.kinetic;
    s.fe_external_work = fe.external;
    s.injected = dem.injected();
    s.bonds = dem.bonds().stats().intact;
    s.broken_bonds = dem.bonds().stats().broken;
    s.injected_mass = dem.injected_mass();
    s.removed_mass = dem.removed_mass();
    s.bond_released_energy = dem.bonds().stats().released_energy;
    const world::EnergyBalance b = w.energy_balance();
    s.total_energy = b.total();
    s.external_work = b.external;
    s.dissipated_energy = b.dissipated();
    std::memcpy(stats, &s, static_cast<size_t>(stats->size));
  });
}

demfem_status demfem_host_surface_set_state(demfem_world* c_world, demfem_id surface, int64_t count,
                                            const double* positions, const double* velocities) {
  auto* world = handle(c_world);
  return guard(world, "demfem_host_surface_set_state", [&] {
    world::World& w = need_running_unlocked(world);
    const size_t s = host_index(world, surface);
    need_node_count(w, s, count);
    need(positions, "positions");
    const Status st = w.set_host_target(s, positions, velocities);
    if (st != Status::Ok) fail(to_c(st), w.last_error());
  });
}

demfem_status demfem_world_advance(demfem_world* c_world, double host_dt, int64_t* substeps) {
  auto* world = handle(c_world);
  if (substeps) *substeps = 0;
  return guard(world, "demfem_world_advance", [&] {
    world::World& w = need_running_unlocked(world);
    int64_t n = 0;
    const Status st = w.advance(host_dt, n);
    if (substeps) *substeps = n;
    if (st != Status::Ok) fail(to_c(st), w.last_error());
  });
}

demfem_status demfem_host_surface_forces(const demfem_world* c_world, demfem_id surface, int64_t count,
                                         double* forces, double* moments) {
  auto* world = handle(c_world);
  return guard(world, "demfem_host_surface_forces", [&] {
    const world::World& w = need_running(world);
    const size_t s = host_index(world, surface);
    need_node_count(w, s, count);
    need(forces, "forces");
    w.host_forces(s, forces, moments);
  });
}

demfem_status demfem_world_set_host_callback(demfem_world* c_world, demfem_host_callback callback,
                                             void* user) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_set_host_callback", [&] {
    need_world(world);
    if (world->locked) fail(DEMFEM_STATUS_LOCKED, "the callback cannot be changed from inside itself");
    world->callback = callback;
    world->callback_user = user;
    if (world->world) world->world->set_before_step(callback ? ask_host : nullptr, world);
  });
}

demfem_status demfem_output_open(demfem_world* c_world, const char* out_dir) {
  auto* world = handle(c_world);
  return guard(world, "demfem_output_open", [&] {
    world::World& w = need_running_unlocked(world);
    need(out_dir, "out_dir");
    // Closing writes the XDMF index: if that fails, the files are let go all the same.
    if (std::unique_ptr<io::OutputFiles> old = std::move(world->output)) old->close();
    world->output = std::make_unique<io::OutputFiles>(w, out_dir);
    world->output->write(w, w.all_outputs());
  });
}

demfem_status demfem_output_write(demfem_world* c_world) {
  auto* world = handle(c_world);
  return guard(world, "demfem_output_write", [&] {
    world::World& w = need_running_unlocked(world);
    if (!world->output) fail(DEMFEM_STATUS_WRONG_PHASE, "no output is open: call demfem_output_open first");
    world->output->write(w, w.all_outputs());
  });
}

demfem_status demfem_output_close(demfem_world* c_world) {
  auto* world = handle(c_world);
  return guard(world, "demfem_output_close", [&] {
    need_running_unlocked(world);
    if (std::unique_ptr<io::OutputFiles> old = std::move(world->output)) old->close();
  });
}

}  // extern "C"
