#include "demfem/io/output.hpp"

namespace demfem::io {

GlstatWriter::GlstatWriter(const std::string& path, Resume resume)
    : csv_(path,
           "time,step,dt,particles,contacts,kinetic_energy,rotational_energy,elastic_energy,"
           "wall_contacts,bridges,removed,rebuilds,fe_internal_energy,fe_kinetic_energy,fe_external_work,"
           "fe_hourglass_energy,fe_damping_energy,injected,injected_mass,removed_mass,bonds,broken_bonds,"
           "bond_released_energy,total_energy,external_work,dissipated_energy,capillary_energy,"
           "surface_elastic_energy\n",
           resume) {}

void GlstatWriter::write(const world::World& world) {
  const Simulation& sim = world.dem();
  const fem::Structure* fem = world.fem();
  const Energies e = sim.energies();
  const fem::FemEnergies fe = fem ? fem->energies() : fem::FemEnergies{};
  const world::EnergyBalance b = world.energy_balance();
  double surface_elastic = 0.0;
  for (const coupling::DeSurfaceCoupling& c : world.couplings()) surface_elastic += c.elastic_energy();
  std::fprintf(csv_.get(),
               "%.9e,%lld,%.9e,%zu,%lld,%.9e,%.9e,%.9e,%lld,%lld,%lld,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%lld,%."
               "9e,%.9e,%lld,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n",
               sim.time(), static_cast<long long>(sim.steps()), sim.dt(), sim.size(),
               static_cast<long long>(sim.contacts()), e.kinetic, e.rotational, e.elastic,
               static_cast<long long>(sim.wall_contact_count()), static_cast<long long>(sim.bridges()),
               static_cast<long long>(sim.removed()), static_cast<long long>(sim.rebuilds()), fe.internal,
               fe.kinetic, fe.external, fe.hourglass, fe.damping, static_cast<long long>(sim.injected()),
               sim.injected_mass(), sim.removed_mass(), static_cast<long long>(sim.bonds().stats().intact),
               static_cast<long long>(sim.bonds().stats().broken), sim.bonds().stats().released_energy,
               b.total(), b.external, b.dissipated(), e.capillary, surface_elastic);
  csv_.flush();
}

}  // namespace demfem::io
