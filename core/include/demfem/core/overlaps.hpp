#pragma once
// Overlaps deeper than a fraction of the smaller radius, between touching
// spheres and between spheres and planar walls: the set-up report of
// initial penetrations and the message of the blow-up guard. A cold path:
// one pass over the lists, never per step unless the guard fired.
#include <cstdint>
#include <string>
#include <vector>

#include "demfem/core/model.hpp"
#include "demfem/core/neighbour_list.hpp"
#include "demfem/core/particles.hpp"
#include "demfem/core/wall_contacts.hpp"

namespace demfem {

// The blow-up guard: an overlap deeper than this fraction of the smaller
// radius (of the sphere, against a wall): the smaller sphere's centre is
// inside the other, or the centre has crossed the wall. No contact law
// models that (its normal no longer says which way out); it comes from a
// step too large for the stiffness, a sphere driven through another, or
// spheres placed on top of each other. (Soft contacts, LS-DYNA's NORMK
// default among them, do reach overlaps of half the radius in impacts.)
inline constexpr double kDeepOverlap = 1.0;

struct Overlap {
  int64_t id_i = 0, id_j = 0;  // the spheres' ids (id_j = 0 against a wall)
  int32_t wall = -1;           // index into Model::walls, or -1
  double depth = 0.0;          // r_i + r_j - |x_i - x_j|, or r_i - distance to the wall
  double ratio = 0.0;          // depth / the smaller radius
};

struct OverlapReport {
  int64_t count = 0;  // overlaps deeper than the fraction asked
  Overlap worst;      // the deepest of them (by ratio)
};

// Every overlap deeper than `fraction` of the smaller radius, from the
// current lists (the pairs of intact bonds are not in them).
OverlapReport find_overlaps(const Particles& p, const NeighbourList& nl, const WallContacts& wc,
                            const std::vector<PlanarWall>& walls, double fraction);

// "nodes 3 and 7 overlap by 0.5 (50 % of the smaller radius)", or "node 3
// overlaps *RIGIDWALL_PLANAR 2 by ...".
std::string describe(const Overlap& o);

}  // namespace demfem
