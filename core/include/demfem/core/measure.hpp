#pragma once
// What a region of a packing holds (*DEMFEM_MEASURE_REGION): its spheres,
// solid fraction, coordination and the stress its contacts carry, from the
// contact forces of one step.
//
// The stress is Love-Weber's, summed sphere by sphere: each sphere whose
// centre lies in the region adds (x_c - x_i) (x) f_c over its contacts
// (contact point x_c, force f_c on the sphere), and the sum is divided by the
// region's volume. A contact between two spheres of the region then adds
// -l (x) f (l from j to i, f the force on i), so a region that holds every
// sphere (a periodic cell) gives sigma = -(1/V) sum l (x) f exactly; a
// contact with one centre outside adds its own sphere's share only; walls,
// FE surfaces and bonds act on a sphere like contacts. Tension positive,
// as LS-DYNA's stresses. The symmetric part is reported (the antisymmetric
// part is the unbalanced moment, zero in equilibrium).
//
// The kinetic (Reynolds) term -(1/V) sum m v' (x) v' is left out: it is
// what a platen or membrane does not feel, it needs a mean velocity field
// to subtract, and in the quasi-static tests this serves (inertial number
// below 1e-3) it is below 1e-6 of the contact term. Rapid flows where it
// matters are measured by their flux (*DEMFEM_MEASURE_PLANE) instead.
#include <array>
#include <cstdint>
#include <vector>

#include "demfem/base/rules.hpp"
#include "demfem/base/vec3.hpp"

namespace demfem {

class Simulation;

// *DEMFEM_MEASURE_REGION: a box (two opposite corners A, B) or a cylinder
// (the ends A, B of its axis and its radius R); DT its output interval (0:
// that of *DATABASE_GLSTAT).
struct MeasureRegion {
  enum class Shape : int { Box = 1, Cylinder = 2 };
  int64_t id = 0;
  Shape shape = Shape::Box;
  double dt = 0.0;
  Vec3 a, b;            // X1, Y1, Z1 and X2, Y2, Z2
  double radius = 0.0;  // R (cylinder)

  // ID positive, TYPE 1 or 2, DT not negative, a box with a positive
  // extent along x, y and z, a cylinder with a positive length and R.
  FieldCheck check() const;
  double volume() const;
  bool contains(const Vec3& x) const;
};

// A contact of a sphere with something that is not a sphere of the DEM
// (an FE surface): the force on the sphere and the contact point less the
// sphere's centre.
struct PointContact {
  uint32_t sphere = 0;  // local index
  Vec3 force;
  Vec3 arm;
};

struct Measurement {
  double time = 0.0;
  int64_t spheres = 0;          // centres in the region
  double solid_fraction = 0.0;  // their volume over the region's
  // 2 x contacts / spheres over the sphere-sphere contacts with a non-zero
  // force, one with a centre outside counting one half; without the
  // rattlers (spheres left with fewer than 2 such contacts once the
  // rattlers' contacts are taken from their partners, repeated until none
  // is left) and their contacts.
  double coordination = 0.0;
  double coordination_mech = 0.0;
  std::array<double, 6> stress{};  // xx, yy, zz, xy, yz, zx
};

// The region's measurement from the contact forces of the step sim last
// recorded (Simulation::contact_forces_current() must be true) and the
// contacts with surfaces of the same step.
Measurement measure(const MeasureRegion& region, const Simulation& sim,
                    const std::vector<PointContact>& surface_contacts);

}  // namespace demfem
