// *DEMFEM_SURFACE_STL (demfem extension): a rigid shell part of an STL
// file's triangles. The card is read and its file parsed here, so that a bad
// file is refused with the card's line; the part, its nodes and its shells
// are resolved with the other FE records (fem_build.cpp: stl_parts, and
// elements, which numbers them above every id of the deck).
#include <filesystem>

#include "demfem/base/status.hpp"
#include "fem_keywords.hpp"

namespace demfem::io {
namespace {

// FILE takes five of the usual eight 10-column fields: a path needs more.
const Layout kSurfaceStl = {{"PID", 10}, {"FILE", 50}, {"SCALE", 10}, {"MID", 10}};

}  // namespace

// One card per surface: PID, FILE, SCALE, MID. FILE is relative to the
// folder of the file that holds the card, as *INCLUDE resolves its files.
void FemKeywords::surface_stl(const KeywordBlock& b) {
  namespace fs = std::filesystem;
  need_cards(b, 1);
  for (const Card& c : b.cards) {
    const Where w = at(b, c.line);
    const CardFields f(c, kSurfaceStl, w);
    StlSurface s{};
    s.where = w;
    s.pid = f.integer(0, 0);
    if (s.pid <= 0) fail(w, "field PID must be a positive part id");
    const std::string part = "part " + str(s.pid) + ": ";
    for (const StlSurface& other : stl_surfaces_)
      if (other.pid == s.pid)
        fail(w, "part " + str(s.pid) + " is given twice (also at " + other.where.file + ":" +
                    std::to_string(other.where.line) + "); one STL file per part");
    s.file = f.text(1);
    if (s.file.empty()) fail(w, part + "field FILE is required: the STL file");
    const double scale = f.real(2, 0.0);
    if (scale < 0.0) fail(w, part + "field SCALE must be positive (0 or blank: 1)");
    s.mid = f.integer(3, 0);
    if (s.mid < 0) fail(w, part + "field MID must be a material id (a *MAT_RIGID), or blank");
    fs::path path(s.file);
    if (path.is_relative()) path = fs::path(file_of(b)).parent_path() / path;
    const std::string name = path.lexically_normal().string();
    const std::string& bytes = stl_bytes(name, w, part + "field FILE '" + s.file + "'");
    try {
      s.mesh = parse_stl(bytes, name, scale == 0.0 ? 1.0 : scale);
    } catch (const Error& e) {
      fail(w, part + e.what());
    }
    stl_surfaces_.push_back(std::move(s));
  }
}

// A restart builds its model from the checkpoint's copies of the deck's
// files (KeywordSink::serve), the STL files among them; a first read takes
// the disk's and keeps a copy with them.
const std::string& FemKeywords::stl_bytes(const std::string& path, const Where& w,
                                          const std::string& context) {
  if (sink_.serve) {
    for (const world::DeckSource& s : *sink_.serve)
      if (s.path == path) return s.text;
    throw Error(Status::IoError, w.prefix() + context + " (" + path + ") is not among the deck's files");
  }
  for (const world::DeckSource& s : sink_.included)
    if (s.path == path) return s.text;  // read already, for another part
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    fail(w, context + ": cannot open " + path +
                " (it does not exist; a relative FILE is taken from the folder of " + w.file + ")");
  std::string bytes;
  try {
    bytes = read_stl_bytes(path);
  } catch (const Error& e) {
    fail(w, context + ": " + e.what());
  }
  sink_.included.push_back({path, std::move(bytes)});
  return sink_.included.back().text;
}

}  // namespace demfem::io
