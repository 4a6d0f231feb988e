// The building phase: worlds, decks, and the model entities added by calls
// (they fill the same io::Deck a keyword deck is read into).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "handle.hpp"

namespace demfem::capi {
namespace {

std::atomic<uint32_t> next_serial{0};

uint16_t new_serial() {
  // 0 never appears, so an id of 0 or of a never-created world is always stale.
  uint16_t s = 0;
  while (s == 0) s = static_cast<uint16_t>(next_serial.fetch_add(1) + 1);
  return s;
}

template <class Items>
int64_t next_id(const Items& items) {
  int64_t id = 0;
  for (const auto& it : items) id = std::max(id, it.id);
  return id + 1;
}

template <class Items>
void need_unique_id(const Items& items, int64_t id, const char* what) {
  if (id < 0)
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " id " + std::to_string(id) + " is negative");
  for (const auto& it : items)
    if (it.id == id)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " id " + std::to_string(id) + " is taken");
}

Vec3 vec(const double* a, size_t k) { return {a[3 * k], a[3 * k + 1], a[3 * k + 2]}; }

void need_finite_vec(const double* a, int64_t count, const char* what) {
  for (int64_t k = 0; k < 3 * count; ++k)
    if (!std::isfinite(a[k]))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + "[" + std::to_string(k) + "] is not finite");
}

bool deck_empty(const Handle* w) {
  const io::Deck& d = w->deck;
  return !w->deck_loaded && d.model.materials.empty() && d.model.parts.empty() && d.particles.size() == 0 &&
         d.fem.nodes() == 0 && d.fem.parts.empty() && d.model.curves.empty() && d.model.walls.empty() &&
         w->hosts.empty() && w->couplings.empty();
}

void load(Handle* w, io::Deck deck) {
  w->deck = std::move(deck);
  w->deck_loaded = true;
}

void need_empty(const Handle* w) {
  need_building(w);
  if (!deck_empty(w))
    fail(DEMFEM_STATUS_WRONG_PHASE,
         "a deck is loaded into an empty world, before anything is added by calls");
}

int32_t curve_index(const Handle* w, demfem_id id, const char* what) {
  if (id == 0) return -1;
  return static_cast<int32_t>(index_of(w, id, Kind::Curve, w->deck.model.curves.size(), what));
}

int32_t sphere_part_index(const Handle* w, demfem_id id) {
  if (id == 0) return -1;
  return static_cast<int32_t>(index_of(w, id, Kind::Part, w->deck.model.parts.size(), "def->spheres"));
}

void need_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " must be positive");
}

void need_poisson(double v, const char* what) {
  if (!(v > -1.0 && v < 0.5))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " must lie in (-1, 0.5)");
}

// RO, E and PR of an elastic material.
void need_elastic(double density, double youngs, double poisson) {
  need_positive(density, "def->density");
  need_positive(youngs, "def->youngs");
  need_poisson(poisson, "def->poisson");
}

void need_fraction(double v, const char* what) {
  if (!(v >= 0.0 && v <= 1.0))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " must lie in [0, 1]");
}

void need_nonnegative(double v, const char* what) {
  if (!(v >= 0.0) || !std::isfinite(v))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " must be finite and not negative");
}

// The fields a coupling and a host surface share.
void fill_coupling(const Handle* w, coupling::CouplingDefinition& c, double frics, double fricd, double damp,
                   double sfp, double sft, int32_t bsort, const demfem_id belt[3]) {
  need_nonnegative(frics, "def->frics");
  need_nonnegative(fricd, "def->fricd");
  need_fraction(damp, "def->damp");
  need_positive(sfp, "def->sfp");
  need_nonnegative(sft, "def->sft");
  if (bsort < 1) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->bsort must be at least 1");
  c.frics = frics;
  c.fricd = fricd;
  c.damp = damp;
  c.sfp = sfp;
  c.sft = sft;
  c.bsort = bsort;
  c.lcvx = curve_index(w, belt[0], "def->belt_velocity[0]");
  c.lcvy = curve_index(w, belt[1], "def->belt_velocity[1]");
  c.lcvz = curve_index(w, belt[2], "def->belt_velocity[2]");
}

const demfem_world_def kWorldDefault{sizeof(demfem_world_def), DEMFEM_BROAD_PHASE_TREE, 0};
const demfem_material_def kMaterialDefault{sizeof(demfem_material_def), 0, 0.0, 0.0, 0.3};
const demfem_part_def kPartDefault{sizeof(demfem_part_def), 0, 0};

demfem_contact_def contact_default() {
  const DeControl d;
  return {sizeof(demfem_contact_def),
          DEMFEM_NORMAL_LINEAR,
          0,
          d.ndamp,
          d.tdamp,
          d.fric,
          d.fricr,
          d.frict,
          d.normk,
          d.sheark,
          d.cor,
          d.cap,
          0,
          d.gamma,
          d.capvol,
          d.capang};
}

