#include "demfem/fem/model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "demfem/base/status.hpp"

namespace demfem::fem {
namespace {

[[noreturn]] void invalid(const std::string& msg) { throw Error(Status::InvalidInput, msg); }

bool valid_dof(int dof) { return (dof >= 1 && dof <= 3) || (dof >= 5 && dof <= 7); }

}  // namespace

int32_t Model::add_node(int64_t id, const Vec3& x, const Vec3& v) {
  node_id.push_back(id);
  x0.push_back(x);
  v0.push_back(v);
  w0.push_back({});
  return static_cast<int32_t>(node_id.size() - 1);
}

int32_t Model::add_material(const Material& m) {
  materials.push_back(m);
  return static_cast<int32_t>(materials.size() - 1);
}

int32_t Model::add_part(const Part& p) {
  parts.push_back(p);
  return static_cast<int32_t>(parts.size() - 1);
}

void Model::add_shell(int64_t id, int32_t part, std::array<int32_t, 4> nodes, double thickness) {
  ElementBlock* block = nullptr;
  for (ElementBlock& b : blocks)
    if (b.part == part) block = &b;
  if (!block) {
    blocks.emplace_back();
    block = &blocks.back();
    block->part = part;
  }
  block->id.push_back(id);
  block->node.push_back(nodes);
  block->thickness.push_back(thickness);
}

int32_t Model::node_index(int64_t id) const {
  if (std::is_sorted(node_id.begin(), node_id.end())) {
    const auto it = std::lower_bound(node_id.begin(), node_id.end(), id);
    return it != node_id.end() && *it == id ? static_cast<int32_t>(it - node_id.begin()) : -1;
  }
  const auto it = std::find(node_id.begin(), node_id.end(), id);
  return it != node_id.end() ? static_cast<int32_t>(it - node_id.begin()) : -1;
}

int32_t Model::part_index(int64_t id) const {
  for (size_t k = 0; k < parts.size(); ++k)
    if (parts[k].id == id) return static_cast<int32_t>(k);
  return -1;
}

void Model::validate(const Loading& loading) const {
  const size_t n = node_id.size();
  if (x0.size() != n || v0.size() != n || w0.size() != n)
    invalid("FE model: the node arrays differ in length");
  {
    std::vector<int64_t> ids = node_id;
    std::sort(ids.begin(), ids.end());
    const auto dup = std::adjacent_find(ids.begin(), ids.end());
    if (dup != ids.end()) invalid("node " + std::to_string(*dup) + " is defined twice");
    if (!ids.empty() && ids.front() <= 0)
      invalid("node " + std::to_string(ids.front()) + ": ids must be positive");
  }
  {  // element ids: positive, and unique over all parts (as the deck's EID)
    std::vector<int64_t> ids;
    for (const ElementBlock& b : blocks) ids.insert(ids.end(), b.id.begin(), b.id.end());
    std::sort(ids.begin(), ids.end());
    const auto dup = std::adjacent_find(ids.begin(), ids.end());
    if (dup != ids.end()) invalid("element " + std::to_string(*dup) + " is defined twice");
    if (!ids.empty() && ids.front() <= 0)
      invalid("element " + std::to_string(ids.front()) + ": ids must be positive");
  }
  for (size_t i = 0; i < n; ++i)
    if (!finite(x0[i]) || !finite(v0[i]) || !finite(w0[i]))
      invalid("node " + std::to_string(node_id[i]) + ": position or velocity is not finite");
  for (const Material& m : materials) {
    const std::string what = "material " + std::to_string(m.id);
    if (m.kind == MaterialKind::Null ? !(m.density >= 0.0) : !(m.density > 0.0) || !std::isfinite(m.density))
      invalid(what + ": density RO must be positive");
    if (m.kind == MaterialKind::Viscoelastic) {
      if (!(m.bulk > 0.0) || !(m.g0 > 0.0) || !(m.gi >= 0.0 && m.gi <= m.g0) || !(m.beta >= 0.0))
        invalid(what + ": *MAT_VISCOELASTIC needs BULK > 0, G0 > 0, 0 <= GI <= G0, BETA >= 0");
    } else if (m.kind == MaterialKind::Rubber) {
      if (FieldCheck e = m.check())
        invalid(what + ": *MAT_MOONEY-RIVLIN_RUBBER field " + e->field + " " + e->rule);
    } else {
      if (!(m.youngs > 0.0) || !std::isfinite(m.youngs))
        invalid(what + ": Young's modulus E must be positive");
      if (!(m.poisson > -1.0 && m.poisson < 0.5))
        invalid(what + ": Poisson's ratio PR must lie in (-1, 0.5)");
    }
  }
  for (const Part& p : parts)
    if (p.material < 0 || p.material >= static_cast<int>(materials.size()))
      invalid("part " + std::to_string(p.id) + " has no material");
  for (const ElementBlock& b : blocks) {
    if (b.part < 0 || b.part >= static_cast<int32_t>(parts.size())) invalid("an element block has no part");
    for (size_t k = 0; k < b.size(); ++k)
      for (int32_t a : b.node[k])
        if (a < 0 || a >= static_cast<int32_t>(n))
          invalid("element " + std::to_string(b.id[k]) + " refers to a node that is not defined");
  }
  auto check_node = [&](int32_t node, const char* what) {
    if (node < 0 || node >= static_cast<int32_t>(n)) invalid(std::string(what) + " refers to a missing node");
  };
  auto check_curve = [&](int c, const char* what) {
    if (!loading.has_curve(c)) invalid(std::string(what) + " refers to a missing curve");
  };
  for (const NodeConstraint& c : constraints) check_node(c.node, "*BOUNDARY_SPC");
  for (const PointLoad& l : point_loads) {
    check_node(l.node, "*LOAD_NODE");
    check_curve(l.curve, "*LOAD_NODE");
    if (!valid_dof(l.dof)) invalid("*LOAD_NODE: DOF must be 1-3 (force) or 5-7 (moment)");
  }
  for (const SegmentPressure& s : pressures) {
    for (int32_t a : s.node) check_node(a, "*LOAD_SEGMENT");
    check_curve(s.curve, "*LOAD_SEGMENT");
  }
  for (const PrescribedMotion& m : motions) {
    if (m.rigid_part >= 0) {
      if (m.rigid_part >= static_cast<int32_t>(parts.size()) ||
          materials[static_cast<size_t>(parts[static_cast<size_t>(m.rigid_part)].material)].kind !=
              MaterialKind::Rigid)
        invalid("*BOUNDARY_PRESCRIBED_MOTION_RIGID: the part is not a *MAT_RIGID part");
    } else {
      check_node(m.node, "*BOUNDARY_PRESCRIBED_MOTION");
    }
    if (!valid_dof(m.dof)) invalid("*BOUNDARY_PRESCRIBED_MOTION: DOF must be 1-3 or 5-7");
    if (m.servo) continue;  // its velocity comes from the run, not a curve
    check_curve(m.curve, "*BOUNDARY_PRESCRIBED_MOTION");
    if (m.vad < 0 || m.vad > 2) invalid("*BOUNDARY_PRESCRIBED_MOTION: VAD must be 0, 1 or 2");
  }
  for (const BodyLoad& b : loading.body_loads) check_curve(b.curve, "*LOAD_BODY");
  for (const RigidShape& sh : shapes) {
    if (sh.part < 0 || sh.part >= static_cast<int32_t>(parts.size()) ||
        materials[static_cast<size_t>(parts[static_cast<size_t>(sh.part)].material)].kind !=
            MaterialKind::Rigid)
      invalid("*DEMFEM_RIGID_SHAPE: the part is not a *MAT_RIGID part");
    const bool box = sh.kind == RigidShape::Kind::Box;
    if (box ? !(sh.size.x > 0.0 && sh.size.y > 0.0 && sh.size.z > 0.0)
            : !(sh.radius > 0.0 && sh.length > 0.0))
      invalid("*DEMFEM_RIGID_SHAPE of part " + std::to_string(parts[static_cast<size_t>(sh.part)].id) +
              ": the dimensions must be positive");
    if (!(std::abs(norm(sh.axis_z) - 1.0) < 1e-9) || !(std::abs(norm(sh.axis_x) - 1.0) < 1e-9) ||
        !(std::abs(dot(sh.axis_x, sh.axis_z)) < 1e-9) || !finite(sh.centre))
      invalid("*DEMFEM_RIGID_SHAPE of part " + std::to_string(parts[static_cast<size_t>(sh.part)].id) +
              ": the axes must be orthogonal unit vectors and the centre finite");
  }
  check_curve(damping.curve, "*DAMPING_GLOBAL");
  if (damping.value < 0.0) invalid("*DAMPING_GLOBAL: VALDMP must not be negative");
}

}  // namespace demfem::fem
