#pragma once
// Verlet neighbour list of sphere pairs, built from cell lists, with the
// contact history of each pair.
//
// Each pair is stored once, in the row of its owner: the smaller sphere (by
// radius, then id). The owner searches only for partners at least as large,
// which keeps rows short in polydisperse packings: a large sphere does not
// own the many small spheres around it.
//
// Polydispersity: spheres are binned into size classes (radius doubling per
// class), each class with its own grid whose cell is the largest interaction
// range of that class. A sphere of class a searches the 27 cells around it
// in the grids of classes b >= a. A radius ratio of 10 therefore costs four
// grids, not a fine grid with a 10-cell-wide stencil or a coarse grid full
// of small spheres (the scheme of LAMMPS's `neighbor multi`).
//
// History is keyed by the pair of ids: after a rebuild (and a reordering of
// the spheres) each new pair takes the history of the same pair in the old list.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "demfem/base/vec3.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"

namespace demfem {

// Periodic image of the partner: position of j as seen from i is
// x[j] + shift[image]; image 13 is the unshifted one.
inline constexpr uint8_t kNoImage = 13;

// Which history fields exist (set once from the model).
struct PairHistory {
  bool rolling = false;
  bool twisting = false;
  bool normal_velocity = false;  // the linear law's dashpot (law/dashpot_step.hpp)
};

class NeighbourList {
 public:
  std::vector<uint32_t> row_start;  // [n + 1] CSR offsets into the pair arrays
  std::vector<uint32_t> partner;    // [pairs] local index of j
  std::vector<uint8_t> image;       // [pairs] periodic image code of j (0..26)
  std::vector<uint8_t> touching;    // [pairs] 1 while in contact (history is live)
  std::vector<Vec3> shear;          // [pairs] tangential spring
  std::vector<double> vn_prev;      // [pairs] normal velocity of the last contact step (if normal_velocity)
  std::vector<Vec3> roll;           // [pairs] rolling torque spring (if rolling)
  std::vector<double> twist;        // [pairs] twist angle (if twisting)
  Vec3 shift[27];                   // periodic image shifts

  // Pairs left out of the list: (smaller id, larger id), sorted (the intact
  // bonds, whose spheres have no contact). nullptr: none.
  const std::vector<std::pair<int64_t, int64_t>>* excluded = nullptr;
  // Interaction range added to r_i + r_j (capillary rupture distance).
  double extra_range = 0.0;
  double skin = 0.0;
  // Per-sphere skins: a pair is listed within r_i + r_j + h_i + h_j (+
  // extra_range), and the list holds while every sphere stays within its
  // own half skin h_i of where it was at the build. h_i = skin / 2 for all,
  // unless `adaptive_skin` and a few spheres outrun the rest (the fastest
  // more than twice the 90th percentile of the speeds: spheres falling out
  // of a hopper beside its slow bulk): then a sphere faster than that
  // percentile gets h_i in proportion to its speed, up to 4 skin / 2, so that
  // it asks for a rebuild no sooner than the bulk does.
  bool adaptive_skin = false;
  std::vector<double> half_skin;  // [n] h_i of the last build
  std::vector<Vec3> x_built;      // [n] positions at the last build
  bool uniform_skin = true;       // every h_i = skin / 2 at the last build
  // True when a sphere has moved past its half skin since the build, its
  // surface `grown` further by a growth of the radii.
  bool outrun(const Particles& p, double grown) const;
  PairHistory history;
  int64_t builds = 0;
  int64_t insertions = 0;  // calls of insert() that added spheres without a build
  // The candidates the last build tested by distance: its work, which
  // grows with the spheres and their neighbours, not with the space they
  // spread over (a sparse grid for a sparse cloud).
  int64_t candidates_tested = 0;

  size_t pairs() const { return partner.size(); }

  // The list as built and its histories (base/state_archive.hpp): restored
  // as it was, the pairs keep their order and the forces their sums' order.
  template <class A>
  void archive(A& a) {
    a("row_start", row_start);
    a("partner", partner);
    a("image", image);
    a("touching", touching);
    a("shear", shear);
    a("vn_prev", vn_prev);
    a("roll", roll);
    a("twist", twist);
    a("builds", builds);
    a("insertions", insertions);
    a("half_skin", half_skin);
    a("x_built", x_built);
    a("uniform_skin", uniform_skin);
  }

  // Builds the list for the current positions. `old_of_new` (may be empty:
  // identity) maps each local index to the index it had when the previous
  // list was built, so history follows the spheres through a reordering.
  void build(const Particles& p, const Domain& domain, const std::vector<uint32_t>& old_of_new);

  // Adds the spheres [old_n, n) appended since the list was built for the
  // first old_n (a source's new spheres; the old ones neither moved in
  // memory nor passed their half skins): their pairs join the rows, old
  // pairs and their histories untouched (neighbour_insert.cpp). False,
  // the list unchanged, where a build must do it instead: a periodic axis,
  // or new spheres spread over more cells than a build would take.
  bool insert(const Particles& p, const Domain& domain, size_t old_n);

 private:
  // The touching pairs of the old list under their new indices, sorted by owner.
  struct Live {
    struct Pair {
      uint32_t i, j;
    };
    std::vector<Pair> pair;
    std::vector<Vec3> shear, roll;
    std::vector<double> twist, vn_prev;
    void clear();
  };
  // Sets half_skin for the spheres' speeds now (speed: scratch); returns
  // the largest.
  double choose_half_skins(const Particles& p, std::vector<double>& speed);
  // Fills `live` (its buffers reused).
  void save_live_contacts(size_t n, size_t old_n, const std::vector<uint32_t>& old_of_new, Live& live) const;
  // The history arrays of the new rows, with the live contacts' springs.
  void restore_history(const Live& live);

  // What a build works in (the grids, the bins, the saved contacts; in
  // neighbour_list.cpp), kept from one build to the next so that a rebuild
  // allocates nothing once its buffers have grown: a discharge or a fast
  // flow rebuilds every few steps. Not part of the list's state: a copy
  // starts without.
  struct Scratch;
  struct ScratchPtr {
    std::unique_ptr<Scratch> p;
    ScratchPtr() noexcept;
    ScratchPtr(const ScratchPtr&) noexcept;
    ScratchPtr& operator=(const ScratchPtr&) noexcept;
    ScratchPtr(ScratchPtr&&) noexcept;
    ScratchPtr& operator=(ScratchPtr&&) noexcept;
    ~ScratchPtr();
  };
  ScratchPtr scratch_;
  // What insert() works in, kept between insertions (neighbour_insert.cpp);
  // not part of the list's state.
  struct InsertBuffers {
    struct Added {
      uint32_t owner, partner;
    };
    std::vector<uint32_t> start, items, cell_of, next, to;
    std::vector<Added> added;
  };
  InsertBuffers insert_buffers_;
};

// Reference O(n^2) search: every owned pair within r_i + r_j + range, with
// the owner rule above. For tests.
struct PairRef {
  int64_t owner_id, partner_id;
};
std::vector<PairRef> brute_force_pairs(const Particles& p, const Domain& domain, double range);

// Owner rule, shared by the cell search and the reference search.
inline bool owns(double ri, int64_t idi, double rj, int64_t idj) {
  return ri < rj || (ri == rj && idi < idj);
}

}  // namespace demfem
