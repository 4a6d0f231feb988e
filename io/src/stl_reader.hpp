#pragma once
// STL files (ASCII or binary) into a triangle mesh whose neighbouring
// triangles share their vertices: what *DEMFEM_SURFACE_STL makes a rigid
// shell part of (stl_keyword.cpp). Independent of the deck: every error names
// the file and the triangle (and, in an ASCII file, the line).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "demfem/base/vec3.hpp"

namespace demfem::io {

struct StlMesh {
  // The distinct vertices (after scaling), in the order of their first use
  // by the triangles.
  std::vector<Vec3> vertices;
  // Per triangle, in the file's order, its vertices (indices into
  // `vertices`) in the file's order: the right-hand normal of 1 -> 2 -> 3
  // is the facet's (the facet normal the file writes is not read).
  std::vector<std::array<int32_t, 3>> triangles;
  bool binary = false;  // the form the file was in
};

// Reads the bytes of an STL file: a binary one when its size is that of the
// 80-byte header, the 4-byte triangle count and 50 bytes per triangle (an
// ASCII file starts with "solid", but so do the headers of some binary
// ones), else an ASCII one (text starting with "solid"). Coordinates are
// the format's single precision (ASCII numbers are rounded to the nearest
// float, so both forms of one mesh give the same vertices), then multiplied
// by `scale`. Vertices with exactly the same coordinates are merged (a sort:
// O(n log n)). Throws demfem::Error (InvalidInput) with "NAME: ..." (`name`:
// the file, for messages) naming the triangle, and the line of an ASCII
// file, for: a truncated file (binary: fewer bytes than its count says;
// ASCII: the end inside a facet, or no "endsolid"), a binary count that
// disagrees with the file's size, a file that is neither form, a number that
// does not parse, a NaN or infinite coordinate, a degenerate triangle (two
// vertices the same after merging, or zero area: twice the area at most
// 1e-12 of the longest edge squared, the coupling's sliver), no triangles.
StlMesh parse_stl(std::string_view bytes, const std::string& name, double scale = 1.0);

// The bytes of the file at `path`: only a regular file (a FIFO or a device
// could block forever). Throws demfem::Error (InvalidInput) naming it.
std::string read_stl_bytes(const std::string& path);

// Both: the mesh of the STL file at `path`.
StlMesh read_stl(const std::string& path, double scale = 1.0);

}  // namespace demfem::io
