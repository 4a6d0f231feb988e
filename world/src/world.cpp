#include "demfem/world/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>

namespace demfem::world {

std::vector<int32_t> sphere_parts(size_t parts, int32_t part) {
  std::vector<int32_t> out;
  for (size_t k = 0; k < parts; ++k)
    if (part < 0 || static_cast<int32_t>(k) == part) out.push_back(static_cast<int32_t>(k));
  return out;
}

std::vector<int64_t> sphere_ids(const Particles& p, int32_t part) {
  std::vector<int64_t> ids;
  for (size_t i = 0; i < p.size(); ++i)
    if (part < 0 || p.part[i] == part) ids.push_back(p.id[i]);
  std::sort(ids.begin(), ids.end());
  return ids;
}

// In host_surfaces.cpp: the host surfaces become parts of the FE model.
void add_host_parts(fem::Model& fm, const Particles& spheres, size_t sphere_part_count,
                    std::vector<HostSurfaceSpec>& hosts, std::vector<uint32_t>& first_node);

World::World(WorldModel m, coupling::BroadPhaseKind broad_phase)
    : title_(std::move(m.title)), time_control_(m.time), output_(m.output), sources_(std::move(m.sources)) {
  if (FieldCheck e = output_.check())
    throw Error(Status::InvalidInput,
                "*DATABASE_GLSTAT / *DATABASE_BINARY_D3PLOT: field " + e->field + " " + e->rule);
  glstat_clock_.interval = output_.glstat_dt;
  states_clock_.interval = output_.d3plot_dt;
  for (const MeasureRegion& r : m.measure_regions) {
    if (FieldCheck e = r.check())
      throw Error(Status::InvalidInput,
                  "*DEMFEM_MEASURE_REGION " + std::to_string(r.id) + ": field " + e->field + " " + e->rule);
    for (const MeasureRegion& q : regions_)
      if (q.id == r.id)
        throw Error(Status::InvalidInput, "*DEMFEM_MEASURE_REGION " + std::to_string(r.id) +
                                              ": the ID is already used by another region");
    regions_.push_back(r);
    Clock c;
    c.interval = r.dt > 0.0 ? r.dt : output_.glstat_dt;  // DT 0: the glstat interval
    region_clocks_.push_back(c);
  }
  measure_any_step_ = m.measure_any_step;
  for (const VolumeMeasure& v : m.volume_measures) {
    const std::string what = "*DEMFEM_MEASURE_VOLUME " + std::to_string(v.id) + ": ";
    if (FieldCheck e = v.check())
      throw Error(Status::InvalidInput, what + "field " + e->field + " " + e->rule);
    for (int32_t p : v.parts)
      if (p < 0 || p >= static_cast<int32_t>(m.fem.parts.size()))
        throw Error(Status::InvalidInput, what + "a part is not an FE part");
    for (const VolumeMeasure& q : volumes_)
      if (q.id == v.id) throw Error(Status::InvalidInput, what + "the ID is already used by another volume");
    volumes_.push_back(v);
    Clock c;
    c.interval = v.dt > 0.0 ? v.dt : output_.glstat_dt;
    volume_clocks_.push_back(c);
  }
  expansion_ = m.expansion;
  const double dtinit = m.time.dtinit;
  // Spheres to come (from a source) limit the step as those there do.
  const bool spheres = m.spheres.size() > 0 || !m.dem.injections.empty();
  check_node_ids(m);
  servos_ = m.servos;
  if (!servos_.empty() && m.fem.nodes() == 0)
    throw Error(Status::InvalidInput, "*DEMFEM_SERVO: the model has no FE part to drive");
  add_servo_motions(m.fem);
  std::vector<HostSurfaceSpec> hosts = std::move(m.hosts);
  std::vector<uint32_t> first_node;
  add_host_parts(m.fem, m.spheres, m.dem.parts.size(), hosts, first_node);
  const size_t model_couplings = m.couplings.size();
  for (HostSurfaceSpec& h : hosts) m.couplings.push_back(std::move(h.coupling));

  // The DEM and the FE structures get the run's one time control and loading.
  sim_.emplace(std::move(m.dem), std::move(m.spheres), m.loading, m.time);
  if (m.fem.nodes() > 0) {
    fem_.emplace(std::move(m.fem), std::move(m.loading), m.time.tssfac);
    // One step for both: DTINIT when fixed, else the smaller stable one.
    double dt = dtinit > 0.0 ? dtinit : fem_->stable_time_step();
    if (dtinit <= 0.0 && spheres) dt = std::min(dt, sim_->dt());
    if ((!(dt > 0.0) || !std::isfinite(dt)) && dtinit <= 0.0 && !spheres)
      throw Error(
          Status::InvalidInput,
          "nothing limits the time step (only rigid FE parts or host surfaces, no spheres): set DTINIT "
          "in *CONTROL_TIMESTEP");
    sim_->set_time_step(dt);
    fem_->set_time_step(dt);
    for (coupling::CouplingDefinition& def : m.couplings)
      couplings_.emplace_back(std::move(def), *sim_, *fem_, broad_phase);
    // The contacts with light surface nodes may need a smaller step still.
    if (dtinit <= 0.0) {
      for (const coupling::DeSurfaceCoupling& c : couplings_) dt = std::min(dt, c.stable_time_step(*sim_));
      sim_->set_time_step(dt);
      fem_->set_time_step(dt);
    }
  } else if (!m.couplings.empty()) {
    throw Error(Status::InvalidInput, "*DEFINE_DE_TO_SURFACE_COUPLING: the model has no FE surface");
  }
  stable_dt_ = sim_->dt();
  check_run_length();
  for (const ServoDefinition& sv : servos_) {
    bool felt = false;
    for (const coupling::DeSurfaceCoupling& c : couplings_)
      for (const coupling::SurfaceForce& f : c.surface_forces()) felt = felt || f.part_id == sv.part_id;
    if (!felt)
      throw Error(Status::InvalidInput, "*DEMFEM_SERVO of part " + std::to_string(sv.part_id) +
                                            ": the part is the surface of no *DEFINE_DE_TO_SURFACE_COUPLING, "
                                            "so no contact force would ever reach the servo");
  }
  for (size_t s = 0; s < hosts.size(); ++s) {
    Host h;
    h.first = first_node[s];
    h.nodes = static_cast<uint32_t>(hosts[s].x0.size());
    h.coupling = model_couplings + s;
    h.x0 = h.x1 = hosts[s].x0;
    h.v0.assign(h.nodes, Vec3{});
    h.v1 = h.v0;
    h.f_sum.assign(h.nodes, Vec3{});
    h.m_sum.assign(h.nodes, Vec3{});
    h.placed = h.x0;
    h.moved.assign(h.nodes, Vec3{});
    h.f_last.assign(h.nodes, Vec3{});
    hosts_.push_back(std::move(h));
  }
  // The coupling forces of t = 0, so that the first kick feels them.
  const DeControl& de = sim_->model().de;
  warnings_ = sim_->warnings();
  if (fem_)  // a *MAT_NULL surface has no mass: no wave speed to judge
    for (const fem::Material& mat : fem_->model().materials)
      if (mat.kind != fem::MaterialKind::Null)
        if (std::optional<std::string> w = rule::implausible_material(mat.id, mat.youngs, mat.density))
          warnings_.push_back(*w);
  for (coupling::DeSurfaceCoupling& c : couplings_) {
    c.set_deep_fraction(de.pentol);
    if (c.add_forces(*sim_, *fem_) != Status::Ok) throw Error(Status::InvalidInput, c.last_error());
    check_initial_surface_overlaps(c);
  }
  add_host_forces();
  if (has_expansion()) start_expansion();
  initial_energy_ = energy_balance().total();
  peak_given_ = std::abs(initial_energy_);
}

std::string World::surface_overlap(const coupling::DeSurfaceCoupling& c) const {
  const Overlap& o = c.deepest();
  std::ostringstream os;
  os.precision(4);
  os << "node " << o.id_i << " overlaps the surface of FE part "
     << fem_->model().parts[static_cast<size_t>(o.id_j)].id << " by " << o.depth << " (" << 100.0 * o.ratio
     << " % of its radius; the surface's contact face lies half its thickness off the mid-surface)";
  return os.str();
}

void World::check_initial_surface_overlaps(const coupling::DeSurfaceCoupling& c) {
  if (c.deep_contacts() == 0) return;
  const DeControl& de = sim_->model().de;
  std::ostringstream os;
  os << c.deep_contacts() << " initial overlap" << (c.deep_contacts() > 1 ? "s" : "")
     << " of spheres with coupled surfaces deeper than PENTOL = " << 100.0 * de.pentol
     << " % of the radius; the deepest: " << surface_overlap(c);
  // Warned, not refused, however deep: a surface's normal still says which
  // way out while the centre is off the mid-surface.
  if (de.penchk == 1)
    throw Error(Status::InvalidInput, os.str() + " (refused: PENCHK = 1 in *DEMFEM_DE_MODEL)");
  warnings_.push_back(os.str() + " (they push apart at the first step; PENCHK = 1 refuses them)");
}

World::~World() = default;

void World::check_node_ids(const WorldModel& m) {
  // A node id names a sphere or an FE node, never both (the sets, the
  // outputs and the deck's *NODE cards would not know which).
  std::vector<int64_t> spheres = m.spheres.id, fe = m.fem.node_id;
  std::sort(spheres.begin(), spheres.end());
  std::sort(fe.begin(), fe.end());
  std::vector<int64_t> both;
  std::set_intersection(spheres.begin(), spheres.end(), fe.begin(), fe.end(), std::back_inserter(both));
  if (!both.empty())
    throw Error(Status::InvalidInput, "node " + std::to_string(both.front()) +
                                          " is both a sphere and an FE node; a node id names one of them");
}

void World::check_run_length() const {
  const double end = time_control_.end_time;
  if (!(end > 0.0)) return;  // a host drives the steps
  const double dt = stable_dt_;
  const std::string step = time_control_.dtinit > 0.0 ? "DTINIT " : "the stable time step ";
  std::ostringstream os;
  os.precision(4);
  if (dt > end) {
    os << step << dt << " is longer than ENDTIM " << end
       << ": the run would end before its first step (check ENDTIM, DTINIT, and the moduli and densities "
          "that set the step)";
    throw Error(Status::InvalidInput, os.str());
  }
  const double steps = end / dt;
  const double cap = time_control_.end_cycle > 0 ? static_cast<double>(time_control_.end_cycle) : steps;
  if (std::min(steps, cap) > kMaxSteps) {
    os << "ENDTIM " << end << " at " << step << dt << " needs " << steps << " steps, more than " << kMaxSteps
       << ": check ENDTIM, DTINIT, and the moduli and densities that set the step";
    throw Error(Status::InvalidInput, os.str());
  }
}

OutputsDue World::outputs_due() const {
  OutputsDue due{glstat_clock_.due(time(), dt()), states_clock_.due(time(), dt()), {}, {}};
  for (const Clock& c : region_clocks_) due.regions.push_back(c.due(time(), dt()));
  for (const Clock& c : volume_clocks_) due.volumes.push_back(c.due(time(), dt()));
  return due;
}

OutputsDue World::all_outputs() const {
  return {true, true, std::vector<uint8_t>(regions_.size(), 1), std::vector<uint8_t>(volumes_.size(), 1)};
}

fem::EnclosedVolume World::enclosed_volume(size_t k) const {
  return fem_ ? fem::enclosed_volume(*fem_, volumes_[k].parts) : fem::EnclosedVolume{};
}

void World::outputs_written(const OutputsDue& written) {
  if (!written.any()) return;
  glstat_clock_.advance(time(), dt());
  states_clock_.advance(time(), dt());
  for (Clock& c : region_clocks_) c.advance(time(), dt());
  for (Clock& c : volume_clocks_) c.advance(time(), dt());
}

bool World::measure_due_next() const {
  if (regions_.empty()) return false;
  if (measure_any_step_) return true;
  const double t_next = time() + dt();
  if (t_next >= end_time() - 1e-9 * dt()) return true;
  if (time_control_.end_cycle > 0 && steps() + 1 >= time_control_.end_cycle) return true;
  for (const Clock& c : region_clocks_)
    if (c.due(t_next, dt())) return true;
  return false;
}

void World::surface_contacts(std::vector<PointContact>& out) const {
  out.clear();
  for (const coupling::DeSurfaceCoupling& c : couplings_)
    out.insert(out.end(), c.point_contacts().begin(), c.point_contacts().end());
}

Measurement World::measure(const MeasureRegion& region) const {
  std::vector<PointContact> surface;
  surface_contacts(surface);
  return demfem::measure(region, *sim_, surface);
}

Status World::measure(size_t k, Measurement& out) const {
  if (k >= regions_.size()) return Status::InvalidArgument;
  if (!sim_->contact_forces_current()) return Status::WrongPhase;
  out = measure(regions_[k]);
  return Status::Ok;
}

bool World::energy_due_next() const {
  const double t_next = time() + dt();
  return glstat_clock_.due(t_next, dt()) || t_next >= end_time() - 1e-9 * dt();
}

Status World::fail(Status s, const std::string& msg) {
  error_ = msg;
  return s;
}

Status World::step(bool energy) {
  if (before_step_) {  // the hook reads the forces of the last step first
    const Status s = before_step_(before_step_user_, *this, dt());
    if (s != Status::Ok) return s;
  }
  // A plain step's host forces are its own (an advance averages its sub-steps).
  reset_host_forces();
  return step_once(energy);
}

Status World::step_once(bool energy) {
  using Wall = std::chrono::steady_clock;  // (Clock is the output schedule's)
  auto seconds = [](Wall::time_point a, Wall::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const Wall::time_point t0 = Wall::now();
  if (!servos_.empty()) drive_servos();  // from the contact forces of now
  if (growing_)
    if (const Status s = grow(); s != Status::Ok) return s;
  // The energy guard looks at least every kEnergyCheckSteps steps (summing
  // the energies changes no force: the steps stay the same bits).
  energy = energy || (steps() + 1) % kEnergyCheckSteps == 0;
  const Wall::time_point t1 = Wall::now();
  // The contacts' forces are kept only for a step that a measurement or the
  // growth reads.
  const bool record = measure_due_next();
  const Status sd = sim_->step(energy, record);
  if (sd != Status::Ok) return fail(sd, sim_->last_error());
  const Wall::time_point t2 = Wall::now();
  phase_.dem += seconds(t1, t2);
  if (fem_) {
    const Status s = fem_->step();
    if (s != Status::Ok) return fail(s, fem_->last_error());
    for (coupling::DeSurfaceCoupling& c : couplings_) c.count_first_half_work(*fem_, dt());
    place_hosts();
  }
  const Wall::time_point t3 = Wall::now();
  phase_.fe += seconds(t2, t3);
  for (coupling::DeSurfaceCoupling& c : couplings_) {
    c.record_point_contacts(record || growing_);
    const Status s = c.add_forces(*sim_, *fem_);
    c.record_point_contacts(true);  // any other call (a host's) keeps them
    if (s != Status::Ok) return fail(s, c.last_error());
  }
  const Wall::time_point t4 = Wall::now();
  phase_.coupling += seconds(t3, t4);
  add_host_forces();
  if (growing_) {
    surface_contacts(growth_contacts_);  // the growth's work, its second half
    sim_->count_growth_work(growth_contacts_);
    check_expansion();
  }
  const Status se = energy ? check_energy() : Status::Ok;
  phase_.total += seconds(t0, Wall::now());
  return se;
}

Status World::advance(double h, int64_t& substeps) {
  substeps = 0;
  if (!(h > 0.0) || !std::isfinite(h)) return fail(Status::InvalidArgument, "the host step must be positive");
  // Equal sub-steps no longer than the stable one (the 1e-12 keeps a host
  // step that is a whole multiple from taking one more).
  const double n = std::max(1.0, std::ceil(h / stable_dt_ * (1.0 - 1e-12)));
  if (n > 1e12) return fail(Status::InvalidArgument, "the host step is over 1e12 stable steps");
  const int64_t count = static_cast<int64_t>(n);
  const double dt = h / n;
  sim_->set_time_step(dt);
  if (fem_) fem_->set_time_step(dt);
  begin_host_interval(h);
  Status s = Status::Ok;
  for (int64_t k = 0; k < count && s == Status::Ok; ++k) {
    s = step_once(false);
    if (s == Status::Ok) ++substeps;
  }
  // Plain steps go on with the stable step.
  sim_->set_time_step(stable_dt_);
  if (fem_) fem_->set_time_step(stable_dt_);
  return s;
}

Status World::particles_changed() {
  const Status s = sim_->refresh();
  if (s != Status::Ok) return fail(s, sim_->last_error());
  if (fem_) {
    // The FE forces of t stay; the coupling's are recomputed with the new spheres.
    const Status sf = fem_->compute_forces();
    if (sf != Status::Ok) return fail(sf, fem_->last_error());
  }
  for (coupling::DeSurfaceCoupling& c : couplings_) {
    const Status sc = c.add_forces(*sim_, *fem_);
    if (sc != Status::Ok) return fail(sc, c.last_error());
  }
  reset_host_forces();
  add_host_forces();
  // Positions written: the balance starts over from the state they make.
  const EnergyBalance b = energy_balance();
  initial_energy_ = b.total() - b.external;
  peak_given_ = std::max(peak_given_, std::abs(b.total()));
  return Status::Ok;
}

int64_t World::surface_contacts() const {
  int64_t n = 0;
  for (const coupling::DeSurfaceCoupling& c : couplings_) n += c.contacts();
  return n;
}

}  // namespace demfem::world
