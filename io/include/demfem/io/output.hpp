#pragma once
// Result files of a run: glstat.csv (global statistics), states.h5 with
// states.xdmf beside it (particle states for ParaView), summary.json.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "demfem/core/simulation.hpp"
#include "demfem/coupling/coupling.hpp"
#include "demfem/fem/structure.hpp"
#include "demfem/world/world.hpp"

namespace demfem::io {

// Where a resumed run's outputs go on (demfem restart): the rows and states
// up to `after` (the checkpoint's time) are kept, later ones (written by the
// run after its checkpoint, before it stopped) dropped, new ones appended.
// NaN: a new run (the files are written anew).
struct Resume {
  double after = std::numeric_limits<double>::quiet_NaN();
  bool on() const { return !std::isnan(after); }
  // A time read back from a file (printed to 10 digits) at or before `after`.
  bool keeps(double t) const { return t <= after + 1e-9 * std::fabs(after) + 1e-300; }
};

// A CSV file of the writers below: opened with its header line, flushed
// after each output (a run killed midway keeps every row written). Resumed,
// an existing file keeps its header and the rows whose time (the first
// column) Resume keeps.
class CsvFile {
 public:
  CsvFile(const std::string& path, const char* header, Resume resume = {});  // throws Error(IoError)
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  std::FILE* get() const { return file_; }
  void flush() const;  // throws Error(IoError) naming the file

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

// glstat.csv: time,step,dt,particles,contacts,kinetic_energy,rotational_energy,
// then elastic_energy,wall_contacts,bridges,removed,rebuilds, then the FE
// energies fe_internal_energy,fe_kinetic_energy,fe_external_work,
// fe_hourglass_energy,fe_damping_energy (zero without FE parts), then
// injected,injected_mass,removed_mass (totals since the start), then
// bonds,broken_bonds,bond_released_energy (intact now; broken and the energy
// they held, since the start), then the whole run's balance (EnergyBalance
// in world.hpp): total_energy,external_work,dissipated_energy,
// capillary_energy,surface_elastic_energy.
class GlstatWriter {
 public:
  explicit GlstatWriter(const std::string& path, Resume resume = {});  // throws Error(IoError)
  void write(const world::World& world);

 private:
  CsvFile csv_;
};

// rbforc.csv: time,pid,fx,fy,fz,mx,my,mz, a row per rigid part per output:
// the resultant of the loads and contact forces on the part (not the
// constraint reactions), the moment about its centre of mass.
class RbforcWriter {
 public:
  explicit RbforcWriter(const std::string& path, Resume resume = {})
      : csv_(path, "time,pid,fx,fy,fz,mx,my,mz\n", resume) {}  // throws Error(IoError)
  void write(const fem::Structure& fem);

 private:
  CsvFile csv_;
};

// rbdout.csv: time,pid,x,y,z,vx,vy,vz,wx,wy,wz, a row per rigid part per
// output (LS-DYNA's RBDOUT): the centre of mass, its velocity and the
// angular velocity (the leapfrog values, half a step before t).
class RbdoutWriter {
 public:
  explicit RbdoutWriter(const std::string& path, Resume resume = {})
      : csv_(path, "time,pid,x,y,z,vx,vy,vz,wx,wy,wz\n", resume) {}  // throws Error(IoError)
  void write(const fem::Structure& fem);

 private:
  CsvFile csv_;
};

// deforc.csv: time,eid,force,elongation, a row per discrete element
// (*ELEMENT_DISCRETE) per output (LS-DYNA's DEFORC): its force (> 0
// tension, S included) and its elongation L - L0 + OFFSET.
class DeforcWriter {
 public:
  explicit DeforcWriter(const std::string& path, Resume resume = {})
      : csv_(path, "time,eid,force,elongation\n", resume) {}  // throws Error(IoError)
  void write(const fem::Structure& fem);

 private:
  CsvFile csv_;
};

// rcforc.csv: time,surface,fx,fy,fz, a row per surface part of each
// DE-to-surface coupling per output: the resultant of the contact forces the
// spheres put on the part (`surface` is the part id).
class RcforcWriter {
 public:
  explicit RcforcWriter(const std::string& path, Resume resume = {})
      : csv_(path, "time,surface,fx,fy,fz\n", resume) {}  // throws Error(IoError)
  void write(double time, const std::vector<coupling::DeSurfaceCoupling>& couplings);

 private:
  CsvFile csv_;
};

// measure_ID.csv: time,spheres,solid_fraction,coordination,
// coordination_mech,sxx,syy,szz,sxy,syz,szx, a row per output of one
// *DEMFEM_MEASURE_REGION (Measurement in core/measure.hpp; stresses tension
// positive).
class MeasureWriter {
 public:
  explicit MeasureWriter(const std::string& path, Resume resume = {})
      : csv_(path, "time,spheres,solid_fraction,coordination,coordination_mech,sxx,syy,szz,sxy,syz,szx\n",
             resume) {}  // throws Error(IoError)
  void write(const Measurement& m);

 private:
  CsvFile csv_;
};

// volume_ID.csv: time,volume,inner_volume,area of one *DEMFEM_MEASURE_VOLUME:
// the volume its closed surface encloses (mid-surfaces), the same net of
// half the elements' thicknesses, the surface's area.
class VolumeWriter {
 public:
  explicit VolumeWriter(const std::string& path, Resume resume = {})
      : csv_(path, "time,volume,inner_volume,area\n", resume) {}  // throws Error(IoError)
  void write(double time, const fem::EnclosedVolume& v);

