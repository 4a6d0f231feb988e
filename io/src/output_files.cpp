#include <filesystem>

#include "demfem/io/output.hpp"

namespace demfem::io {

OutputFiles::OutputFiles(const world::World& world, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(Status::IoError, dir + ": cannot create the output directory: " + ec.message());
  glstat_ = std::make_unique<GlstatWriter>(dir + "/glstat.csv");
  states_ = std::make_unique<StatesWriter>(dir);
  const fem::Structure* fe = world.fem();
  if (fe && !fe->rigid_bodies().empty()) rbforc_ = std::make_unique<RbforcWriter>(dir + "/rbforc.csv");
  if (!world.couplings().empty()) rcforc_ = std::make_unique<RcforcWriter>(dir + "/rcforc.csv");
}

OutputFiles::~OutputFiles() = default;

void OutputFiles::write(const world::World& world, const world::OutputsDue& what) {
  const fem::Structure* fe = world.fem();
  if (what.glstat) {
    glstat_->write(world);
    if (rbforc_) rbforc_->write(*fe);
    if (rcforc_) rcforc_->write(world.time(), world.couplings());
  }
  if (what.states) states_->write(world.dem(), fe);
}

void OutputFiles::close() {
  if (states_) states_->close();
}

}  // namespace demfem::io
