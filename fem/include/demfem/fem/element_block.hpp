#pragma once
// The shell elements of one part (*ELEMENT_SHELL): one formulation, one
// material, one section, so a kernel walks them with its constants in
// registers and no per-element dispatch.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace demfem::fem {

struct ElementBlock {
  int32_t part = -1;                         // index into the FE model's parts
  std::vector<int64_t> id;                   // [m] element ids (EID)
  std::vector<std::array<int32_t, 4>> node;  // [m] node indices; node[2] == node[3]: a triangle
  std::vector<double> thickness;             // [m] mean of T1..T4 (or the section's)

  size_t size() const { return id.size(); }
  bool triangle(size_t k) const { return node[k][2] == node[k][3]; }
};

// Sums a kernel reports for the energy balance: the power of the forces it
// added, sum over its nodes of f . v (and m . w) with the velocities it was
// given. The caller turns power into work with the step.
struct ForceTotals {
  double internal_power = 0.0;   // of the internal forces (hourglass included)
  double hourglass_power = 0.0;  // of the hourglass forces alone
  int64_t folded_points = 0;     // membrane quad points turned against their element's normal (folds)
};

// Why a kernel stopped (an inverted or degenerate element during the run):
// the element id and a message that names it. The kernel never throws.
struct ElementFailure {
  int64_t element = 0;
  std::string message;
};

}  // namespace demfem::fem