const demfem_domain_def kDomainDefault{sizeof(demfem_domain_def), {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0};

demfem_injection_def injection_default() {
  const Injection in;
  demfem_injection_def d{};
  d.size = sizeof(demfem_injection_def);
  d.t_begin = in.t_begin;
  d.t_end = in.t_end;
  d.radii = DEMFEM_RADII_UNIFORM;
  d.seed = static_cast<int64_t>(in.seed);
  return d;
}

const demfem_active_region_def kRegionDefault{sizeof(demfem_active_region_def), {0, 0, 0}, {0, 0, 0}};

demfem_bond_def bond_default() {
  const BondDefinition b;
  return {sizeof(demfem_bond_def), 0, b.pbn, b.pbs, b.pbn_s, b.pbs_s, b.sfa, b.alpha, b.bendsf, b.maxgap};
}

demfem_fe_motion_def motion_default() {
  const fem::PrescribedMotion m;
  return {sizeof(demfem_fe_motion_def), 0, 0, m.dof, m.vad, 0, m.scale, m.birth, m.death};
}

demfem_control_def control_default() {
  const TimeControl t;
  const OutputControl o;
  return {
      sizeof(demfem_control_def), t.end_time, t.dtinit, t.tssfac, o.glstat_dt, o.d3plot_dt, {0.0, 0.0, 0.0}};
}

const demfem_wall_def kWallDefault{sizeof(demfem_wall_def), {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0.0};

demfem_fe_part_def fe_part_default() {
  const fem::HourglassControl hg;
  demfem_fe_part_def d{};
  d.size = sizeof(demfem_fe_part_def);
  d.material = DEMFEM_FE_ELASTIC;
  d.formulation = DEMFEM_SHELL_BELYTSCHKO_TSAY;
  d.poisson = 0.3;
  d.nip = 2;
  d.ihq = hg.ihq;
  d.qm = hg.qm;
  return d;
}

demfem_rigid_shape_def shape_default() {
  demfem_rigid_shape_def d{};
  d.size = sizeof(demfem_rigid_shape_def);
  d.kind = DEMFEM_SHAPE_BOX;
  d.axis_z[2] = 1.0;
  d.axis_x[0] = 1.0;
  return d;
}

demfem_coupling_def coupling_default() {
  const coupling::CouplingDefinition c;
  return {sizeof(demfem_coupling_def),
          0,
          0,
          c.frics,
          c.fricd,
          c.damp,
          c.sfp,
          c.sft,
          c.birth,
          c.death,
          {0, 0, 0},
          c.bsort,
          0};
}

demfem_host_surface_def host_default() {
  const io::HostSurfaceSpec h;
  const coupling::CouplingDefinition c;
  demfem_host_surface_def d{};
  d.size = sizeof(demfem_host_surface_def);
  d.nodes_per_element = 4;
  d.bsort = c.bsort;
  d.thickness = h.thickness;
  d.youngs = h.youngs;
  d.poisson = h.poisson;
  d.frics = c.frics;
  d.fricd = c.fricd;
  d.damp = c.damp;
  d.sfp = c.sfp;
  d.sft = c.sft;
  return d;
}

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_world_def_init(demfem_world_def* def, int64_t size) {
  return init_def(def, size, kWorldDefault, "demfem_world_def_init");
}

demfem_status demfem_world_create(const demfem_world_def* def, demfem_world** world) {
  return guard(nullptr, "demfem_world_create", [&] {
    need(world, "world");
    *world = nullptr;
    const demfem_world_def d = def ? read_def(def, kWorldDefault, "def") : kWorldDefault;
    if (d.surface_broad_phase != DEMFEM_BROAD_PHASE_TREE && d.surface_broad_phase != DEMFEM_BROAD_PHASE_GRID)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT,
           "def->surface_broad_phase must be DEMFEM_BROAD_PHASE_TREE or _GRID");
    auto w = std::make_unique<Handle>();
    w->serial = new_serial();
    w->broad_phase = d.surface_broad_phase == DEMFEM_BROAD_PHASE_GRID ? coupling::BroadPhaseKind::Grid
                                                                      : coupling::BroadPhaseKind::FclTree;
    *world = c_handle(w.release());
  });
}

demfem_status demfem_world_destroy(demfem_world* c_world) {
  auto* world = handle(c_world);
  return guard(nullptr, "demfem_world_destroy", [&] {
    if (!world) return;
    if (world->locked) fail(DEMFEM_STATUS_LOCKED, "a world cannot be destroyed from its own host callback");
    // Closing writes the XDMF index; an error there must not leak the world.
    std::unique_ptr<Handle> owned(world);
    if (owned->world) owned->world->close_output();
  });
}

demfem_status demfem_world_load_deck(demfem_world* c_world, const char* path) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_load_deck", [&] {
    need_empty(world);
    need(path, "path");
    load(world, io::read_deck(path));
  });
}

demfem_status demfem_world_load_deck_text(demfem_world* c_world, const char* text, const char* name) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_load_deck_text", [&] {
    need_empty(world);
    need(text, "text");
    load(world, io::parse_deck(text, name ? name : "deck text"));
  });
}

demfem_status demfem_material_def_init(demfem_material_def* def, int64_t size) {
  return init_def(def, size, kMaterialDefault, "demfem_material_def_init");
}

demfem_status demfem_material_add(demfem_world* c_world, const demfem_material_def* def,
                                  demfem_id* material) {
  auto* world = handle(c_world);
  return guard(world, "demfem_material_add", [&] {
    need_building(world);
    need(material, "material");
    const demfem_material_def d = read_def(def, kMaterialDefault, "def");
    std::vector<Material>& ms = world->deck.model.materials;
    if (d.id != 0) need_unique_id(ms, d.id, "material");
    need_elastic(d.density, d.youngs, d.poisson);
    Material m;
    m.id = d.id != 0 ? d.id : next_id(ms);
    m.density = d.density;
    m.youngs = d.youngs;
    m.poisson = d.poisson;
    ms.push_back(m);
    *material = make_id(world, Kind::Material, ms.size() - 1);
  });
}

demfem_status demfem_part_def_init(demfem_part_def* def, int64_t size) {
  return init_def(def, size, kPartDefault, "demfem_part_def_init");
}

