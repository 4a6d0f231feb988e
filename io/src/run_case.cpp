#include "demfem/io/run_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>

#include "demfem/io/world.hpp"

namespace demfem::io {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Output times at a fixed interval; 0 means only the first and last.
struct Schedule {
  double interval = 0.0;
  double next = 0.0;
  bool due(double t, double dt) const { return interval > 0.0 && t >= next - 1e-6 * dt; }
  void advance(double t, double dt) {
    while (interval > 0.0 && next <= t + 1e-6 * dt) next += interval;
  }
};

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

Summary run_case(Deck deck, const RunOptions& opt) {
  if (opt.log)
    for (const std::string& w : deck.warnings) std::fprintf(opt.log, "demfem: warning: %s\n", w.c_str());
  Summary sum;
  if (!make_output_dir(opt.out_dir, sum)) return sum;
  std::unique_ptr<World> world;
  try {
    world = std::make_unique<World>(std::move(deck));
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

Summary run_world(World& world_, const RunOptions& opt) {
  World* world = &world_;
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

  Schedule g{sim->model().output.glstat_dt, 0.0}, d{sim->model().output.d3plot_dt, 0.0};
  double output_seconds = 0.0;
  auto write_outputs = [&](bool g_now, bool d_now) {
    const auto t0 = Clock::now();
    world->write_output(g_now, d_now);
    output_seconds += seconds_since(t0);
  };
  try {
    world->open_output(opt.out_dir);
    write_outputs(true, true);
  } catch (const Error& e) {
    sum.status = "error";
    sum.code = e.status();
    sum.message = e.what();
    return finish(opt.out_dir, sum);
  }
  g.advance(sim->time(), sim->dt());
  d.advance(sim->time(), sim->dt());

  const double dt = sim->dt();
  // The first outputs were written before the loop: only the outputs
  // written inside it are taken off the loop's time.
  output_seconds = 0.0;
  const auto t_start = Clock::now();
  auto t_report = t_start;
  double particle_steps = 0.0;
  bool g_last = true, d_last = true;
  try {
    while (sim->time() < end_time - 1e-9 * dt) {
      const double t_next = sim->time() + dt;
      const bool energy = g.due(t_next, dt) || t_next >= end_time - 1e-9 * dt;
      particle_steps += static_cast<double>(sim->size());
      if (const Status st = world->step(energy); st != Status::Ok) {
        sum.status = "error";
        sum.code = st;
        sum.message = world->last_error();
        break;
      }
      g_last = g.due(sim->time(), dt);
      d_last = d.due(sim->time(), dt);
      if (g_last || d_last) {
        write_outputs(g_last, d_last);
        g.advance(sim->time(), dt);
        d.advance(sim->time(), dt);
      }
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
    if (sum.status == "ok") write_outputs(!g_last, !d_last);
    world->close_output();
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
