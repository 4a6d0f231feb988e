// FE structures by calls (the C header's "FE structures by calls" section):
// parts, nodes, shells, constraints, loads, prescribed motion, pressures,
// damping, rigid shapes.
#include "building.hpp"

namespace demfem::capi {
namespace {

demfem_fe_motion_def motion_default() {
  const fem::PrescribedMotion m;
  return {sizeof(demfem_fe_motion_def), 0, 0, m.dof, m.vad, 0, m.scale, m.birth, m.death};
}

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

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_fe_part_def_init(demfem_fe_part_def* def, int64_t size) {
  return init_def(def, size, fe_part_default(), "demfem_fe_part_def_init");
}

demfem_status demfem_fe_part_add(demfem_world* c_world, const demfem_fe_part_def* def, demfem_id* part) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_part_add", [&] {
    need_building(world);
    need(part, "part");
    const demfem_fe_part_def d = read_def(def, fe_part_default(), "def");
    fem::Model& fm = world->model.fem;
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
      if (d.formulation != DEMFEM_SHELL_MEMBRANE)
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "DEMFEM_FE_VISCOELASTIC needs DEMFEM_SHELL_MEMBRANE");
      m.kind = fem::MaterialKind::Viscoelastic;
      m.bulk = d.bulk;
      m.g0 = d.g0;
      m.gi = d.gi;
      m.beta = d.beta;
      fail_field(m.check());
      const fem::Material::Moduli e0 = fem::Material::from_bulk_shear(d.bulk, d.g0);
      m.youngs = e0.youngs;
      m.poisson = e0.poisson;
    } else {
      m.kind = d.material == DEMFEM_FE_RIGID ? fem::MaterialKind::Rigid : fem::MaterialKind::Elastic;
      m.youngs = d.youngs;
      m.poisson = d.poisson;
      fail_field(m.check());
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
    fem::Model& fm = world->model.fem;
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
    fem::Model& fm = world->model.fem;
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
    fem::Model& fm = world->model.fem;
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
    const int32_t i = world->model.fem.node_index(node_id);
    if (i < 0) fail(DEMFEM_STATUS_INVALID_ARGUMENT, "node " + std::to_string(node_id) + " is not an FE node");
    if (!((dof >= 1 && dof <= 3) || (dof >= 5 && dof <= 7)))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "dof must be 1-3 (force) or 5-7 (moment)");
    need_finite(scale, "scale");
    world->model.fem.point_loads.push_back({i, dof, curve_index(world, curve, "curve"), scale});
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
    fem::Model& fm = world->model.fem;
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
    fem::Model& fm = world->model.fem;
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
    world->model.fem.damping = {curve_index(world, curve, "curve"), value};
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
    fem::Model& fm = world->model.fem;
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

}  // extern "C"