demfem_status demfem_part_add(demfem_world* c_world, const demfem_part_def* def, demfem_id* part) {
  auto* world = handle(c_world);
  return guard(world, "demfem_part_add", [&] {
    need_building(world);
    need(part, "part");
    const demfem_part_def d = read_def(def, kPartDefault, "def");
    std::vector<Part>& ps = world->deck.model.parts;
    if (d.id != 0) need_unique_id(ps, d.id, "part");
    Part p;
    p.id = d.id != 0 ? d.id : next_id(ps);
    p.material = static_cast<int>(
        index_of(world, d.material, Kind::Material, world->deck.model.materials.size(), "def->material"));
    ps.push_back(p);
    *part = make_id(world, Kind::Part, ps.size() - 1);
  });
}

demfem_status demfem_part_find(const demfem_world* c_world, int64_t part_id, demfem_id* part) {
  auto* world = handle(c_world);
  return guard(world, "demfem_part_find", [&] {
    need_world(world);
    need(part, "part");
    *part = 0;
    const std::vector<Part>& ps = world->world ? world->world->dem().model().parts : world->deck.model.parts;
    for (size_t k = 0; k < ps.size(); ++k)
      if (ps[k].id == part_id) {
        *part = make_id(world, Kind::Part, k);
        return;
      }
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, "there is no sphere part with id " + std::to_string(part_id));
  });
}

demfem_status demfem_particles_add(demfem_world* c_world, demfem_id part, int64_t count,
                                   const double* positions, const double* radii, const double* velocities,
                                   const int64_t* node_ids) {
  auto* world = handle(c_world);
  return guard(world, "demfem_particles_add", [&] {
    need_building(world);
    need_count(count, "count");
    if (count == 0) return;
    need(positions, "positions");
    need(radii, "radii");
    const size_t pi = index_of(world, part, Kind::Part, world->deck.model.parts.size(), "part");
    need_finite_vec(positions, count, "positions");
    if (velocities) need_finite_vec(velocities, count, "velocities");
    for (int64_t k = 0; k < count; ++k)
      if (!(radii[k] > 0.0) || !std::isfinite(radii[k]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "radii[" + std::to_string(k) + "] = " + std::to_string(radii[k]) + " must be positive");
    Particles& p = world->deck.particles;
    int64_t next = 0;
    for (int64_t id : p.id) next = std::max(next, id);
    if (node_ids) {
      std::vector<int64_t> taken = p.id;
      taken.insert(taken.end(), node_ids, node_ids + count);
      std::sort(taken.begin(), taken.end());
      const auto dup = std::adjacent_find(taken.begin(), taken.end());
      if (dup != taken.end())
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "node id " + std::to_string(*dup) + " is taken");
      for (int64_t k = 0; k < count; ++k)
        if (node_ids[k] <= 0)
          fail(DEMFEM_STATUS_INVALID_ARGUMENT, "node_ids[" + std::to_string(k) + "] must be positive");
    }
    const Model& model = world->deck.model;
    const double rho = model.materials[static_cast<size_t>(model.parts[pi].material)].density;
    p.reserve(p.size() + static_cast<size_t>(count));
    for (int64_t k = 0; k < count; ++k) {
      const size_t i = static_cast<size_t>(k);
      const double r = radii[k];
      const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * rho;
      p.add(node_ids ? node_ids[k] : ++next, static_cast<int32_t>(pi), r, m, 0.0, vec(positions, i),
            velocities ? vec(velocities, i) : Vec3{});
    }
  });
}

demfem_status demfem_contact_def_init(demfem_contact_def* def, int64_t size) {
  return init_def(def, size, contact_default(), "demfem_contact_def_init");
}

demfem_status demfem_contact_set(demfem_world* c_world, const demfem_contact_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_contact_set", [&] {
    need_building(world);
    const demfem_contact_def d = read_def(def, contact_default(), "def");
    if (d.normal_law != DEMFEM_NORMAL_LINEAR && d.normal_law != DEMFEM_NORMAL_HERTZ)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT,
           "def->normal_law must be DEMFEM_NORMAL_LINEAR or DEMFEM_NORMAL_HERTZ");
    need_fraction(d.ndamp, "def->ndamp");
    need_fraction(d.tdamp, "def->tdamp");
    need_nonnegative(d.fric, "def->fric");
    need_nonnegative(d.fricr, "def->fricr");
    need_nonnegative(d.frict, "def->frict");
    if (d.normk == 0.0 || !std::isfinite(d.normk))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->normk must not be 0");
    need_nonnegative(d.sheark, "def->sheark");
    if (!(d.cor > 0.0 && d.cor <= 1.0)) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->cor must lie in (0, 1]");
    DeControl& c = world->deck.model.de;
    c.law = d.normal_law == DEMFEM_NORMAL_HERTZ ? NormalLaw::Hertz : NormalLaw::Linear;
    c.ndamp = d.ndamp;
    c.tdamp = d.tdamp;
    c.fric = d.fric;
    c.fricr = d.fricr;
    c.frict = d.frict;
    c.normk = d.normk;
    c.sheark = d.sheark;
    c.cor = d.cor;
    if (d.capillary != 0 && d.capillary != 1)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->capillary must be 0 or 1");
    if (d.capillary == 1) {
      need_positive(d.gamma, "def->gamma");
      need_positive(d.capvol, "def->capvol");
      if (!(d.capang >= 0.0 && d.capang < 90.0))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->capang must lie in [0, 90) degrees");
    }
    c.cap = d.capillary;
    c.gamma = d.gamma;
    c.capvol = d.capvol;
    c.capang = d.capang;
  });
}

