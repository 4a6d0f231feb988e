#pragma once
// An LS-DYNA keyword deck read into the model of a run (world::WorldModel).
// The accepted keywords and fields are documented in docs/keywords.md.
#include <string>
#include <string_view>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/world/world_model.hpp"

namespace demfem::io {

// Throws demfem::Error (Status::InvalidInput, or IoError when the file
// cannot be read) whose message names the file, line and keyword.
world::WorldModel read_deck(const std::string& path);
world::WorldModel parse_deck(std::string_view text, const std::string& file_name);
// The deck sources[0] with its includes taken from the rest of `sources`
// (a checkpoint's WorldModel::sources: the same model without the files);
// serve_includes false reads them from the disk.
world::WorldModel parse_deck_sources(const std::vector<world::DeckSource>& sources,
                                     bool serve_includes = true);

}  // namespace demfem::io
