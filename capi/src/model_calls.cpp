// Building the DEM by calls (the C header's "Building" section): materials,
// parts, spheres, the contact law, controls and loads, the domain, walls,
// curves. They fill the world::WorldModel a keyword deck is read into.
#include "building.hpp"

namespace demfem::capi {
namespace {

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

const demfem_contact_pair_def kPairDefault{
    sizeof(demfem_contact_pair_def), 0, 0, 0, 0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0};

const demfem_domain_def kDomainDefault{sizeof(demfem_domain_def), {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0};

demfem_control_def control_default() {
  const TimeControl t;
  const world::OutputSchedule o;
  return {
      sizeof(demfem_control_def), t.end_time, t.dtinit, t.tssfac, o.glstat_dt, o.d3plot_dt, {0.0, 0.0, 0.0}};
}

const demfem_wall_def kWallDefault{sizeof(demfem_wall_def), {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0.0};

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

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
    std::vector<Material>& ms = world->model.dem.materials;
    if (d.id != 0) need_unique_id(ms, d.id, "material");
    Material m;
    m.id = d.id != 0 ? d.id : next_id(ms);
    m.density = d.density;
    m.youngs = d.youngs;
    m.poisson = d.poisson;
    fail_field(m.check());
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
    std::vector<Part>& ps = world->model.dem.parts;
    if (d.id != 0) need_unique_id(ps, d.id, "part");
    Part p;
    p.id = d.id != 0 ? d.id : next_id(ps);
    p.material = static_cast<int>(
        index_of(world, d.material, Kind::Material, world->model.dem.materials.size(), "def->material"));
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
    const std::vector<Part>& ps = world->world ? world->world->dem().model().parts : world->model.dem.parts;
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
    const size_t pi = index_of(world, part, Kind::Part, world->model.dem.parts.size(), "part");
    need_finite_vec(positions, count, "positions");
    if (velocities) need_finite_vec(velocities, count, "velocities");
    for (int64_t k = 0; k < count; ++k)
      if (!(radii[k] > 0.0) || !std::isfinite(radii[k]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "radii[" + std::to_string(k) + "] = " + std::to_string(radii[k]) + " must be positive");
    Particles& p = world->model.spheres;
    int64_t next = 0;
    // The next free ids are above every sphere's and every FE node's: a
    // node id names one or the other.
    for (int64_t id : p.id) next = std::max(next, id);
    for (int64_t id : world->model.fem.node_id) next = std::max(next, id);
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
    const Model& model = world->model.dem;
    const double rho = model.materials[static_cast<size_t>(model.parts[pi].material)].density;
    p.reserve(p.size() + static_cast<size_t>(count));
    for (int64_t k = 0; k < count; ++k) {
      const size_t i = static_cast<size_t>(k);
      const double r = radii[k];
      const double m = sphere_mass(r, rho);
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
    DeControl c = world->model.dem.de;
    c.law = d.normal_law == DEMFEM_NORMAL_HERTZ ? NormalLaw::Hertz : NormalLaw::Linear;
    c.ndamp = d.ndamp;
    c.tdamp = d.tdamp;
    c.fric = d.fric;
    c.fricr = d.fricr;
    c.frict = d.frict;
    c.normk = d.normk;
    c.sheark = d.sheark;
    c.cor = d.cor;
    c.cap = d.capillary;
    c.gamma = d.gamma;
    c.capvol = d.capvol;
    c.capang = d.capang;
    fail_field(c.check());
    world->model.dem.de = c;
  });
}

demfem_status demfem_contact_pair_def_init(demfem_contact_pair_def* def, int64_t size) {
  return init_def(def, size, kPairDefault, "demfem_contact_pair_def_init");
}

demfem_status demfem_contact_pair_add(demfem_world* c_world, const demfem_contact_pair_def* def) {
  auto* world = handle(c_world);
  return guard(world, "demfem_contact_pair_add", [&] {
    need_building(world);
    const demfem_contact_pair_def d = read_def(def, kPairDefault, "def");
    constexpr int32_t kAll = DEMFEM_PAIR_FRIC | DEMFEM_PAIR_FRICR | DEMFEM_PAIR_FRICT | DEMFEM_PAIR_COR |
                             DEMFEM_PAIR_NDAMP | DEMFEM_PAIR_TDAMP;
    if ((d.given & ~kAll) != 0)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "def->given holds bits that are no DEMFEM_PAIR_*");
    Model& m = world->model.dem;
    DePair p;
    p.part_i = static_cast<int32_t>(index_of(world, d.part_i, Kind::Part, m.parts.size(), "def->part_i"));
    p.part_j = static_cast<int32_t>(index_of(world, d.part_j, Kind::Part, m.parts.size(), "def->part_j"));
    auto take = [&](int32_t bit, double v) {
      return (d.given & bit) ? std::optional<double>(v) : std::nullopt;
    };
    p.fric = take(DEMFEM_PAIR_FRIC, d.fric);
    p.fricr = take(DEMFEM_PAIR_FRICR, d.fricr);
    p.frict = take(DEMFEM_PAIR_FRICT, d.frict);
    p.cor = take(DEMFEM_PAIR_COR, d.cor);
    p.ndamp = take(DEMFEM_PAIR_NDAMP, d.ndamp);
    p.tdamp = take(DEMFEM_PAIR_TDAMP, d.tdamp);
    fail_field(p.check());
    // The model's own rules (a pair named twice).
    m.pairs.push_back(p);
    std::string what;
    if (m.check_pairs(what) >= 0) {
      m.pairs.pop_back();
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, what);
    }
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
    TimeControl time;
    time.end_time = d.end_time;
    time.dtinit = d.dtinit;
    time.tssfac = d.tssfac;
    if (FieldCheck e = time.check()) fail_field(e);
    // The intervals: the C names of *DATABASE_GLSTAT's and _D3PLOT's DT.
    need_nonnegative(d.glstat_dt, "def->glstat_dt");
    need_nonnegative(d.d3plot_dt, "def->d3plot_dt");
    for (int k = 0; k < 3; ++k) need_finite(d.gravity[k], "def->gravity[" + std::to_string(k) + "]");
    world::WorldModel& m = world->model;
    m.time = time;
    m.output.glstat_dt = d.glstat_dt;
    m.output.d3plot_dt = d.d3plot_dt;
    // The gravity replaces the constant body loads (LS-DYNA's sign:
    // the acceleration is -SF along the axis).
    std::erase_if(m.loading.body_loads, [](const BodyLoad& b) { return b.curve < 0; });
    for (int k = 0; k < 3; ++k)
      if (d.gravity[k] != 0.0) m.loading.body_loads.push_back({k, -1, -d.gravity[k]});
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
    world->model.loading.body_loads.push_back({axis, c, -scale});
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
    Domain& dom = world->model.dem.domain;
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
    world->model.dem.walls.push_back(pw);
    *wall = make_id(world, Kind::Wall, world->model.dem.walls.size() - 1);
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
    c.id = next_id(world->model.loading.curves);
    for (int64_t k = 0; k < count; ++k) {
      need_finite(abscissa[k], "abscissa[" + std::to_string(k) + "]");
      need_finite(ordinate[k], "ordinate[" + std::to_string(k) + "]");
      if (k > 0 && !(abscissa[k] > abscissa[k - 1]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "abscissa[" + std::to_string(k) + "] is not above the one before");
      c.abscissa.push_back(abscissa[k]);
      c.ordinate.push_back(ordinate[k]);
    }
    // The DEM and the FE structures index the same curves.
    world->model.loading.curves.push_back(c);
    *curve = make_id(world, Kind::Curve, world->model.loading.curves.size() - 1);
  });
}

}  // extern "C"