demfem_status demfem_control_def_init(demfem_control_def* def, int64_t size) {
  return init_def(def, size, control_default(), "demfem_control_def_init");
}

demfem_status demfem_control_set(demfem_world* c_world, const demfem_control_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_control_set", [&] {
    need_building(world);
    const demfem_control_def d = read_def(def, control_default(), "def");
    need_nonnegative(d.end_time, "def->end_time");
    need_nonnegative(d.dtinit, "def->dtinit");
    if (!(d.tssfac > 0.0 && d.tssfac <= 1.0))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->tssfac must lie in (0, 1]");
    need_nonnegative(d.glstat_dt, "def->glstat_dt");
    need_nonnegative(d.d3plot_dt, "def->d3plot_dt");
    for (int k = 0; k < 3; ++k) need_finite(d.gravity[k], "def->gravity[" + std::to_string(k) + "]");
    Model& m = world->deck.model;
    m.time.end_time = d.end_time;
    m.time.dtinit = d.dtinit;
    m.time.tssfac = d.tssfac;
    world->deck.fem.tssfac = d.tssfac;
    m.output.glstat_dt = d.glstat_dt;
    m.output.d3plot_dt = d.d3plot_dt;
    // The gravity replaces the constant body loads (LS-DYNA's sign:
    // the acceleration is -SF along the axis).
    std::erase_if(m.body_loads, [](const BodyLoad& b) { return b.curve < 0; });
    std::erase_if(world->deck.fem.body_loads, [](const fem::BodyAcceleration& b) { return b.curve < 0; });
    for (int k = 0; k < 3; ++k)
      if (d.gravity[k] != 0.0) {
        m.body_loads.push_back({k, -1, -d.gravity[k]});
        world->deck.fem.body_loads.push_back({k, -1, -d.gravity[k]});
      }
  });
}

demfem_status demfem_body_load_add(demfem_world* c_world, int32_t axis, demfem_id curve, double scale) {
  auto* world = handle(c_world);
  return guard(world, "demfem_body_load_add", [&] {
    need_building(world);
    if (axis < 0 || axis > 2) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "axis must be 0, 1 or 2");
    need_finite(scale, "scale");
    const int32_t c = curve_index(world, curve, "curve");
    // LS-DYNA's sign: the body load's acceleration is -SF * curve.
    world->deck.model.body_loads.push_back({axis, c, -scale});
    world->deck.fem.body_loads.push_back({axis, c, -scale});
  });
}

demfem_status demfem_domain_def_init(demfem_domain_def* def, int64_t size) {
  return init_def(def, size, kDomainDefault, "demfem_domain_def_init");
}

demfem_status demfem_domain_set(demfem_world* c_world, const demfem_domain_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_domain_set", [&] {
    need_building(world);
    const demfem_domain_def d = read_def(def, kDomainDefault, "def");
    need_finite_vec(d.lo, 1, "def->lo");
    need_finite_vec(d.hi, 1, "def->hi");
    Domain& dom = world->deck.model.domain;
    for (int k = 0; k < 3; ++k) {
      if (!(d.hi[k] > d.lo[k]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "def->hi[" + std::to_string(k) + "] must lie above def->lo[" + std::to_string(k) + "]");
      if (d.periodic[k] != 0 && d.periodic[k] != 1)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->periodic[" + std::to_string(k) + "] must be 0 or 1");
    }
    dom.bounded = true;
    dom.lo = vec(d.lo, 0);
    dom.hi = vec(d.hi, 0);
    for (int k = 0; k < 3; ++k) dom.periodic[static_cast<size_t>(k)] = d.periodic[k] == 1;
  });
}

demfem_status demfem_injection_def_init(demfem_injection_def* def, int64_t size) {
  return init_def(def, size, injection_default(), "demfem_injection_def_init");
}

demfem_status demfem_injection_add(demfem_world* c_world, const demfem_injection_def* def,
                                   demfem_id* injection) {
  auto* world = handle(c_world);
  return guard(world, "demfem_injection_add", [&] {
    need_building(world);
    need(injection, "injection");
    const demfem_injection_def d = read_def(def, injection_default(), "def");
    Injection in;
    in.part = static_cast<int32_t>(
        index_of(world, d.part, Kind::Part, world->deck.model.parts.size(), "def->part"));
    need_finite_vec(d.centre, 1, "def->centre");
    need_finite_vec(d.velocity, 1, "def->velocity");
    need_positive(d.mass_rate, "def->mass_rate");
    need_positive(d.r_min, "def->r_min");
    if (!(d.r_max >= d.r_min) || !std::isfinite(d.r_max))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->r_max must not be below def->r_min");
    if (!(d.length_x >= 2.0 * d.r_max) || !(d.length_y >= 2.0 * d.r_max) || !std::isfinite(d.length_x) ||
        !std::isfinite(d.length_y))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->length_x and def->length_y must hold a sphere of r_max");
    need_finite(d.t_begin, "def->t_begin");
    if (!(d.t_end >= d.t_begin))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->t_end must not precede def->t_begin");
    if (d.radii != DEMFEM_RADII_UNIFORM && d.radii != DEMFEM_RADII_GAUSSIAN)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->radii must be a DEMFEM_RADII_*");
    if (d.seed < 0) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->seed must not be negative");
    in.centre = vec(d.centre, 0);
    in.length_x = d.length_x;
    in.length_y = d.length_y;
    in.mass_rate = d.mass_rate;
    in.r_min = d.r_min;
    in.r_max = d.r_max;
    in.velocity = vec(d.velocity, 0);
    in.t_begin = d.t_begin;
    in.t_end = d.t_end;
    in.radii = d.radii == DEMFEM_RADII_GAUSSIAN ? Injection::Radii::Gaussian : Injection::Radii::Uniform;
    in.seed = static_cast<uint64_t>(d.seed);
    world->deck.model.injections.push_back(in);
    *injection = make_id(world, Kind::Injection, world->deck.model.injections.size() - 1);
  });
}