 private:
  CsvFile csv_;
};

// states.h5: a group /states/NNNNNN per output with `time` and the datasets
// id (N, int64), position, velocity, angular_velocity, force (N x 3), radius (N).
// `force` is the contact force (spheres and walls), without body loads.
// With FE parts, the group also holds nodes/ (id, position, velocity) and
// shells/ (id, part, connectivity: M x 4 node ids with N3 = N4 for triangles,
// topology: the same as 0-based rows of nodes/, stress and strain: M x 6 in
// global axes xx, yy, zz, xy, yz, zx). states.xdmf indexes them as a
// temporal collection of a point cloud (spheres) beside a quad mesh. With
// bonds, bonds/ holds topology (M x 2 rows of this state's spheres), spheres
// (M x 2 ids), broken (0 intact, 1 broken), sigma and tau (M); the XDMF
// draws them as lines between the spheres.
class StatesWriter {
 public:
  // Resumed, an existing states.h5 keeps the states Resume keeps (the
  // later ones are removed) and the new ones follow them.
  explicit StatesWriter(const std::string& dir, Resume resume = {});  // throws Error(IoError)
  ~StatesWriter();
  StatesWriter(const StatesWriter&) = delete;
  StatesWriter& operator=(const StatesWriter&) = delete;
  void write(const Simulation& sim, const fem::Structure* fem = nullptr);
  int64_t count() const { return static_cast<int64_t>(times_.size()); }
  void close();  // writes the XDMF index; also called by the destructor

 private:
  std::string dir_;
  int64_t file_ = -1;  // hid_t
  std::vector<double> times_;
  std::vector<size_t> sizes_;
  std::vector<size_t> fe_nodes_, fe_elements_, bonds_;
  void keep_states_up_to(Resume resume);
};

// The result files of a run in one directory: glstat.csv, states.h5 +
// states.xdmf, and with rigid parts rbforc.csv and rbdout.csv, with discrete
// elements deforc.csv, with couplings rcforc.csv,
// with measurement regions measure_ID.csv (a row where the contact forces
// of the step were kept: not after a step that failed).
// Written from a World; they hold no state of the run, only open files.
class OutputFiles {
 public:
  // Creates the directory and opens the files (throws Error(IoError)).
  OutputFiles(const world::World& world, const std::string& dir, Resume resume = {});
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  // A glstat row (and rbforc, rcforc rows) and/or a state, of the world now.
  void write(const world::World& world, const world::OutputsDue& what);
  void close();  // writes the XDMF index; also called by the destructor
  // The files it writes, by name: glstat.csv, states.h5, states.xdmf, ...
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::unique_ptr<GlstatWriter> glstat_;
  std::unique_ptr<StatesWriter> states_;
  std::unique_ptr<RbforcWriter> rbforc_;
  std::unique_ptr<RbdoutWriter> rbdout_;
  std::unique_ptr<DeforcWriter> deforc_;
  std::unique_ptr<RcforcWriter> rcforc_;
  std::vector<std::unique_ptr<MeasureWriter>> measures_;  // [measure regions]
  std::vector<std::unique_ptr<VolumeWriter>> volumes_;    // [volume measures]
};

// specimen.k: the spheres of the world now as *NODE,
// *ELEMENT_DISCRETE_SPHERE_VOLUME (radius; MASS and INERTIA 0, so the masses
// follow the including deck's density) and *INITIAL_VELOCITY_NODE (v(t),
// w(t)), in 17 digits; written to a temporary file and renamed. Throws
// Error(IoError).
void write_specimen(const world::World& world, const std::string& path);

struct Summary {
  std::string status = "ok";
  Status code = Status::Ok;  // of an error (not written: status and message say it)
  std::string message;
  double end_time = 0.0;
  int64_t steps = 0;
  double dt = 0.0;
  int64_t particles = 0;
  int64_t contacts = 0;
  int64_t removed = 0;
  int64_t neighbour_builds = 0;  // neighbour list builds since the start (LAMMPS's "Neighbor list builds")
  int64_t neighbour_insertions = 0;  // a source's spheres added to the lists without a build
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  // Of wall_seconds, the steps' phases (world::World::phase_seconds): the
  // DEM, the FE structures, the DE-to-surface couplings.
  double seconds_dem = 0.0, seconds_fe = 0.0, seconds_coupling = 0.0;
  int64_t fe_nodes = 0;
  int64_t fe_elements = 0;
  int64_t rigid_bodies = 0;
  int64_t fe_folded_points = 0;      // the most membrane points folded at any step (fem::Structure)
  int64_t fe_membrane_substeps = 1;  // steps per membrane force update at the end (*CONTROL_SUBCYCLE)
  int64_t couplings = 0;
  int64_t injected = 0;  // spheres put in by *DEFINE_DE_INJECTION
  double injected_mass = 0.0;
  double removed_mass = 0.0;       // of the spheres that left the domain or the active region
  std::vector<std::string> files;  // the result files written (not written to summary.json)
  std::string checkpoint;          // the last checkpoint written ("" none), relative to the output folder
};

void write_summary(const std::string& path, const Summary& s);  // throws Error(IoError)

}  // namespace demfem::io
