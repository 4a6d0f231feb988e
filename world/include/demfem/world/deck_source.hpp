#pragma once
// A file of the deck a run was read from, as read: a checkpoint keeps them
// all, so a restart builds the same model without the files.
#include <string>

namespace demfem::world {

struct DeckSource {
  std::string path;
  std::string text;
};

}  // namespace demfem::world
