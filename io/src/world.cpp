#include "demfem/io/world.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>

#include "demfem/io/output.hpp"

namespace demfem::io {

struct World::Output {
  std::unique_ptr<GlstatWriter> glstat;
  std::unique_ptr<StatesWriter> states;
  std::unique_ptr<RbforcWriter> rbforc;
  std::unique_ptr<RcforcWriter> rcforc;
};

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

namespace {

// The host surfaces become parts of the FE model: *MAT_NULL segments on
// nodes fixed in every dof (the host places them), numbered above every id
// the deck uses.
void add_host_parts(fem::Model& fm, const Particles& spheres, size_t sphere_part_count,
                    std::vector<HostSurfaceSpec>& hosts, std::vector<uint32_t>& first_node) {
  int64_t node_id = 0, material_id = 0, part_id = 0, element_id = 0;
  for (int64_t id : fm.node_id) node_id = std::max(node_id, id);
  for (int64_t id : spheres.id) node_id = std::max(node_id, id);
  for (const fem::Material& m : fm.materials) material_id = std::max(material_id, m.id);
  for (const fem::Part& p : fm.parts) part_id = std::max(part_id, p.id);
  for (const fem::ElementBlock& b : fm.blocks)
    for (int64_t id : b.id) element_id = std::max(element_id, id);
  for (size_t s = 0; s < hosts.size(); ++s) {
    HostSurfaceSpec& h = hosts[s];
    fem::Material m;
    m.id = ++material_id;
    m.kind = fem::MaterialKind::Null;
    m.youngs = h.youngs;
    m.poisson = h.poisson;
    fem::Part part;
    part.id = ++part_id;
    part.title = "host surface " + std::to_string(s + 1);
    part.material = fm.add_material(m);
    part.formulation = fem::Formulation::Membrane;
    const int32_t pi = fm.add_part(part);
    first_node.push_back(static_cast<uint32_t>(fm.nodes()));
    const int32_t base = static_cast<int32_t>(fm.nodes());
    for (const Vec3& x : h.x0) {
      const int32_t i = fm.add_node(++node_id, x);
      fm.constraints.push_back({i, 63u});
    }
    for (const std::array<int32_t, 4>& seg : h.segments)
      fm.add_shell(++element_id, pi, {base + seg[0], base + seg[1], base + seg[2], base + seg[3]},
                   h.thickness);
    h.coupling.surface_parts = {pi};
    h.coupling.spheres = sphere_ids(spheres, h.sphere_part);
    h.coupling.sphere_parts = sphere_parts(sphere_part_count, h.sphere_part);  // injected spheres too
  }
}

}  // namespace

World::World(Deck deck, std::vector<HostSurfaceSpec> hosts, std::vector<CouplingSpec> coupling_specs,
             coupling::BroadPhaseKind broad_phase) {
  const double dtinit = deck.model.time.dtinit;
  end_time_ = deck.model.time.end_time;
  // Spheres to come (from a source) limit the step as those there do.
  const bool spheres = deck.particles.size() > 0 || !deck.model.injections.empty();
  for (CouplingSpec& c : coupling_specs) {
    c.coupling.spheres = sphere_ids(deck.particles, c.sphere_part);
    c.coupling.sphere_parts = sphere_parts(deck.model.parts.size(), c.sphere_part);
    deck.couplings.push_back(std::move(c.coupling));
  }
  std::vector<uint32_t> first_node;
  add_host_parts(deck.fem, deck.particles, deck.model.parts.size(), hosts, first_node);
  const size_t deck_couplings = deck.couplings.size();
  for (HostSurfaceSpec& h : hosts) deck.couplings.push_back(std::move(h.coupling));

  sim_.emplace(std::move(deck.model), std::move(deck.particles));
  if (deck.fem.nodes() > 0) {
    fem_.emplace(std::move(deck.fem));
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
    for (coupling::CouplingDefinition& def : deck.couplings)
      couplings_.emplace_back(std::move(def), *sim_, *fem_, broad_phase);
    // The contacts with light surface nodes may need a smaller step still.
    if (dtinit <= 0.0) {
      for (const coupling::DeSurfaceCoupling& c : couplings_) dt = std::min(dt, c.stable_time_step(*sim_));
      sim_->set_time_step(dt);
      fem_->set_time_step(dt);
    }
  } else if (!deck.couplings.empty()) {
    throw Error(Status::InvalidInput, "*DEFINE_DE_TO_SURFACE_COUPLING: the deck has no FE surface");
  }
  stable_dt_ = sim_->dt();
  for (size_t s = 0; s < hosts.size(); ++s) {
    Host h;
    h.first = first_node[s];
    h.nodes = static_cast<uint32_t>(hosts[s].x0.size());
    h.coupling = deck_couplings + s;
    h.x0 = h.x1 = hosts[s].x0;
    h.v0.assign(h.nodes, Vec3{});
    h.v1 = h.v0;
    h.f_sum.assign(h.nodes, Vec3{});
    h.m_sum.assign(h.nodes, Vec3{});
    hosts_.push_back(std::move(h));
  }
  // The coupling forces of t = 0, so that the first kick feels them.
  for (coupling::DeSurfaceCoupling& c : couplings_)
    if (c.add_forces(*sim_, *fem_) != Status::Ok) throw Error(Status::InvalidInput, c.last_error());
  add_host_forces();
}

World::~World() = default;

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
  const Status sd = sim_->step(energy);
  if (sd != Status::Ok) return fail(sd, sim_->last_error());
  if (fem_) {
    const Status s = fem_->step();
    if (s != Status::Ok) return fail(s, fem_->last_error());
    place_hosts();
  }
  for (coupling::DeSurfaceCoupling& c : couplings_) {
    const Status s = c.add_forces(*sim_, *fem_);
    if (s != Status::Ok) return fail(s, c.last_error());
  }
  add_host_forces();
  return Status::Ok;
}