demfem_status demfem_active_region_def_init(demfem_active_region_def* def, int64_t size) {
  return init_def(def, size, kRegionDefault, "demfem_active_region_def_init");
}

demfem_status demfem_active_region_set(demfem_world* c_world, const demfem_active_region_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_active_region_set", [&] {
    need_building(world);
    const demfem_active_region_def d = read_def(def, kRegionDefault, "def");
    need_finite_vec(d.lo, 1, "def->lo");
    need_finite_vec(d.hi, 1, "def->hi");
    for (int k = 0; k < 3; ++k)
      if (!(d.hi[k] > d.lo[k]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "def->hi[" + std::to_string(k) + "] must lie above def->lo[" + std::to_string(k) + "]");
    world->deck.model.active_region = {true, vec(d.lo, 0), vec(d.hi, 0)};
  });
}

demfem_status demfem_bond_def_init(demfem_bond_def* def, int64_t size) {
  return init_def(def, size, bond_default(), "demfem_bond_def_init");
}

demfem_status demfem_bond_add(demfem_world* c_world, const demfem_bond_def* def, demfem_id* bond) {
  auto* world = handle(c_world);
  return guard(world, "demfem_bond_add", [&] {
    need_building(world);
    need(bond, "bond");
    const demfem_bond_def d = read_def(def, bond_default(), "def");
    BondDefinition b;
    b.parts = io::sphere_parts(world->deck.model.parts.size(), sphere_part_index(world, d.spheres));
    need_positive(d.pbn, "def->pbn");
    need_positive(d.pbs, "def->pbs");
    need_nonnegative(d.pbn_s, "def->pbn_s");
    need_nonnegative(d.pbs_s, "def->pbs_s");
    need_positive(d.sfa, "def->sfa");
    need_fraction(d.alpha, "def->alpha");
    need_nonnegative(d.bendsf, "def->bendsf");
    need_finite(d.maxgap, "def->maxgap");
    b.pbn = d.pbn;
    b.pbs = d.pbs;
    b.pbn_s = d.pbn_s;
    b.pbs_s = d.pbs_s;
    b.sfa = d.sfa;
    b.alpha = d.alpha;
    b.bendsf = d.bendsf;
    b.maxgap = d.maxgap;
    world->deck.model.bonds.push_back(b);
    *bond = make_id(world, Kind::Bond, world->deck.model.bonds.size() - 1);
  });
}

demfem_status demfem_wall_def_init(demfem_wall_def* def, int64_t size) {
  return init_def(def, size, kWallDefault, "demfem_wall_def_init");
}

demfem_status demfem_wall_add(demfem_world* c_world, const demfem_wall_def* def, demfem_id* wall) {
  auto* world = handle(c_world);
  return guard(world, "demfem_wall_add", [&] {
    need_building(world);
    need(wall, "wall");
    const demfem_wall_def d = read_def(def, kWallDefault, "def");
    need_finite_vec(d.point, 1, "def->point");
    need_finite_vec(d.normal, 1, "def->normal");
    const Vec3 n = vec(d.normal, 0);
    if (!(norm(n) > 0.0)) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->normal is zero");
    need_nonnegative(d.fric, "def->fric");
    PlanarWall pw;
    pw.point = vec(d.point, 0);
    pw.normal = (1.0 / norm(n)) * n;
    pw.fric = d.fric;
    world->deck.model.walls.push_back(pw);
    *wall = make_id(world, Kind::Wall, world->deck.model.walls.size() - 1);
  });
}

demfem_status demfem_curve_add(demfem_world* c_world, int64_t count, const double* abscissa,
                               const double* ordinate, demfem_id* curve) {
  auto* world = handle(c_world);
  return guard(world, "demfem_curve_add", [&] {
    need_building(world);
    need(curve, "curve");
    if (count < 1) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "count must be at least 1");
    need(abscissa, "abscissa");
    need(ordinate, "ordinate");
    Curve c;
    c.id = next_id(world->deck.model.curves);
    for (int64_t k = 0; k < count; ++k) {
      need_finite(abscissa[k], "abscissa[" + std::to_string(k) + "]");
      need_finite(ordinate[k], "ordinate[" + std::to_string(k) + "]");
      if (k > 0 && !(abscissa[k] > abscissa[k - 1]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "abscissa[" + std::to_string(k) + "] is not above the one before");
      c.abscissa.push_back(abscissa[k]);
      c.ordinate.push_back(ordinate[k]);
    }
    // The DEM and the FE model index the same curves.
    world->deck.model.curves.push_back(c);
    world->deck.fem.curves.push_back(c);
    *curve = make_id(world, Kind::Curve, world->deck.model.curves.size() - 1);
  });
}

demfem_status demfem_fe_part_def_init(demfem_fe_part_def* def, int64_t size) {
  return init_def(def, size, fe_part_default(), "demfem_fe_part_def_init");
}

