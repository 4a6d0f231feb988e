#include <filesystem>

#include "demfem/io/output.hpp"

namespace demfem::io {

OutputFiles::OutputFiles(const world::World& world, const std::string& dir, Resume resume) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(Status::IoError, dir + ": cannot create the output directory: " + ec.message());
  glstat_ = std::make_unique<GlstatWriter>(dir + "/glstat.csv", resume);
  states_ = std::make_unique<StatesWriter>(dir, resume);
  names_ = {"glstat.csv", "states.h5", "states.xdmf", "summary.json"};
  const fem::Structure* fe = world.fem();
  if (fe && !fe->rigid_bodies().empty()) {
    rbforc_ = std::make_unique<RbforcWriter>(dir + "/rbforc.csv", resume);
    rbdout_ = std::make_unique<RbdoutWriter>(dir + "/rbdout.csv", resume);
    names_.insert(names_.end(), {"rbforc.csv", "rbdout.csv"});
  }
  if (fe && fe->discretes().size() > 0) {
    deforc_ = std::make_unique<DeforcWriter>(dir + "/deforc.csv", resume);
    names_.push_back("deforc.csv");
  }
  if (!world.couplings().empty()) {
    rcforc_ = std::make_unique<RcforcWriter>(dir + "/rcforc.csv", resume);
    names_.push_back("rcforc.csv");
  }
  for (const MeasureRegion& r : world.measure_regions()) {
    names_.push_back("measure_" + std::to_string(r.id) + ".csv");
    measures_.push_back(std::make_unique<MeasureWriter>(dir + "/" + names_.back(), resume));
  }
  for (const world::VolumeMeasure& v : world.volume_measures()) {
    names_.push_back("volume_" + std::to_string(v.id) + ".csv");
    volumes_.push_back(std::make_unique<VolumeWriter>(dir + "/" + names_.back(), resume));
  }
}

OutputFiles::~OutputFiles() = default;

void OutputFiles::write(const world::World& world, const world::OutputsDue& what) {
  const fem::Structure* fe = world.fem();
  if (what.glstat) {
    glstat_->write(world);
    if (rbforc_) rbforc_->write(*fe);
    if (rbdout_) rbdout_->write(*fe);
    if (deforc_) deforc_->write(*fe);
    if (rcforc_) rcforc_->write(world.time(), world.couplings());
  }
  if (what.states) states_->write(world.dem(), fe);
  for (size_t k = 0; k < measures_.size() && k < what.regions.size(); ++k) {
    Measurement m;
    if (what.regions[k] && world.measure(k, m) == Status::Ok) measures_[k]->write(m);
  }
  for (size_t k = 0; k < volumes_.size() && k < what.volumes.size(); ++k)
    if (what.volumes[k]) volumes_[k]->write(world.time(), world.enclosed_volume(k));
}

void OutputFiles::close() {
  if (states_) states_->close();
}

}  // namespace demfem::io
