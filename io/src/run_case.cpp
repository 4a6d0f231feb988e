#include "demfem/io/run_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "demfem/io/checkpoint.hpp"

namespace demfem::io {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string hms(double seconds) {
  const long long s = static_cast<long long>(std::max(0.0, std::min(seconds, 3.6e8)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

// One line, as LS-DYNA's cycle lines: where the run is and how long it has left.
void progress_line(const world::World& w, double t0, double elapsed) {
  const double t = w.time(), end = w.end_time();
  const double left = t > t0 ? elapsed * (end - t) / (t - t0) : 0.0;
  std::fprintf(stderr,
               "demfem: t %.4e (%5.1f %%)  step %lld  dt %.3e  spheres %lld  contacts %lld  elapsed %s  "
               "left %s\n",
               t, 100.0 * t / end, static_cast<long long>(w.steps()), w.dt(),
               static_cast<long long>(w.dem().size()), static_cast<long long>(w.dem().contacts()),
               hms(elapsed).c_str(), t > t0 ? hms(left).c_str() : "?");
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
    if (opt.log)
      for (const std::string& w : world->warnings())
        std::fprintf(opt.log, "demfem: warning: %s\n", w.c_str());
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

Summary restart_case(const std::string& checkpoint, RunOptions opt, double end_time) {
  Summary sum;
  std::unique_ptr<world::World> world;
  try {
    world::WorldModel model = parse_deck_sources(read_checkpoint_deck(checkpoint));
    if (end_time > 0.0) model.time.end_time = end_time;
    world = std::make_unique<world::World>(std::move(model));
    read_checkpoint(checkpoint, *world);
  } catch (const Error& e) {
    sum.status = "error";
    sum.code = e.status();
    sum.message = e.what();
    return sum;
  } catch (const std::exception& e) {
    sum.status = "error";
    sum.message = std::string("internal error: ") + e.what();
    return sum;
  }
  if (opt.log)
    std::fprintf(opt.log, "demfem: going on from %s at step %lld, t = %.6g\n", checkpoint.c_str(),
                 static_cast<long long>(world->steps()), world->time());
  opt.resume = true;
  return run_world(*world, opt);
}

std::string restart_output_dir(const std::string& checkpoint) {
  const std::filesystem::path folder = std::filesystem::path(checkpoint).parent_path();
  if (folder.filename() == "checkpoints")
    return folder.parent_path().empty() ? "." : folder.parent_path().string();
  return folder.empty() ? "." : folder.string();
}

Summary run_world(world::World& world_, const RunOptions& opt) {
  world::World* world = &world_;
  Summary sum;
  if (!make_output_dir(opt.out_dir, sum)) return sum;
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
  const world::OutputsDue everything = world->all_outputs();
  try {
    Resume resume;
    if (opt.resume) resume.after = world->time();
    files = std::make_unique<OutputFiles>(*world, opt.out_dir, resume);
    sum.files = files->names();
    if (!opt.resume) write_outputs(everything);  // the start, whatever the schedule
  } catch (const Error& e) {
    sum.status = "error";
    sum.code = e.status();
    sum.message = e.what();
    return finish(opt.out_dir, sum);
  }

  // Checkpoints (*DATABASE_BINARY_RUNRSF or --checkpoint-every).
  const world::OutputSchedule& sched = world->output_schedule();
  const int64_t every = opt.checkpoint_every > 0 ? opt.checkpoint_every : sched.checkpoint_every;
  const int64_t keep = opt.checkpoint_keep > 0 ? opt.checkpoint_keep : sched.checkpoint_keep;
  std::deque<std::string> checkpoints;  // written and kept, oldest first
  auto checkpoint = [&] {
    const auto t0 = Clock::now();
    std::error_code ec;  // a folder that cannot be made fails the write, which names it
    std::filesystem::create_directories(opt.out_dir + "/checkpoints", ec);
    char name[32];
    std::snprintf(name, sizeof name, "checkpoints/%010lld.h5", static_cast<long long>(world->steps()));
    write_checkpoint(opt.out_dir + "/" + name, *world);
    sum.checkpoint = name;
    checkpoints.push_back(opt.out_dir + "/" + name);
    while (static_cast<int64_t>(checkpoints.size()) > keep) {
      std::filesystem::remove(checkpoints.front(), ec);
      checkpoints.pop_front();
    }
    output_seconds += seconds_since(t0);
  };

  // The first outputs were written before the loop: only the outputs
  // written inside it are taken off the loop's time.
  output_seconds = 0.0;
  const auto t_start = Clock::now();
  const double t_begin = world->time();
  auto t_report = t_start;
  double particle_steps = 0.0;
  world::OutputsDue last = everything;  // what the last write of the run wrote
  bool fold_noted = false;
  try {
    while (!world->finished()) {
      particle_steps += static_cast<double>(sim->size());
      if (const Status st = world->step(world->energy_due_next()); st != Status::Ok) {
        sum.status = "error";
        sum.code = st;
        sum.message = world->last_error();
        break;
      }
      if (opt.log && !fold_noted)
        if (const fem::Structure* fe = world->fem(); fe && fe->folded_points() > 0) {
          fold_noted = true;
          std::fprintf(opt.log,
                       "demfem: note: a membrane folded at t = %.6g (%lld integration points; a membrane "
                       "folds as a fabric does: summary.json fe_folded_points gives the most)\n",
                       world->time(), static_cast<long long>(fe->folded_points()));
        }
      last = world->outputs_due();
      if (last.any()) write_outputs(last);
      const bool due = every > 0 && world->steps() % every == 0;
      if (due) checkpoint();
      if (opt.stop && *opt.stop) {
        sum.status = "stopped";
        if (!due) checkpoint();
        sum.message = "stopped on request at step " + std::to_string(world->steps()) +
                      ", t = " + std::to_string(world->time()) + "; checkpoint " + opt.out_dir + "/" +
                      sum.checkpoint + " (demfem restart " + opt.out_dir + "/" + sum.checkpoint + " goes on)";
        break;
      }
      if (opt.progress_interval > 0.0 && seconds_since(t_report) >= opt.progress_interval) {
        t_report = Clock::now();
        progress_line(*world, t_begin, seconds_since(t_start));
      }
    }
    const double loop_seconds = seconds_since(t_start) - output_seconds;
    sum.wall_seconds = loop_seconds;
    sum.particle_steps_per_second = loop_seconds > 0.0 ? particle_steps / loop_seconds : 0.0;
    sum.neighbour_builds = world->dem().neighbours().builds;
    sum.neighbour_insertions = world->dem().neighbours().insertions;
    sum.seconds_dem = world->phase_seconds().dem;
    sum.seconds_fe = world->phase_seconds().fe;
    sum.seconds_coupling = world->phase_seconds().coupling;
    if (const fem::Structure* fe = world->fem()) {
      sum.fe_folded_points = fe->most_folded_points();
      sum.fe_membrane_substeps = fe->membrane_substeps();
    }
    // The final state is always written; after a failure too where it is
    // still finite (the guard stopped it: what it shows is the cause), else
    // the last finite one is the one written at its interval.
    if (sum.status == "ok")
      write_outputs(everything.except(last));
    else if (sum.status == "error" && sim->state_finite())
      write_outputs(everything);
    // A preparation run leaves its specimen, if it reached its target.
    if (sum.status == "ok" && world->has_expansion()) {
      const world::RadiusExpansion& ex = world->expansion();
      const bool fraction = ex.mode == world::RadiusExpansion::Target::SolidFraction;
      if (world->expansion_reached_time() < 0.0) {
        sum.status = "error";
        sum.code = Status::InvalidInput;
        char msg[320];
        std::snprintf(
            msg, sizeof msg,
            "*DEMFEM_RADIUS_EXPANSION: region %lld reached %s %.6g of TARGET %.6g by ENDTIM %.6g: raise "
            "ENDTIM or RATE (no specimen.k written)",
            static_cast<long long>(ex.region_id), fraction ? "solid fraction" : "mean stress",
            world->expansion_value(), ex.target, world->end_time());
        sum.message = msg;
      } else {
        write_specimen(*world, opt.out_dir + "/specimen.k");
        sum.files.push_back("specimen.k");
        if (opt.log)
          std::fprintf(opt.log,
                       "demfem: radius expansion reached %s %.6g at t = %.6g; specimen in %s/specimen.k\n",
                       fraction ? "solid fraction" : "mean stress", world->expansion_value(),
                       world->expansion_reached_time(), opt.out_dir.c_str());
      }
    }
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