demfem_status demfem_fe_part_add(demfem_world* c_world, const demfem_fe_part_def* def, demfem_id* part) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_part_add", [&] {
    need_building(world);
    need(part, "part");
    const demfem_fe_part_def d = read_def(def, fe_part_default(), "def");
    fem::Model& fm = world->deck.fem;
    if (d.id != 0) need_unique_id(fm.parts, d.id, "FE part");
    if (d.material != DEMFEM_FE_ELASTIC && d.material != DEMFEM_FE_RIGID &&
        d.material != DEMFEM_FE_VISCOELASTIC)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT,
           "def->material must be DEMFEM_FE_ELASTIC, DEMFEM_FE_RIGID or DEMFEM_FE_VISCOELASTIC");
    if (d.formulation != DEMFEM_SHELL_BELYTSCHKO_TSAY && d.formulation != DEMFEM_SHELL_MEMBRANE)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT,
           "def->formulation must be DEMFEM_SHELL_BELYTSCHKO_TSAY or DEMFEM_SHELL_MEMBRANE");
    need_positive(d.thickness, "def->thickness");
    if (d.nip < 1 || d.nip > 10) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->nip must lie in 1..10");
    fem::Material m;
    m.id = next_id(fm.materials);
    m.density = d.density;
    if (d.material == DEMFEM_FE_VISCOELASTIC) {
      need_positive(d.density, "def->density");
      need_positive(d.bulk, "def->bulk");
      need_positive(d.g0, "def->g0");
      if (!(d.gi >= 0.0 && d.gi <= d.g0))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->gi must lie in [0, def->g0]");
      need_nonnegative(d.beta, "def->beta");
      if (d.formulation != DEMFEM_SHELL_MEMBRANE)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "DEMFEM_FE_VISCOELASTIC needs DEMFEM_SHELL_MEMBRANE");
      m.kind = fem::MaterialKind::Viscoelastic;
      m.bulk = d.bulk;
      m.g0 = d.g0;
      m.gi = d.gi;
      m.beta = d.beta;
      m.youngs = 9.0 * d.bulk * d.g0 / (3.0 * d.bulk + d.g0);
      m.poisson = (3.0 * d.bulk - 2.0 * d.g0) / (6.0 * d.bulk + 2.0 * d.g0);
    } else {
      need_elastic(d.density, d.youngs, d.poisson);
      m.kind = d.material == DEMFEM_FE_RIGID ? fem::MaterialKind::Rigid : fem::MaterialKind::Elastic;
      m.youngs = d.youngs;
      m.poisson = d.poisson;
    }
    if (d.con1 < 0 || d.con1 > 7 || d.con2 < 0 || d.con2 > 7)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->con1 and def->con2 must lie in 0..7");
    if ((d.con1 != 0 || d.con2 != 0) && d.material != DEMFEM_FE_RIGID)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->con1 and def->con2 are for DEMFEM_FE_RIGID parts");
    m.cmo = d.con1 != 0 || d.con2 != 0 ? 1 : 0;
    m.con1 = d.con1;
    m.con2 = d.con2;
    if (d.ihq < 0 || d.ihq > 5) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->ihq must lie in 0..5");
    need_nonnegative(d.qm, "def->qm");
    fem::Part p;
    p.id = d.id != 0 ? d.id : next_id(fm.parts);
    p.formulation = d.formulation == DEMFEM_SHELL_MEMBRANE ? fem::Formulation::Membrane
                                                           : fem::Formulation::BelytschkoTsay;
    p.section.nip = d.nip;
    p.hourglass.ihq = d.ihq;
    p.hourglass.qm = d.qm;
    p.material = fm.add_material(m);
    fm.add_part(p);
    world->fe_thickness.resize(fm.parts.size());
    world->fe_thickness.back() = d.thickness;
    *part = make_id(world, Kind::FePart, fm.parts.size() - 1);
  });
}

demfem_status demfem_fe_nodes_add(demfem_world* c_world, int64_t count, const int64_t* node_ids,
                                  const double* positions, const double* velocities) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_nodes_add", [&] {
    need_building(world);
    need_count(count, "count");
    if (count == 0) return;
    need(node_ids, "node_ids");
    need(positions, "positions");
    need_finite_vec(positions, count, "positions");
    if (velocities) need_finite_vec(velocities, count, "velocities");
    fem::Model& fm = world->deck.fem;
    for (int64_t k = 0; k < count; ++k) {
      if (node_ids[k] <= 0)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "node_ids[" + std::to_string(k) + "] must be positive");
      if (fm.node_index(node_ids[k]) >= 0)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "FE node " + std::to_string(node_ids[k]) + " is defined twice");
    }
    for (int64_t k = 0; k < count; ++k) {
      const size_t i = static_cast<size_t>(k);
      fm.add_node(node_ids[k], vec(positions, i), velocities ? vec(velocities, i) : Vec3{});
    }
  });
}

demfem_status demfem_fe_shells_add(demfem_world* c_world, demfem_id part, int64_t count, const int64_t* nodes,
                                   const int64_t* element_ids) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_shells_add", [&] {
    need_building(world);
    need_count(count, "count");
    fem::Model& fm = world->deck.fem;
    const size_t pi = index_of(world, part, Kind::FePart, fm.parts.size(), "part");
    if (count == 0) return;
    need(nodes, "nodes");
    int64_t next = 0;
    for (const fem::ElementBlock& b : fm.blocks)
      for (int64_t id : b.id) next = std::max(next, id);
    std::vector<std::array<int32_t, 4>> resolved(static_cast<size_t>(count));
    for (int64_t k = 0; k < count; ++k)
      for (int a = 0; a < 4; ++a) {
        const int32_t i = fm.node_index(nodes[4 * k + a]);
        if (i < 0)
          fail(DEMFEM_STATUS_INVALID_ARGUMENT, "shell " + std::to_string(k) + ": node " +
                                                   std::to_string(nodes[4 * k + a]) + " is not an FE node");
        resolved[static_cast<size_t>(k)][static_cast<size_t>(a)] = i;
      }
    for (int64_t k = 0; k < count; ++k)
      fm.add_shell(element_ids ? element_ids[k] : ++next, static_cast<int32_t>(pi),
                   resolved[static_cast<size_t>(k)], world->fe_thickness[pi]);
  });
}

