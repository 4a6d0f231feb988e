#include <cerrno>
#include <cstring>

#include "demfem/io/output.hpp"

namespace demfem::io {

MeasureWriter::MeasureWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
  std::fputs("time,spheres,solid_fraction,coordination,coordination_mech,sxx,syy,szz,sxy,syz,szx\n", file_);
}

MeasureWriter::~MeasureWriter() {
  if (file_) std::fclose(file_);
}

void MeasureWriter::write(const Measurement& m) {
  const std::array<double, 6>& s = m.stress;
  std::fprintf(file_, "%.9e,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", m.time,
               static_cast<long long>(m.spheres), m.solid_fraction, m.coordination, m.coordination_mech, s[0],
               s[1], s[2], s[3], s[4], s[5]);
  if (std::fflush(file_) != 0) throw Error(Status::IoError, path_ + ": write failed");
}

VolumeWriter::VolumeWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
  std::fputs("time,volume,inner_volume,area\n", file_);
}

VolumeWriter::~VolumeWriter() {
  if (file_) std::fclose(file_);
}

void VolumeWriter::write(double time, const fem::EnclosedVolume& v) {
  std::fprintf(file_, "%.9e,%.9e,%.9e,%.9e\n", time, v.volume, v.inner, v.area);
  if (std::fflush(file_) != 0) throw Error(Status::IoError, path_ + ": write failed");
}

}  // namespace demfem::io
