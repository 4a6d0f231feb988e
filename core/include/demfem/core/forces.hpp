#pragma once
// Contact forces: sphere-sphere over the neighbour list and sphere-wall over
// the wall candidates, each contact through its pair's ContactModel. The
// normal law is a template parameter of the kernels and the optional
// sub-models are flags of the call, hoisted out of the loop: no virtual call
// and no branch on the law per contact.
#include <cstdint>
#include <limits>
#include <vector>

#include "demfem/core/contact_model.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/neighbour_list.hpp"
#include "demfem/core/overlaps.hpp"
#include "demfem/core/particles.hpp"
#include "demfem/core/wall_contacts.hpp"

namespace demfem {

// The contact models of a DEM run, built once from the model: one per pair
// of sphere parts (the global coefficients with the pair's *DEMFEM_DE_PAIR)
// and one per sphere part and planar wall (the global coefficients with the
// wall's FRIC).
struct ContactParameters {
  NormalLaw law = NormalLaw::Linear;
  int parts = 0;
  int walls = 0;
  std::vector<double> bulk;        // [parts] bulk modulus k (linear law: Kn from k r)
  std::vector<double> y_eff;       // [parts * parts] Y* of each part pair (the Hertz time step)
  std::vector<double> wall_y;      // [parts] Y* against a half-space of the same material
  std::vector<ContactModel> pair;  // [parts * parts], symmetric
  std::vector<ContactModel> wall;  // [parts * walls]
  double normk = 0.01;             // NORMK (the linear time step)
  // The sub-models the sphere-sphere kernel runs: those of any pair (and
  // the tangential spring when a wall has friction).
  ContactOptions options;

  static ContactParameters from(const Model& model);
  const ContactModel& pair_model(int32_t a, int32_t b) const { return pair[size_t(a) * parts + b]; }
  // Largest capillary rupture distance over pairs of spheres up to radius r_max.
  double capillary_reach(double r_max) const;
};

struct ForceStats {
  int64_t contacts = 0;         // touching pairs
  int64_t bridges = 0;          // capillary bridges between separated spheres
  double elastic_energy = 0.0;  // stored in the springs (only when asked)
  // max over the contacts of depth - kDeepOverlap * (the smaller radius):
  // positive when one is deeper than the blow-up guard allows (-inf: none).
  double deep = -std::numeric_limits<double>::infinity();
};

// `record` (nullptr: none) receives each pair's or wall candidate's force
// on the sphere (on the owner, from its partner; zero where there is none):
// [nl.pairs()] / [wc.size()].
ForceStats pair_forces(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt, bool energy,
                       Vec3* record = nullptr);
ForceStats wall_forces(const ContactParameters& cp, const std::vector<PlanarWall>& walls, Particles& p,
                       WallContacts& wc, double dt, bool energy, Vec3* record = nullptr);
// The capillary bridges' potential (<= 0) at the current positions, for the
// energy steps: a pass of its own, so the force kernel carries nothing of it.
double capillary_energy(const ContactParameters& cp, const Particles& p, const NeighbourList& nl);

}  // namespace demfem
