#include "demfem/io/run_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>

namespace demfem::io {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::string default_output_dir(const std::string& deck_path) {
  std::filesystem::path p(deck_path);
  p.replace_extension(".out");
  return p.string();
}

namespace {

// summary.json is written for every run, failed ones too.
Summary finish(const std::string& dir, Summary s) {
  try {
    write_summary(dir + "/summary.json", s);
  } catch (const Error& e) {
    if (s.status == "ok") {
      s.status = "error";
      s.message = e.what();
    }
  }
  return s;
}

bool make_output_dir(const std::string& dir, Summary& sum) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return true;
  sum.status = "error";
  sum.code = Status::IoError;
  sum.message = dir + ": cannot create the output directory: " + ec.message();
  return false;
}

}  // namespace

Summary run_case(world::WorldModel model, const RunOptions& opt) {
  if (opt.log)
    for (const std::string& w : model.warnings) std::fprintf(opt.log, "demfem: warning: %s\n", w.c_str());
  Summary sum;
  if (!make_output_dir(opt.out_dir, sum)) return sum;
  std::unique_ptr<world::World> world;
  try {
    world = std::make_unique<world::World>(std::move(model));
  } catch (const Error& e) {
    sum.status = "error";
    sum.message = e.what();
    return finish(opt.out_dir, sum);
  } catch (const std::exception& e) {  // e.g. std::bad_alloc: still no throw
    sum.status = "error";
    sum.message = std::string("internal error: ") + e.what();
    return finish(opt.out_dir, sum);
  }
  return run_world(*world, opt);
}

Summary run_world(world::World& world_, const RunOptions& opt) {
  world::World* world = &world_;
  Summary sum;
  if (!make_output_dir(opt.out_dir, sum)) return sum;
  const double end_time = world->end_time();
  Simulation* sim = &world->dem();
  sum.dt = sim->dt();
  sum.particles = static_cast<int64_t>(sim->size());
  if (const fem::Structure* fe = world->fem()) {
    sum.fe_nodes = static_cast<int64_t>(fe->nodes());
    sum.fe_elements = static_cast<int64_t>(fe->elements());
    sum.rigid_bodies = static_cast<int64_t>(fe->rigid_bodies().size());
  }
  sum.couplings = static_cast<int64_t>(world->couplings().size());

  std::unique_ptr<OutputFiles> files;
  double output_seconds = 0.0;
  // The schedule is the world's; a write moves it past now.
  auto write_outputs = [&](const world::OutputsDue& what) {
    const auto t0 = Clock::now();
    files->write(*world, what);
    world->outputs_written(what);
    output_seconds += seconds_since(t0);
  };
  const world::OutputsDue everything{true, true};
  try {
    files = std::make_unique<OutputFiles>(*world, opt.out_dir);
    write_outputs(everything);  // the start, whatever the schedule
  } catch (const Error& e) {
    sum.status = "error";
    sum.code = e.status();
    sum.message = e.what();
    return finish(opt.out_dir, sum);
  }

  // The first outputs were written before the loop: only the outputs
  // written inside it are taken off the loop's time.
  output_seconds = 0.0;
  const auto t_start = Clock::now();
  auto t_report = t_start;
  double particle_steps = 0.0;
  world::OutputsDue last = everything;  // what the last write of the run wrote
  try {
    while (!world->finished()) {
      particle_steps += static_cast<double>(sim->size());
      if (const Status st = world->step(world->energy_due_next()); st != Status::Ok) {
        sum.status = "error";
        sum.code = st;
        sum.message = world->last_error();
        break;
      }
      last = world->outputs_due();
      if (last.any()) write_outputs(last);
      if (opt.progress && seconds_since(t_report) > 1.0) {
        t_report = Clock::now();
        const double elapsed = seconds_since(t_start) - output_seconds;
        if (seconds_since(t_start) > 2.0)
          std::fprintf(stderr, "\r  t = %.4e  step %lld  %5.1f%%  %.3e particle-steps/s   ", sim->time(),
                       static_cast<long long>(sim->steps()), 100.0 * sim->time() / end_time,
                       particle_steps / std::max(elapsed, 1e-9));
      }
    }
    const double loop_seconds = seconds_since(t_start) - output_seconds;
    if (opt.progress && seconds_since(t_start) > 2.0) std::fprintf(stderr, "\n");
    sum.wall_seconds = loop_seconds;
    sum.particle_steps_per_second = loop_seconds > 0.0 ? particle_steps / loop_seconds : 0.0;
    // The final state is always written (for an error: the last finite one
    // was written at its interval; the blown-up one is not).
    if (sum.status == "ok") write_outputs({!last.glstat, !last.states});
    files->close();
  } catch (const Error& e) {
    sum.status = "error";
    sum.code = e.status();
    sum.message = e.what();
  } catch (const std::exception& e) {  // from the engine, which should not throw while stepping
    sum.status = "error";
    sum.code = Status::InternalError;
    sum.message = std::string("internal error at step ") + std::to_string(sim->steps()) + ": " + e.what();
  }
  sum.end_time = sim->time();
  sum.steps = sim->steps();
  sum.particles = static_cast<int64_t>(sim->size());
  sum.contacts = sim->contacts();
  sum.removed = sim->removed();
  sum.injected = sim->injected();
  sum.injected_mass = sim->injected_mass();
  sum.removed_mass = sim->removed_mass();
  return finish(opt.out_dir, sum);
}

}  // namespace demfem::io
