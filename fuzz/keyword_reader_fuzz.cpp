// Fuzz target: a deck's text through the keyword reader and every keyword
// family (io::parse_deck). Any input must end in a WorldModel or in a
// demfem::Error naming what is wrong; a crash, a sanitizer report, a hang
// or another exception is a finding. Built with libFuzzer (clang,
// -DDEMFEM_BUILD_FUZZ=ON) or with replay_main.cpp, which runs the corpus.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "demfem/base/status.hpp"
#include "demfem/io/deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const demfem::world::WorldModel m = demfem::io::parse_deck(text, "fuzz.k");
    (void)m;
  } catch (const demfem::Error&) {
    // a refusal with a message: what bad input must get
  }
  return 0;
}
