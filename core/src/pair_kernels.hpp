#pragma once
// The sphere-sphere kernels behind pair_forces (forces.hpp): the general one
// (forces.cpp) and the batched one of the common cases (pair_batch.cpp),
// which gives the same forces, torques and springs.
#include "demfem/core/forces.hpp"

namespace demfem {

// True when the batched kernel covers the run: either law, with or without
// friction and rolling; no twisting or cohesion.
bool batch_applies(const ContactParameters& cp, const NeighbourList& nl);
ForceStats batch_pair_forces(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt,
                             bool energy, Vec3* record);
// The general kernel, whatever the law and sub-models (for the tests of the
// batched one).
ForceStats general_pair_forces(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt,
                               bool energy, Vec3* record);

}  // namespace demfem
