#pragma once
// Checkpoints (issue "Checkpoint and restart"): the World's run state in one
// HDF5 file, by the lists of base/state_archive.hpp. A checkpoint read into
// a World built from the same model continues the run bit for bit.
//
// Layout: every field a dataset at its name ("dem/particles/x"), chunked
// with HDF5's Fletcher-32 checksum (a flipped byte fails the read); the root
// carries the attributes `format` ("demfem checkpoint"), `format_version`,
// `demfem_version` and `state_layout` (each field's name and type, in list
// order: a reader whose lists differ refuses the file before it reads a
// value).
#include <string>
#include <vector>

#include "demfem/world/world.hpp"

namespace demfem::io {

inline constexpr int kCheckpointFormatVersion = 1;

// Writes w's run state to `path` atomically: a temporary file beside it,
// flushed to disk (fsync), renamed over `path`, so a run killed at any
// instant leaves any earlier file at `path` whole. Throws demfem::Error
// naming the file (IoError) when writing fails.
void write_checkpoint(const std::string& path, world::World& w);

// Reads a checkpoint into w, which must be built from the same model.
// Refuses (demfem::Error naming the file) a file HDF5 cannot open (a
// truncated one), another format, format version or state layout (naming
// both versions of demfem), a missing field, one of another type or length,
// a checksum that fails — all before any value of w changes.
void read_checkpoint(const std::string& path, world::World& w);

// The deck's files a checkpoint keeps (World::deck_sources: the deck, then
// what it includes), for io::parse_deck_sources: a restart's model without
// the files. Refuses, naming the file, what read_checkpoint refuses and a
// checkpoint of a model built by calls (it holds no deck).
std::vector<world::DeckSource> read_checkpoint_deck(const std::string& path);

}  // namespace demfem::io
