#pragma once
// Runs a deck to its end time, writing the result files into a directory:
// what `demfem run` does, as a library call (tests and hosts use it too).
#include <cstdio>
#include <string>

#include "demfem/io/deck.hpp"
#include "demfem/io/output.hpp"

namespace demfem::io {

struct RunOptions {
  std::string out_dir;
  bool progress = false;     // a progress line on stderr (for terminals)
  std::FILE* log = nullptr;  // warnings and the closing lines; nullptr: silent
};

// Never throws: errors end the run with summary.status "error" and the
// message (file, line, keyword for deck errors; node and step for a blow-up),
// after writing the last good output.
Summary run_case(Deck deck, const RunOptions& options);

class World;
// The same for a world already built (and maybe stepped): from its time to
// the deck's end time, with the output of the schedule from its time on.
Summary run_world(World& world, const RunOptions& options);

// The deck's name with `.out`: "runs/box.k" -> "runs/box.out".
std::string default_output_dir(const std::string& deck_path);

}  // namespace demfem::io
