#pragma once
// The volume a closed surface of FE elements encloses (*DEMFEM_MEASURE_VOLUME):
// a triaxial specimen's membrane and its two platens, a balloon, a silo. By
// the divergence theorem over the mid-surfaces, V = sum over the triangles
// (a quad as two) of (x1 x x2) . x3 / 6: exact for any closed polyhedral
// surface whose normals (n1 -> n2 -> n3 right-handed) all point out of it,
// wherever the origin lies. `inner` takes away half of each element's
// thickness over its area: the volume inside the faces the spheres touch
// (the couplings' contact faces lie half a thickness off the mid-surface).
// Normals that all point in give the same volume negative (a balloon
// meshed for an inner pressure); a surface that is open, or whose normals
// do not agree, gives a number that means nothing: the mesh must be closed
// and oriented.
#include <cstdint>
#include <vector>

#include "demfem/fem/structure.hpp"

namespace demfem::fem {

struct EnclosedVolume {
  double volume = 0.0;  // of the mid-surfaces
  double inner = 0.0;   // net of half the thicknesses
  double area = 0.0;    // of the surface
};

// `parts`: indices into the model's parts (their element blocks).
EnclosedVolume enclosed_volume(const Structure& s, const std::vector<int32_t>& parts);

}  // namespace demfem::fem
