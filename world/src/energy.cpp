// The World's energy balance and the blow-up guard's energy test
// (EnergyBalance in world.hpp).
#include <cmath>
#include <limits>
#include <sstream>

#include "demfem/world/world.hpp"

namespace demfem::world {

EnergyBalance World::energy_balance() const {
  EnergyBalance b;
  const Energies de = sim_->energies();
  const DeWork& dw = sim_->work();
  b.kinetic = de.kinetic + de.rotational;
  b.elastic = de.elastic;
  b.capillary = de.capillary;
  b.damping = sim_->bonds().stats().released_energy;
  b.initial = initial_energy_;
  b.external = dw.body + dw.injected - dw.removed + dw.host + dw.growth;
  if (fem_) {
    const fem::FemEnergies fe = fem_->energies();
    b.kinetic += fe.kinetic;
    b.internal = fe.internal;
    b.damping += fe.damping;
    // The structure counts the couplings' forces as external; in the world
    // they are contact forces, whose work the springs and the spheres hold.
    // A host surface's nodes are massless and driven: the host does the
    // work of their contacts on the spheres.
    b.external += fe.external + host_surface_work_;
    for (const coupling::DeSurfaceCoupling& c : couplings_) b.external -= c.work_on_surface();
  }
  for (const coupling::DeSurfaceCoupling& c : couplings_) {
    b.elastic += c.elastic_energy();
    b.external += c.belt_work();
  }
  return b;
}

std::string World::largest_kinetic_energy() const {
  // The holder: 0 a sphere, 1 an FE node, 2 a rigid FE part; its index.
  int kind = -1;
  size_t which = 0;
  double best = -1.0;
  auto consider = [&](double e, int k, size_t i) {
    if (!(e <= best)) {  // a NaN wins: it names the culprit
      best = e;
      kind = k;
      which = i;
    }
  };
  const Particles& p = sim_->particles();
  std::vector<Vec3> v, w;
  sim_->synchronous_velocities(v, w);
  for (size_t i = 0; i < p.size(); ++i)
    consider(0.5 * (p.mass(i) * norm2(v[i]) + p.inertia(i) * norm2(w[i])), 0, i);
  if (fem_) {
    for (size_t i = 0; i < fem_->nodes(); ++i)
      if (fem_->free_inverse_mass(i) > 0.0)
        consider(0.5 * fem_->nodal_mass()[i] * norm2(fem_->synchronous_velocity(i)), 1, i);
    for (size_t k = 0; k < fem_->model().parts.size(); ++k)
      if (const fem::RigidBody* body = fem_->rigid_body_of_part(static_cast<int32_t>(k)))
        consider(body->kinetic_energy(), 2, k);
  }
  std::ostringstream os;
  os.precision(4);
  if (kind == 0)
    os << "node " << p.id[which] << " (part " << sim_->model().parts[static_cast<size_t>(p.part[which])].id
       << ") holds " << best << " J, at " << norm(v[which]) << " m/s";
  else if (kind == 1)
    os << "FE node " << fem_->model().node_id[which] << " holds " << best << " J, at "
       << norm(fem_->synchronous_velocity(which)) << " m/s";
  else if (kind == 2)
    os << "rigid FE part " << fem_->model().parts[which].id << " holds " << best << " J, at "
       << norm(fem_->rigid_body_of_part(static_cast<int32_t>(which))->velocity()) << " m/s";
  else
    os << "nothing moves";
  return os.str();
}

Status World::check_energy() {
  const EnergyBalance b = energy_balance();
  const double total = b.total(), given = b.initial + b.external;
  std::ostringstream os;
  os.precision(4);
  // The energies written out must be numbers: a value of the deck that
  // overflows (a load curve of 1e300) shows first there.
  if (!std::isfinite(total) || !std::isfinite(given)) {
    const Energies e = sim_->energies();
    os << "the energies are not finite at step " << steps() << ", time " << time() << " (spheres: kinetic "
       << e.kinetic << ", rotational " << e.rotational << ", elastic " << e.elastic << "; all: kinetic "
       << b.kinetic << ", internal " << b.internal << ", external work " << b.external
       << "): a value of the model overflows (a velocity, a load curve, a radius, a bond area)";
    return fail(Status::NonFiniteState, os.str());
  }
  peak_given_ = std::max(peak_given_, std::abs(given));
  const double created = total - given;
  if (!(created > kEnergyGrowth * std::max(peak_given_, std::numeric_limits<double>::min())))
    return Status::Ok;
  os << "energy from nowhere at step " << steps() << ", time " << time() << ": the run holds " << total
     << " J (kinetic " << b.kinetic << ", elastic " << b.elastic << ", FE internal " << b.internal
     << ") but was given " << given << " J (initial " << b.initial << ", external work " << b.external
     << "), the most it ever was " << peak_given_ << " J; the most: " << largest_kinetic_energy()
     << ". Likely causes: a time step above the stable one (dt " << dt()
     << (time_control_.dtinit > 0.0 ? ", fixed by DTINIT" : "")
     << "), a contact or element too stiff for the mass it moves (a light node or rigid body)";
  return fail(Status::NonFiniteState, os.str());
}

}  // namespace demfem::world
