#include "demfem/io/output.hpp"

namespace demfem::io {

void RbforcWriter::write(const fem::Structure& fem) {
  for (const fem::RigidResultant& r : fem.rigid_resultants())
    std::fprintf(csv_.get(), "%.9e,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", fem.time(),
                 static_cast<long long>(r.part_id), r.force.x, r.force.y, r.force.z, r.moment.x, r.moment.y,
                 r.moment.z);
  csv_.flush();
}

void RbdoutWriter::write(const fem::Structure& fem) {
  const std::vector<fem::RigidBody>& bodies = fem.rigid_bodies();
  const std::vector<fem::RigidResultant> parts = fem.rigid_resultants();  // the part ids, in body order
  for (size_t b = 0; b < bodies.size(); ++b) {
    const Vec3 x = bodies[b].centre(), v = bodies[b].velocity(), w = bodies[b].angular_velocity();
    std::fprintf(csv_.get(), "%.9e,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", fem.time(),
                 static_cast<long long>(parts[b].part_id), x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z);
  }
  csv_.flush();
}

void DeforcWriter::write(const fem::Structure& fem) {
  const fem::DiscreteSet& set = fem.discretes();
  for (size_t k = 0; k < set.size(); ++k) {
    double elongation = 0.0;
    const double force = set.force(k, fem.positions().data(), fem.velocities().data(), &elongation);
    std::fprintf(csv_.get(), "%.9e,%lld,%.9e,%.9e\n", fem.time(),
                 static_cast<long long>(set.elements()[k].id), force, elongation);
  }
  csv_.flush();
}

}  // namespace demfem::io
