#include "demfem/io/output.hpp"

namespace demfem::io {

void RcforcWriter::write(double time, const std::vector<coupling::DeSurfaceCoupling>& couplings) {
  for (const coupling::DeSurfaceCoupling& c : couplings)
    for (const coupling::SurfaceForce& f : c.surface_forces())
      std::fprintf(csv_.get(), "%.9e,%lld,%.9e,%.9e,%.9e\n", time, static_cast<long long>(f.part_id),
                   f.force.x, f.force.y, f.force.z);
  csv_.flush();
}

}  // namespace demfem::io
