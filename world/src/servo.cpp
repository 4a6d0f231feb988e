// The servos (servo.hpp): their prescribed motions in the FE model, and the
// velocity each sets before a step from the contact force on its part.
#include <string>

#include "demfem/world/world.hpp"

namespace demfem::world {

void World::add_servo_motions(fem::Model& fm) {
  for (const ServoDefinition& s : servos_) {
    const std::string what = "*DEMFEM_SERVO of part " + std::to_string(s.part_id) + ": ";
    if (FieldCheck e = s.check())
      throw Error(Status::InvalidInput, what + "field " + e->field + " " + e->rule);
    if (s.part < 0 || s.part >= static_cast<int32_t>(fm.parts.size()) ||
        fm.materials[static_cast<size_t>(fm.parts[static_cast<size_t>(s.part)].material)].kind !=
            fem::MaterialKind::Rigid)
      throw Error(Status::InvalidInput, what + "the part is not a *MAT_RIGID part");
    for (const fem::PrescribedMotion& pm : fm.motions)
      if (pm.rigid_part == s.part && pm.dof == s.dof)
        throw Error(Status::InvalidInput, what + "DOF " + std::to_string(s.dof) +
                                              " of the part is also a *BOUNDARY_PRESCRIBED_MOTION_RIGID "
                                              "(or another servo): one of them must go");
    fem::PrescribedMotion pm;
    pm.rigid_part = s.part;
    pm.dof = s.dof;
    pm.servo = true;
    servo_motion_.push_back(fm.motions.size());
    fm.motions.push_back(pm);
  }
}

double World::servo_force(size_t k) const {
  const ServoDefinition& s = servos_[k];
  double f = 0.0;
  for (const coupling::DeSurfaceCoupling& c : couplings_)
    for (const coupling::SurfaceForce& sf : c.surface_forces())
      if (sf.part_id == s.part_id) f += sf.force[s.dof - 1];
  return f;
}

void World::drive_servos() {
  for (size_t k = 0; k < servos_.size(); ++k) {
    const ServoDefinition& s = servos_[k];
    const double target = s.scale * fem_->loading().curve_value(s.curve, time(), 1.0);
    fem_->set_servo_velocity(servo_motion_[k], s.velocity(servo_force(k), target));
  }
}

}  // namespace demfem::world
