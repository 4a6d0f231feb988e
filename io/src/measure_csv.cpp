#include "demfem/io/output.hpp"

namespace demfem::io {

void MeasureWriter::write(const Measurement& m) {
  const std::array<double, 6>& s = m.stress;
  std::fprintf(csv_.get(), "%.9e,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", m.time,
               static_cast<long long>(m.spheres), m.solid_fraction, m.coordination, m.coordination_mech, s[0],
               s[1], s[2], s[3], s[4], s[5]);
  csv_.flush();
}

void VolumeWriter::write(double time, const fem::EnclosedVolume& v) {
  std::fprintf(csv_.get(), "%.9e,%.9e,%.9e,%.9e\n", time, v.volume, v.inner, v.area);
  csv_.flush();
}

}  // namespace demfem::io
