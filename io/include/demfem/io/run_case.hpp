#pragma once
// Runs a deck to its end time, writing the result files into a directory:
// what `demfem run` does, as a library call (tests and hosts use it too).
#include <csignal>
#include <cstdio>
#include <string>

#include "demfem/io/deck.hpp"
#include "demfem/io/output.hpp"
#include "demfem/world/world.hpp"

namespace demfem::io {

struct RunOptions {
  std::string out_dir;
  // Seconds of wall time between progress lines on stderr (time, step, dt,
  // spheres, contacts, elapsed, estimated time left), on a terminal or in a
  // cluster log alike; 0: none.
  double progress_interval = 0.0;
  std::FILE* log = nullptr;  // warnings and the closing lines; nullptr: silent
  // A checkpoint every this many steps into out_dir/checkpoints/, the last
  // `checkpoint_keep` kept (0: the deck's *DATABASE_BINARY_RUNRSF, if any).
  int64_t checkpoint_every = 0;
  int64_t checkpoint_keep = 0;
  // The world was read from a checkpoint (demfem restart): the result files
  // in out_dir go on from its time (Resume), and the outputs of that time,
  // written by the run before, are not written again.
  bool resume = false;
  // Set (by the demfem command's SIGTERM / SIGINT handler) to ask the run to
  // stop: it finishes its step, writes a checkpoint when it can hold the
  // state (whether or not checkpoints were asked for), closes its result
  // files as they stand (no extra row or state: a restart continues them
  // exactly) and returns with status "stopped", the message naming the
  // checkpoint. The library never installs a handler itself.
  const volatile std::sig_atomic_t* stop = nullptr;
};

// Never throws: errors end the run with summary.status "error" and the
// message (file, line, keyword for deck errors; node and step for a blow-up),
// after writing the last good output.
Summary run_case(world::WorldModel model, const RunOptions& options);

// The same for a world already built (and maybe stepped): from its time to
// its end time, with the output of its schedule from its time on.
Summary run_world(world::World& world, const RunOptions& options);

// Goes on with the run a checkpoint holds (io/checkpoint.hpp): its model
// from the deck it keeps, its state, to the deck's end time or `end_time`
// (> 0), the result files in options.out_dir going on from its time
// (RunOptions::resume). Never throws: a refused checkpoint is an error summary.
Summary restart_case(const std::string& checkpoint, RunOptions options, double end_time = 0.0);

// Where a restart's results go by default: the run's folder, the one above
// checkpoints/ ("run.out/checkpoints/0000001000.h5" -> "run.out"), else the
// checkpoint's own folder.
std::string restart_output_dir(const std::string& checkpoint);

// The deck's name with `.out`: "runs/box.k" -> "runs/box.out".
std::string default_output_dir(const std::string& deck_path);

}  // namespace demfem::io
