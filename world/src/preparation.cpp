// The radius expansion of specimen preparation (preparation.hpp): grow
// before each step, check the region after.
#include <algorithm>
#include <cmath>
#include <string>

#include "demfem/world/world.hpp"

namespace demfem::world {

void World::start_expansion() {
  const std::string what = "*DEMFEM_RADIUS_EXPANSION: ";
  if (FieldCheck e = expansion_.check())
    throw Error(Status::InvalidInput, what + "field " + e->field + " " + e->rule);
  size_t k = 0;
  while (k < regions_.size() && regions_[k].id != expansion_.region_id) ++k;
  if (k == regions_.size())
    throw Error(Status::InvalidInput, what + "field RID: region " + std::to_string(expansion_.region_id) +
                                          " is not defined (*DEMFEM_MEASURE_REGION)");
  if (sim_->size() == 0) throw Error(Status::InvalidInput, what + "there are no spheres to grow");
  expansion_region_ = k;
  growing_ = true;
  // The growth's work needs each step's contact forces.
  sim_->record_contact_forces(true);
}

Status World::grow() {
  surface_contacts(growth_contacts_);  // no allocation once it has grown
  const double rel = expansion_.rate * dt() * growth_error_;
  const std::vector<double>& r = sim_->particles().radius;
  const double r_max = r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
  const Status s = sim_->grow_radii(1.0 + rel, growth_contacts_);
  if (s != Status::Ok) return fail(s, sim_->last_error());
  for (coupling::DeSurfaceCoupling& c : couplings_) c.note_sphere_growth(std::abs(rel) * r_max);
  return Status::Ok;
}

void World::check_expansion() {
  if (steps() % kExpansionCheckSteps != 0) return;
  const Measurement m = measure(regions_[expansion_region_]);
  const std::array<double, 6>& s = m.stress;
  expansion_value_ = expansion_.mode == RadiusExpansion::Target::SolidFraction ? m.solid_fraction
                                                                               : -(s[0] + s[1] + s[2]) / 3.0;
  const bool stress = expansion_.mode == RadiusExpansion::Target::MeanStress;
  if (expansion_reached_ < 0.0 && expansion_value_ >= expansion_.target) expansion_reached_ = time();
  if (expansion_reached_ < 0.0) return;
  if (stress) {  // held: grow or shrink by the error
    growth_error_ = std::clamp((expansion_.target - expansion_value_) / expansion_.target, -1.0, 1.0);
    return;
  }
  growing_ = false;
  sim_->record_contact_forces(measure_any_step_);
}

}  // namespace demfem::world