demfem_status demfem_fe_spc_add(demfem_world* c_world, int64_t count, const int64_t* node_ids, int32_t dofs) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_spc_add", [&] {
    need_building(world);
    need_count(count, "count");
    if (dofs < 0 || dofs > 63) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "dofs must be a 6-bit mask (0..63)");
    if (count == 0) return;
    need(node_ids, "node_ids");
    fem::Model& fm = world->deck.fem;
    std::vector<int32_t> index(static_cast<size_t>(count));
    for (int64_t k = 0; k < count; ++k) {
      index[static_cast<size_t>(k)] = fm.node_index(node_ids[k]);
      if (index[static_cast<size_t>(k)] < 0)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "node " + std::to_string(node_ids[k]) + " is not an FE node");
    }
    for (int32_t i : index) fm.constraints.push_back({i, static_cast<unsigned>(dofs)});
  });
}

demfem_status demfem_fe_load_add(demfem_world* c_world, int64_t node_id, int32_t dof, demfem_id curve,
                                 double scale) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_load_add", [&] {
    need_building(world);
    const int32_t i = world->deck.fem.node_index(node_id);
    if (i < 0) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "node " + std::to_string(node_id) + " is not an FE node");
    if (!((dof >= 1 && dof <= 3) || (dof >= 5 && dof <= 7)))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "dof must be 1-3 (force) or 5-7 (moment)");
    need_finite(scale, "scale");
    world->deck.fem.point_loads.push_back({i, dof, curve_index(world, curve, "curve"), scale});
  });
}

demfem_status demfem_fe_motion_def_init(demfem_fe_motion_def* def, int64_t size) {
  return init_def(def, size, motion_default(), "demfem_fe_motion_def_init");
}

demfem_status demfem_fe_motion_add(demfem_world* c_world, const demfem_fe_motion_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_motion_add", [&] {
    need_building(world);
    const demfem_fe_motion_def d = read_def(def, motion_default(), "def");
    fem::Model& fm = world->deck.fem;
    fem::PrescribedMotion m;
    if (d.node_id != 0) {
      m.node = fm.node_index(d.node_id);
      if (m.node < 0)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "node " + std::to_string(d.node_id) + " is not an FE node");
    } else {
      m.rigid_part =
          static_cast<int32_t>(index_of(world, d.part, Kind::FePart, fm.parts.size(), "def->part"));
      if (fm.materials[static_cast<size_t>(fm.parts[static_cast<size_t>(m.rigid_part)].material)].kind !=
          fem::MaterialKind::Rigid)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->part is not a DEMFEM_FE_RIGID part");
    }
    if (!((d.dof >= 1 && d.dof <= 3) || (d.dof >= 5 && d.dof <= 7)))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->dof must be 1-3 or 5-7");
    if (d.vad < 0 || d.vad > 2) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->vad must be a DEMFEM_MOTION_*");
    need_finite(d.scale, "def->scale");
    if (!(d.death >= d.birth)) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->death must not precede def->birth");
    m.dof = d.dof;
    m.vad = d.vad;
    m.curve = curve_index(world, d.curve, "def->curve");
    m.scale = d.scale;
    m.birth = d.birth;
    m.death = d.death;
    fm.motions.push_back(m);
  });
}

demfem_status demfem_fe_pressure_add(demfem_world* c_world, int64_t count, const int64_t* nodes,
                                     demfem_id curve, double scale, double arrival) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_pressure_add", [&] {
    need_building(world);
    need_count(count, "count");
    need_finite(scale, "scale");
    need_finite(arrival, "arrival");
    const int32_t c = curve_index(world, curve, "curve");
    if (count == 0) return;
    need(nodes, "nodes");
    fem::Model& fm = world->deck.fem;
    std::vector<fem::SegmentPressure> add(static_cast<size_t>(count));
    for (int64_t k = 0; k < count; ++k) {
      fem::SegmentPressure& sp = add[static_cast<size_t>(k)];
      for (int a = 0; a < 4; ++a) {
        sp.node[static_cast<size_t>(a)] = fm.node_index(nodes[4 * k + a]);
        if (sp.node[static_cast<size_t>(a)] < 0)
          fail(DEMFEM_STATUS_INVALID_ARGUMENT, "segment " + std::to_string(k) + ": node " +
                                                   std::to_string(nodes[4 * k + a]) + " is not an FE node");
      }
      sp.curve = c;
      sp.scale = scale;
      sp.arrival = arrival;
    }
    fm.pressures.insert(fm.pressures.end(), add.begin(), add.end());
  });
}

demfem_status demfem_fe_damping_set(demfem_world* c_world, double value, demfem_id curve) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_damping_set", [&] {
    need_building(world);
    need_nonnegative(value, "value");
    world->deck.fem.damping = {curve_index(world, curve, "curve"), value};
  });
}

demfem_status demfem_rigid_shape_def_init(demfem_rigid_shape_def* def, int64_t size) {
  return init_def(def, size, shape_default(), "demfem_rigid_shape_def_init");
}

