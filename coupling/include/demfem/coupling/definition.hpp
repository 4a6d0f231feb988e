#pragma once
// *DEFINE_DE_TO_SURFACE_COUPLING: what a deck says about one coupling of
// discrete spheres with FE surfaces (LS-DYNA's keyword, seed 000), resolved
// to spheres and parts. Fixed during a run.
#include <cstdint>
#include <vector>

#include "demfem/base/rules.hpp"

namespace demfem::coupling {

struct CouplingDefinition {
  // Card 1 (the older field names in brackets).
  int64_t desid = 0;   // DESID (SLAVE): the spheres
  int64_t surfid = 0;  // SURFID (MASTER): the surface
  int destyp = 0;      // DESTYP (STYPE): 0 node set, 1 node, 2 part set, 3 part
  int surftyp = 0;     // SURFTYP (MTYPE): 0 part set, 1 part
  // Card 2.
  double frics = 0.0;                   // static friction coefficient (tangential spring, Coulomb limit)
  double fricd = 0.0;                   // rolling friction coefficient
  double damp = 0.0;                    // normal (and tangential) damping, fraction of critical, [0, 1]
  int bsort = 100;                      // largest number of steps between two broad-phase searches
  int lcvx = -1, lcvy = -1, lcvz = -1;  // belt velocity curves (indices into the model's curves; -1: none)
  // Card 4 (card 3 is wear, not supported).
  double sfp = 1.0;     // scale on the normal penalty stiffness
  double sft = 1.0;     // scale on the shell thickness (the sphere touches the surface, not the mid-plane)
  double birth = 0.0;   // BT
  double death = 1e20;  // DT

  // FRICS, FRICD, SFT not negative; DAMP in [0, 1]; SFP positive; BSORT at
  // least 1; DT after BT.
  FieldCheck check() const {
    if (FieldCheck e = rule::first({rule::not_negative("FRICS", frics), rule::not_negative("FRICD", fricd),
                                    rule::fraction("DAMP", damp), rule::positive("SFP", sfp),
                                    rule::not_negative("SFT", sft)}))
      return e;
    if (bsort < 1) return FieldError{"BSORT", "must be at least 1"};
    if (!(death > birth)) return FieldError{"DT", "must be later than BT"};
    return std::nullopt;
  }

  // Resolved by the deck reader.
  std::vector<int64_t> spheres;  // node ids of the coupled spheres, ascending (empty: none)
  // Parts whose spheres are all coupled, those injected later included
  // (indices into the DEM model's parts, ascending; DESTYP 2 and 3).
  std::vector<int32_t> sphere_parts;
  std::vector<int32_t> surface_parts;  // indices into fem::Model::parts
};

}  // namespace demfem::coupling
