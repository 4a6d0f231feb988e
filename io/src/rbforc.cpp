#include <cerrno>
#include <cstring>

#include "demfem/io/output.hpp"

namespace demfem::io {

RbforcWriter::RbforcWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
  std::fputs("time,pid,fx,fy,fz,mx,my,mz\n", file_);
}

RbforcWriter::~RbforcWriter() {
  if (file_) std::fclose(file_);
}

void RbforcWriter::write(const fem::Structure& fem) {
  for (const fem::RigidResultant& r : fem.rigid_resultants())
    std::fprintf(file_, "%.9e,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", fem.time(),
                 static_cast<long long>(r.part_id), r.force.x, r.force.y, r.force.z, r.moment.x, r.moment.y,
                 r.moment.z);
  if (std::fflush(file_) != 0) throw Error(Status::IoError, path_ + ": write failed");
}

RbdoutWriter::RbdoutWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
  std::fputs("time,pid,x,y,z,vx,vy,vz,wx,wy,wz\n", file_);
}

RbdoutWriter::~RbdoutWriter() {
  if (file_) std::fclose(file_);
}

void RbdoutWriter::write(const fem::Structure& fem) {
  const std::vector<fem::RigidBody>& bodies = fem.rigid_bodies();
  const std::vector<fem::RigidResultant> parts = fem.rigid_resultants();  // the part ids, in body order
  for (size_t b = 0; b < bodies.size(); ++b) {
    const Vec3 x = bodies[b].centre(), v = bodies[b].velocity(), w = bodies[b].angular_velocity();
    std::fprintf(file_, "%.9e,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", fem.time(),
                 static_cast<long long>(parts[b].part_id), x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z);
  }
  if (std::fflush(file_) != 0) throw Error(Status::IoError, path_ + ": write failed");
}

}  // namespace demfem::io
