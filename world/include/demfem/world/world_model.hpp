#pragma once
// The model of a whole run: everything fixed while it runs, each held once
// (MuJoCo's model/data split, for the DEM, the FE structures and the
// couplings together). A deck (io) and the C API (capi) both build one,
// translating only their own field names; a World runs it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "demfem/base/loading.hpp"
#include "demfem/core/measure.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"
#include "demfem/coupling/definition.hpp"
#include "demfem/fem/model.hpp"
#include "demfem/world/deck_source.hpp"
#include "demfem/world/preparation.hpp"
#include "demfem/world/servo.hpp"

namespace demfem::world {

// A surface mesh whose motion a host code owns (the C API's host surface):
// *MAT_NULL segments of their own FE part whose nodes the host places, in a
// DE-to-surface coupling with the coupled spheres.
struct HostSurfaceSpec {
  int32_t sphere_part = -1;                      // index into Model::parts; -1: every sphere
  std::vector<Vec3> x0;                          // [n] initial node positions
  std::vector<std::array<int32_t, 4>> segments;  // [m] 0-based rows of x0; [2] == [3]: a triangle
  double thickness = 0.0;
  double youngs = 2.1e11, poisson = 0.3;  // for the Hertz law's E*
  // Friction, damping, belt, SFP, SFT, BSORT; its parts and spheres are
  // filled in when the world is built.
  coupling::CouplingDefinition coupling;
};

// *DATABASE_GLSTAT and *DATABASE_BINARY_D3PLOT: the output intervals (0: at
// the start and the end only).
struct OutputSchedule {
  double glstat_dt = 0.0;
  double d3plot_dt = 0.0;
  // *DATABASE_BINARY_RUNRSF: a checkpoint every CYCL steps (0: none), the
  // last NR kept (io/checkpoint.hpp; `demfem run --checkpoint-every`).
  int64_t checkpoint_every = 0;
  int64_t checkpoint_keep = 1;
  // DT not negative; CYCL not negative; NR at least 1.
  FieldCheck check() const {
    if (checkpoint_every < 0) return FieldError{"CYCL", "must not be negative"};
    if (checkpoint_keep < 1) return FieldError{"NR", "must be at least 1"};
    return rule::first({rule::not_negative("DT", glstat_dt), rule::not_negative("DT", d3plot_dt)});
  }
};

// *DEMFEM_MEASURE_VOLUME: the volume a closed surface of FE parts encloses
// (fem/enclosed_volume.hpp), written to volume_ID.csv at DT (0: the glstat
// interval): a triaxial specimen's membrane and platens.
struct VolumeMeasure {
  int64_t id = 0;
  std::vector<int32_t> parts;  // indices into the FE model's parts
  double dt = 0.0;
  // ID positive, DT not negative, at least one part.
  FieldCheck check() const {
    if (id <= 0) return FieldError{"ID", "must be a positive integer"};
    if (parts.empty()) return FieldError{"PSID", "must name at least one FE part"};
    return rule::not_negative("DT", dt);
  }
};

struct WorldModel {
  std::string title;
  Model dem;          // the DEM: materials, parts, contact laws, walls, domain, sources, bonds
  Particles spheres;  // the spheres at t = 0
  fem::Model fem;     // the FE structures (empty without FE parts)
  // The DE-to-surface couplings (*DEFINE_DE_TO_SURFACE_COUPLING, or by calls),
  // their spheres and FE parts resolved.
  std::vector<coupling::CouplingDefinition> couplings;
  std::vector<HostSurfaceSpec> hosts;
  TimeControl time;       // *CONTROL_TERMINATION, *CONTROL_TIMESTEP
  OutputSchedule output;  // *DATABASE_GLSTAT, *DATABASE_BINARY_D3PLOT
  Loading loading;        // *DEFINE_CURVE, *LOAD_BODY_X/Y/Z: for the DEM and the FE parts
  // *DEMFEM_RADIUS_EXPANSION (none: expansion.region_id 0).
  RadiusExpansion expansion;
  // *DEMFEM_SERVO: rigid parts driven to a contact force.
  std::vector<ServoDefinition> servos;
  // *DEMFEM_MEASURE_REGION: measured at their intervals (measure_ID.csv).
  std::vector<MeasureRegion> measure_regions;
  std::vector<VolumeMeasure> volume_measures;  // *DEMFEM_MEASURE_VOLUME
  // A host measures whenever it likes (the C API): keep the contact forces
  // of every step, not only of the steps a region is due.
  bool measure_any_step = false;
  std::vector<std::string> warnings;  // e.g. the list of ignored keywords
  // The deck's files as read (io::read_deck): the deck first, then each file
  // it includes; empty for a model built by calls.
  std::vector<DeckSource> sources;
};

// The node ids of the spheres of a part (-1: all), ascending; the part
// indices the same selection names (for spheres injected later).
std::vector<int64_t> sphere_ids(const Particles& p, int32_t part);
std::vector<int32_t> sphere_parts(size_t parts, int32_t part);

}  // namespace demfem::world
