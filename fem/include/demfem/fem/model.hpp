#pragma once
// The FE model: everything about the structures that does not change while
// they step (MuJoCo's model/data split; the changing state lives in a
// Structure). Node and part references are indices into these arrays; the
// keyword ids are kept beside them for messages and output.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "demfem/base/loading.hpp"
#include "demfem/base/rules.hpp"
#include "demfem/base/vec3.hpp"
#include "demfem/fem/discrete.hpp"
#include "demfem/fem/element_block.hpp"
#include "demfem/fem/material.hpp"
#include "demfem/fem/shell_bt.hpp"

namespace demfem::fem {

enum class Formulation : int {
  BelytschkoTsay = 2,  // *SECTION_SHELL ELFORM 2
  Membrane = 5,        // ELFORM 5 or 9
};

// *PART with its *SECTION_SHELL (and *HOURGLASS). A part whose material is
// *MAT_RIGID is one rigid body whatever its section says.
struct Part {
  int64_t id = 0;
  std::string title;
  int material = -1;  // index into Model::materials
  Formulation formulation = Formulation::BelytschkoTsay;
  ShellSectionParams section;
  HourglassControl hourglass;
  // *PART_INERTIA: given mass properties of a rigid part (else from its elements).
  bool given_inertia = false;
  double mass = 0.0;
  Vec3 centre;
  std::array<Vec3, 3> inertia{};
};

// Degrees of freedom as LS-DYNA numbers them in loads and prescribed motion:
// 1, 2, 3 translation x, y, z; 5, 6, 7 rotation about x, y, z.
// *BOUNDARY_SPC_NODE: bits 0-2 fix translations x, y, z; bits 3-5 rotations.
struct NodeConstraint {
  int32_t node = -1;
  unsigned fixed = 0;
};

// *LOAD_NODE_POINT: force (dof 1-3) or moment (dof 5-7) SF * curve(t).
struct PointLoad {
  int32_t node = -1;
  int dof = 3;
  int curve = -1;  // index into the run's Loading::curves; -1: constant 1
  double scale = 1.0;
};

// *LOAD_SEGMENT: pressure SF * curve(t - AT) from the arrival time AT on
// (zero before), on the deformed segment n1-n4 (n3 == n4: a triangle),
// pushing against the segment's normal (n1 -> n2 -> n3 right-handed): as
// LS-DYNA, a positive pressure acts in -n.
struct SegmentPressure {
  std::array<int32_t, 4> node{-1, -1, -1, -1};
  int curve = -1;
  double scale = 1.0;
  double arrival = 0.0;  // AT: zero before it
};

// *BOUNDARY_PRESCRIBED_MOTION_NODE / _RIGID: one dof (1-3, 5-7) follows
// SF * curve(t), as a velocity (VAD 0), acceleration (1) or displacement (2).
// `servo`: the velocity is not a curve's but the one the run sets before
// each step (Structure::set_servo_velocity; a servo-controlled platen,
// world/servo.hpp); vad, curve and scale are then unused.
struct PrescribedMotion {
  int32_t node = -1;        // a node index, or -1 for a rigid part
  int32_t rigid_part = -1;  // part index (for _RIGID)
  int dof = 1;
  int vad = 0;
  int curve = -1;
  double scale = 1.0;
  double birth = 0.0;
  double death = 1e28;
  bool servo = false;
};

// *DAMPING_GLOBAL: mass-proportional damping f = -D m v with D = VALDMP
// (or curve(t) when LCID is given), for dynamic relaxation.
struct GlobalDamping {
  int curve = -1;
  double value = 0.0;
};

// *CONTROL_SUBCYCLE: the membranes' internal forces, and the segment
// pressures on membrane nodes, computed every n steps instead of every step:
// n the largest power of two <= K with n dt within the membranes' own stable
// step (TSSFAC times their element steps, chosen again at each update), so
// a membrane whose stable step is many times the grains' (a triaxial
// membrane's is about 30 times) costs a fraction of a step. The forces are
// evaluated at the positions predicted half an update ahead (x + n dt v / 2)
// and held for the n steps: on a linear spring the update's amplification is
// 1 - (omega n dt)^2 / (2 n) <= 1 (held at the start of the interval instead,
// it would be 1 + (omega n dt)^2 (n - 1) / (2 n): growth), stable up to
// omega n dt < 2 sqrt(n / (n + 1)), as the central difference at n dt.
// Contacts, shells and rigid bodies act every step. K = 1: every step.
struct Subcycle {
  int64_t ratio = 1;  // K
  FieldCheck check() const {
    if (!(ratio >= 1 && ratio <= 1024)) return FieldError{"K", "must lie in [1, 1024]"};
    return std::nullopt;
  }
};

// *DEMFEM_RIGID_SHAPE: a convex shape (a box or a cylinder: a tool, a pile)
// that moves with a rigid part and stands for its surface in DE-to-surface
// couplings (the part's shells then give no segments). Reference pose at t = 0.
struct RigidShape {
  enum class Kind { Box = 1, Cylinder = 2 };
  int32_t part = -1;  // index into Model::parts (a *MAT_RIGID part)
  Kind kind = Kind::Box;
  Vec3 centre;
  Vec3 axis_z{0, 0, 1};  // the box's local z / the cylinder's axis (unit)
  Vec3 axis_x{1, 0, 0};  // the box's local x (unit, normal to axis_z)
  Vec3 size;             // box: edge lengths along local x, y, z
  double radius = 0.0;   // cylinder
  double length = 0.0;   // cylinder, along its axis
};

struct Model {
  // The FE nodes, in the order they were added (the deck adds them by id).
  std::vector<int64_t> node_id;  // [n]
  std::vector<Vec3> x0;          // [n] initial positions
  std::vector<Vec3> v0;          // [n] initial velocities
  std::vector<Vec3> w0;          // [n] initial angular velocities
  std::vector<Material> materials;
  std::vector<Part> parts;
  std::vector<ElementBlock> blocks;  // one per part that has elements, in part order
  std::vector<NodeConstraint> constraints;
  std::vector<PointLoad> point_loads;
  std::vector<SegmentPressure> pressures;
  std::vector<PrescribedMotion> motions;
  std::vector<RigidShape> shapes;
  // *ELEMENT_DISCRETE springs and dashpots between nodes (fem/discrete.hpp).
  std::vector<DiscreteMaterial> discrete_materials;
  std::vector<DiscreteElement> discretes;
  GlobalDamping damping;
  Subcycle subcycle;
  BulkViscosity bulk_viscosity;  // *CONTROL_BULK_VISCOSITY (shells with TYPE = -2)

  // Building by calls (tests, the C API later).
  int32_t add_node(int64_t id, const Vec3& x, const Vec3& v = {});
  int32_t add_material(const Material& m);
  int32_t add_part(const Part& p);
  // Nodes are indices from add_node; n3 == n4 for a triangle.
  void add_shell(int64_t id, int32_t part, std::array<int32_t, 4> nodes, double thickness);
  int32_t node_index(int64_t id) const;  // -1 if absent
  int32_t part_index(int64_t id) const;  // -1 if absent
  // Checks references (curves: of `loading`) and values; throws
  // demfem::Error (InvalidInput) naming the node, element or part.
  // Structure's constructor calls it.
  void validate(const Loading& loading) const;
  size_t nodes() const { return node_id.size(); }
};

}  // namespace demfem::fem