demfem_status demfem_rigid_shape_add(demfem_world* c_world, const demfem_rigid_shape_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_rigid_shape_add", [&] {
    need_building(world);
    const demfem_rigid_shape_def d = read_def(def, shape_default(), "def");
    fem::Model& fm = world->deck.fem;
    fem::RigidShape sh;
    sh.part = static_cast<int32_t>(index_of(world, d.part, Kind::FePart, fm.parts.size(), "def->part"));
    if (fm.materials[static_cast<size_t>(fm.parts[static_cast<size_t>(sh.part)].material)].kind !=
        fem::MaterialKind::Rigid)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->part is not a DEMFEM_FE_RIGID part");
    if (d.kind != DEMFEM_SHAPE_BOX && d.kind != DEMFEM_SHAPE_CYLINDER)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->kind must be DEMFEM_SHAPE_BOX or DEMFEM_SHAPE_CYLINDER");
    need_finite_vec(d.centre, 1, "def->centre");
    need_finite_vec(d.axis_z, 1, "def->axis_z");
    need_finite_vec(d.axis_x, 1, "def->axis_x");
    const Vec3 z = vec(d.axis_z, 0);
    if (!(norm(z) > 0.0)) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->axis_z is zero");
    sh.axis_z = (1.0 / norm(z)) * z;
    // The box's x: made normal to z, as the keyword does.
    Vec3 x = vec(d.axis_x, 0);
    x = x - dot(x, sh.axis_z) * sh.axis_z;
    if (!(norm(x) > 1e-12)) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->axis_x is parallel to def->axis_z");
    sh.axis_x = (1.0 / norm(x)) * x;
    sh.centre = vec(d.centre, 0);
    if (d.kind == DEMFEM_SHAPE_BOX) {
      sh.kind = fem::RigidShape::Kind::Box;
      for (int k = 0; k < 3; ++k) need_positive(d.lengths[k], "def->lengths");
      sh.size = vec(d.lengths, 0);
    } else {
      sh.kind = fem::RigidShape::Kind::Cylinder;
      need_positive(d.lengths[0], "def->lengths[0] (the radius)");
      need_positive(d.lengths[1], "def->lengths[1] (the length)");
      sh.radius = d.lengths[0];
      sh.length = d.lengths[1];
    }
    fm.shapes.push_back(sh);
  });
}

demfem_status demfem_coupling_def_init(demfem_coupling_def* def, int64_t size) {
  return init_def(def, size, coupling_default(), "demfem_coupling_def_init");
}

demfem_status demfem_coupling_add(demfem_world* c_world, const demfem_coupling_def* def,
                                  demfem_id* coupling) {
  auto* world = handle(c_world);
  return guard(world, "demfem_coupling_add", [&] {
    need_building(world);
    need(coupling, "coupling");
    const demfem_coupling_def d = read_def(def, coupling_default(), "def");
    io::CouplingSpec spec;
    spec.sphere_part = sphere_part_index(world, d.spheres);
    spec.coupling.surface_parts = {static_cast<int32_t>(
        index_of(world, d.surface, Kind::FePart, world->deck.fem.parts.size(), "def->surface"))};
    fill_coupling(world, spec.coupling, d.frics, d.fricd, d.damp, d.sfp, d.sft, d.bsort, d.belt_velocity);
    need_finite(d.birth, "def->birth");
    if (!(d.death >= d.birth)) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->death must not precede def->birth");
    spec.coupling.birth = d.birth;
    spec.coupling.death = d.death;
    world->couplings.push_back(std::move(spec));
    *coupling = make_id(world, Kind::Coupling, world->couplings.size() - 1);
  });
}

demfem_status demfem_host_surface_def_init(demfem_host_surface_def* def, int64_t size) {
  return init_def(def, size, host_default(), "demfem_host_surface_def_init");
}

demfem_status demfem_host_surface_add(demfem_world* c_world, const demfem_host_surface_def* def,
                                      demfem_id* surface) {
  auto* world = handle(c_world);
  return guard(world, "demfem_host_surface_add", [&] {
    need_building(world);
    need(surface, "surface");
    const demfem_host_surface_def d = read_def(def, host_default(), "def");
    if (d.node_count < 3) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->node_count must be at least 3");
    if (d.element_count < 1) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->element_count must be at least 1");
    if (d.nodes_per_element != 3 && d.nodes_per_element != 4)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->nodes_per_element must be 3 or 4");
    need(d.positions, "def->positions");
    need(d.connectivity, "def->connectivity");
    need_finite_vec(d.positions, d.node_count, "def->positions");
    need_nonnegative(d.thickness, "def->thickness");
    need_positive(d.youngs, "def->youngs");
    need_poisson(d.poisson, "def->poisson");
    io::HostSurfaceSpec h;
    h.sphere_part = sphere_part_index(world, d.spheres);
    for (int64_t k = 0; k < d.node_count; ++k) h.x0.push_back(vec(d.positions, static_cast<size_t>(k)));
    const int npe = d.nodes_per_element;
    for (int64_t e = 0; e < d.element_count; ++e) {
      std::array<int32_t, 4> seg{};
      for (int a = 0; a < npe; ++a) {
        const int64_t n = d.connectivity[npe * e + a];
        if (n < 0 || n >= d.node_count)
          fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->connectivity[" + std::to_string(npe * e + a) + "] = " +
                                                   std::to_string(n) + " lies outside [0, node_count)");
        seg[static_cast<size_t>(a)] = static_cast<int32_t>(n);
      }
      if (npe == 3) seg[3] = seg[2];
      h.segments.push_back(seg);
    }
    h.thickness = d.thickness;
    h.youngs = d.youngs;
    h.poisson = d.poisson;
    fill_coupling(world, h.coupling, d.frics, d.fricd, d.damp, d.sfp, d.sft, d.bsort, d.belt_velocity);
    world->hosts.push_back(std::move(h));
    *surface = make_id(world, Kind::HostSurface, world->hosts.size() - 1);
  });
}

}  // extern "C"
