#pragma once
// Candidate sphere-wall contacts (spheres within reach of a planar wall) and
// their history, rebuilt with the neighbour list and keyed by (wall, sphere id).
#include <cstdint>
#include <vector>

#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"

namespace demfem {

class WallContacts {
 public:
  std::vector<uint32_t> sphere;   // [candidates] local index, ascending
  std::vector<uint16_t> wall;     // [candidates] index into Model::walls
  std::vector<uint8_t> touching;  // [candidates]
  std::vector<Vec3> shear;        // [candidates]
  std::vector<double> vn_prev;    // [candidates] normal velocity of the last contact step
  std::vector<Vec3> roll;         // [candidates] (if rolling)
  std::vector<double> twist;      // [candidates] (if twisting)
  bool rolling = false, twisting = false;

  size_t size() const { return sphere.size(); }

  template <class A>  // base/state_archive.hpp
  void archive(A& a) {
    a("sphere", sphere);
    a("wall", wall);
    a("touching", touching);
    a("shear", shear);
    a("vn_prev", vn_prev);
    a("roll", roll);
    a("twist", twist);
  }
  // The walls within r_i + 2 h_i of each sphere (h_i its half skin: it may
  // move h_i before the next build); `old_of_new` as for NeighbourList::build.
  void build(const Particles& p, const std::vector<PlanarWall>& walls, const std::vector<double>& half_skin,
             const std::vector<uint32_t>& old_of_new, size_t old_n);
};

}  // namespace demfem