void World::place_hosts() {
  const double t = fem_->time();
  for (Host& h : hosts_) {
    const double span = h.t1 - h.t0;
    const double a = span > 0.0 ? std::clamp((t - h.t0) / span, 0.0, 1.0) : 1.0;
    double moved2 = 0.0;
    for (uint32_t k = 0; k < h.nodes; ++k) {
      const size_t i = h.first + k;
      const Vec3 x = h.x0[k] + a * (h.x1[k] - h.x0[k]);
      // Without given velocities: the secant while the interval lasts, at rest after.
      const Vec3 v = !h.secant                               ? h.v0[k] + a * (h.v1[k] - h.v0[k])
                     : span > 0.0 && t <= h.t1 + 1e-9 * span ? (1.0 / span) * (h.x1[k] - h.x0[k])
                                                             : Vec3{};
      moved2 = std::max(moved2, norm2(x - fem_->positions()[i]));
      fem_->drive_node(i, x, v);
    }
    // The step drifted the nodes by dt v before they were placed: the
    // search bound counted that, and adds the placement's own jump.
    couplings_[h.coupling].note_surface_motion(std::sqrt(moved2));
  }
}

void World::add_host_forces() {
  if (!fem_) return;
  fem::Structure& fe = *fem_;
  for (Host& h : hosts_) {
    for (uint32_t k = 0; k < h.nodes; ++k) {
      h.f_sum[k] += fe.external_force()[h.first + k];
      h.m_sum[k] += fe.external_moment()[h.first + k];
    }
    ++h.f_count;
  }
}

void World::host_state(size_t s, double* x, double* v) const {
  const Host& h = hosts_[s];
  for (uint32_t k = 0; k < h.nodes; ++k)
    for (int c = 0; c < 3; ++c) {
      x[3 * k + c] = fem_->positions()[h.first + k][c];
      v[3 * k + c] = fem_->velocities()[h.first + k][c];
    }
}

Status World::set_host_target(size_t s, const double* x, const double* v) {
  Host& h = hosts_[s];
  for (uint32_t k = 0; k < h.nodes; ++k) {
    const Vec3 xk{x[3 * k], x[3 * k + 1], x[3 * k + 2]};
    const Vec3 vk = v ? Vec3{v[3 * k], v[3 * k + 1], v[3 * k + 2]} : Vec3{};
    if (!finite(xk) || !finite(vk))
      return fail(Status::InvalidArgument, "host surface " + std::to_string(s + 1) + ", node " +
                                               std::to_string(k) +
                                               ": the position or velocity is not finite");
  }
  for (uint32_t k = 0; k < h.nodes; ++k) {
    h.x1[k] = {x[3 * k], x[3 * k + 1], x[3 * k + 2]};
    h.v1[k] = v ? Vec3{v[3 * k], v[3 * k + 1], v[3 * k + 2]} : Vec3{};
  }
  h.secant = v == nullptr;
  return Status::Ok;
}

void World::begin_host_interval(double h_len) {
  const double t = time();
  for (Host& h : hosts_) {
    for (uint32_t k = 0; k < h.nodes; ++k) {
      h.x0[k] = fem_->positions()[h.first + k];
      h.v0[k] = fem_->velocities()[h.first + k];
    }
    h.t0 = t;
    h.t1 = t + h_len;
  }
  reset_host_forces();
}

void World::reset_host_forces() {
  for (Host& h : hosts_) {
    std::fill(h.f_sum.begin(), h.f_sum.end(), Vec3{});
    std::fill(h.m_sum.begin(), h.m_sum.end(), Vec3{});
    h.f_count = 0;
  }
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

void World::host_forces(size_t s, double* f, double* m) const {
  const Host& h = hosts_[s];
  const double scale = h.f_count > 0 ? 1.0 / static_cast<double>(h.f_count) : 0.0;
  for (uint32_t k = 0; k < h.nodes; ++k)
    for (int c = 0; c < 3; ++c) {
      f[3 * k + c] = scale * h.f_sum[k][c];
      if (m) m[3 * k + c] = scale * h.m_sum[k][c];
    }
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
  return Status::Ok;
}

int64_t World::surface_contacts() const {
  int64_t n = 0;
  for (const coupling::DeSurfaceCoupling& c : couplings_) n += c.contacts();
  return n;
}

void World::open_output(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(Status::IoError, dir + ": cannot create the output directory: " + ec.message());
  auto out = std::make_unique<Output>();
  out->glstat = std::make_unique<GlstatWriter>(dir + "/glstat.csv");
  out->states = std::make_unique<StatesWriter>(dir);
  if (fem_ && !fem_->rigid_bodies().empty())
    out->rbforc = std::make_unique<RbforcWriter>(dir + "/rbforc.csv");
  if (!couplings_.empty()) out->rcforc = std::make_unique<RcforcWriter>(dir + "/rcforc.csv");
  output_ = std::move(out);
}

void World::write_output(bool glstat, bool state) {
  if (!output_) throw Error(Status::InvalidInput, "no output is open");
  const fem::Structure* fe = fem();
  if (glstat) output_->glstat->write(*sim_, fe);
  if (glstat && output_->rbforc) output_->rbforc->write(*fem_);
  if (glstat && output_->rcforc) output_->rcforc->write(sim_->time(), couplings_);
  if (state) output_->states->write(*sim_, fe);
}

void World::close_output() {
  if (!output_) return;
  std::unique_ptr<Output> out = std::move(output_);
  out->states->close();
}

}  // namespace demfem::io
