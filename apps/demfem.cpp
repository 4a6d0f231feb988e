// The `demfem` command: runs an LS-DYNA-style keyword deck.
//   demfem run DECK [-o DIR] [--progress SECONDS | -q] [--checkpoint-every STEPS [--keep N]]
//   demfem restart CHECKPOINT [-o DIR] [--end-time T] [the same options]
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"

namespace {

// SIGTERM (a cluster's wall-time signal) or SIGINT (Ctrl-C): the first asks
// the run to stop after its step with a checkpoint (RunOptions::stop); a
// second one stops the process at once. A second one within a second of the
// first is the same request sent twice (timeout(1) and schedulers signal the
// process and then its process group), not a second request.
volatile std::sig_atomic_t stop_requested = 0;
timespec first_signal{};

extern "C" void on_stop_signal(int sig) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  if (stop_requested) {
    if (now.tv_sec - first_signal.tv_sec < 1 ||
        (now.tv_sec - first_signal.tv_sec == 1 && now.tv_nsec < first_signal.tv_nsec))
      return;
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  first_signal = now;
  stop_requested = 1;
  const char msg[] = "demfem: stopping after this step (a second signal stops at once)\n";
  const ssize_t ignored = ::write(2, msg, sizeof msg - 1);
  (void)ignored;
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

int usage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: demfem run DECK [-o DIR] [--progress SECONDS | -q] [--checkpoint-every STEPS [--keep N]]\n"
      "  Runs the keyword deck DECK; results go to DIR (default: DECK's name with .out):\n"
      "  glstat.csv, states.h5 + states.xdmf (open in ParaView), summary.json, and\n"
      "  rbforc.csv and rbdout.csv when the deck has rigid parts, deforc.csv with\n"
      "  discrete elements, rcforc.csv with DE-to-surface couplings, measure_ID.csv\n"
      "  and volume_ID.csv for its measurement regions and volumes, specimen.k\n"
      "  after a radius expansion (README.md lists the columns). A progress line goes\n"
      "  to stderr every 10 s of wall time (--progress SECONDS to change it, -q for\n"
      "  none). --checkpoint-every\n"
      "  writes the run's state every STEPS steps to DIR/checkpoints/NNNNNNNNNN.h5 (the\n"
      "  step), keeping the last N (default 1), as *DATABASE_BINARY_RUNRSF does.\n"
      "usage: demfem restart CHECKPOINT [-o DIR] [--end-time T] [the options above]\n"
      "  Goes on with the run a checkpoint holds (its deck is in it), to its end time\n"
      "  or T; the result files in DIR (default: the run's, above checkpoints/) go on\n"
      "  from the checkpoint's time.\n"
      "  SIGTERM or SIGINT (Ctrl-C) stops a run after its step with a checkpoint and\n"
      "  exit status 3, naming it; a second one (a second later or more) stops at once.\n"
      "  demfem --version\n");
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help"))) return usage(stdout);
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    std::printf("demfem 0.1.0\n");
    return 0;
  }
  if (argc < 3 || (std::strcmp(argv[1], "run") != 0 && std::strcmp(argv[1], "restart") != 0))
    return usage(stderr);
  const bool restart = !std::strcmp(argv[1], "restart");
  std::string deck_path = argv[2], out_dir;
  double progress = 10.0;  // seconds between progress lines
  double end_time = 0.0;   // restart --end-time: 0 keeps the deck's
  long long checkpoint_every = 0, checkpoint_keep = 0;
  for (int k = 3; k < argc; ++k) {
    if (!std::strcmp(argv[k], "-o") && k + 1 < argc) {
      out_dir = argv[++k];
    } else if (restart && !std::strcmp(argv[k], "--end-time") && k + 1 < argc) {
      char* end = nullptr;
      end_time = std::strtod(argv[++k], &end);
      if (*end != '\0' || !(end_time > 0.0) || !std::isfinite(end_time)) {
        std::fprintf(stderr, "demfem: --end-time takes a positive time, not '%s'\n", argv[k]);
        return usage(stderr);
      }
    } else if (!std::strcmp(argv[k], "-q") || !std::strcmp(argv[k], "--quiet")) {
      progress = 0.0;
    } else if (!std::strcmp(argv[k], "--progress") && k + 1 < argc) {
      char* end = nullptr;
      progress = std::strtod(argv[++k], &end);
      if (*end != '\0' || !(progress > 0.0) || !std::isfinite(progress)) {
        std::fprintf(stderr, "demfem: --progress takes a positive number of seconds, not '%s'\n", argv[k]);
        return usage(stderr);
      }
    } else if ((!std::strcmp(argv[k], "--checkpoint-every") || !std::strcmp(argv[k], "--keep")) &&
               k + 1 < argc) {
      const bool every = !std::strcmp(argv[k], "--checkpoint-every");
      char* end = nullptr;
      const long long n = std::strtoll(argv[++k], &end, 10);
      if (*end != '\0' || end == argv[k] || n < 1) {
        std::fprintf(stderr, "demfem: %s takes a positive whole number, not '%s'\n",
                     every ? "--checkpoint-every" : "--keep", argv[k]);
        return usage(stderr);
      }
      (every ? checkpoint_every : checkpoint_keep) = n;
    } else {
      std::fprintf(stderr, "demfem: unknown argument '%s'\n", argv[k]);
      return usage(stderr);
    }
  }
  demfem::io::RunOptions opt;
  opt.out_dir = out_dir;
  opt.progress_interval = progress;
  opt.log = stderr;
  opt.checkpoint_every = checkpoint_every;
  opt.checkpoint_keep = checkpoint_keep;
  opt.stop = &stop_requested;
  install_stop_handlers();
  demfem::io::Summary s;
  if (restart) {
    if (opt.out_dir.empty()) opt.out_dir = out_dir = demfem::io::restart_output_dir(deck_path);
    s = demfem::io::restart_case(deck_path, opt, end_time);
  } else {
    if (out_dir.empty()) opt.out_dir = out_dir = demfem::io::default_output_dir(deck_path);
    demfem::world::WorldModel deck;
    try {
      deck = demfem::io::read_deck(deck_path);
    } catch (const demfem::Error& e) {
      std::fprintf(stderr, "demfem: error: %s\n", e.what());
      return 1;
    }
    if (checkpoint_keep > 0 && checkpoint_every == 0 && deck.output.checkpoint_every == 0) {
      std::fprintf(stderr,
                   "demfem: --keep needs --checkpoint-every (or *DATABASE_BINARY_RUNRSF in the deck)\n");
      return usage(stderr);
    }
    s = demfem::io::run_case(std::move(deck), opt);
  }
  if (s.status == "stopped") {
    std::fprintf(stderr, "demfem: %s\n", s.message.c_str());
    return 3;
  }
  if (s.status != "ok") {
    std::fprintf(stderr, "demfem: error: %s\n", s.message.c_str());
    std::fprintf(stderr, "demfem: partial results in %s\n", out_dir.c_str());
    return 1;
  }
  std::printf(
      "demfem: %lld steps of dt %.4g to t = %.6g, %lld particles, %lld contacts, %.3g s (%.3g "
      "particle-steps/s)\n",
      static_cast<long long>(s.steps), s.dt, s.end_time, static_cast<long long>(s.particles),
      static_cast<long long>(s.contacts), s.wall_seconds, s.particle_steps_per_second);
  if (s.fe_nodes > 0)
    std::printf("demfem: FE structures: %lld nodes, %lld shell elements, %lld rigid bodies%s\n",
                static_cast<long long>(s.fe_nodes), static_cast<long long>(s.fe_elements),
                static_cast<long long>(s.rigid_bodies),
                s.fe_membrane_substeps > 1
                    ? (", membrane forces every " + std::to_string(s.fe_membrane_substeps) + " steps").c_str()
                    : "");
  std::string files;
  for (const std::string& f : s.files) files += (files.empty() ? "" : ", ") + f;
  std::printf("demfem: results in %s/ (%s)\n", out_dir.c_str(), files.c_str());
  if (!s.checkpoint.empty())
    std::printf("demfem: last checkpoint %s/%s\n", out_dir.c_str(), s.checkpoint.c_str());
  return 0;
}
