#pragma once
// Discrete elements (*ELEMENT_DISCRETE with a translational *SECTION_DISCRETE):
// a spring or a dashpot between two nodes, acting along the line from N1 to
// N2 (LS-DYNA's VID = 0), as LS-DYNA's translational springs and dampers:
// a pile hammer's cushion, a helmet, a support.
//
//   elongation  d = L - L0 + OFFSET   (L the current length, L0 the initial;
//                                      OFFSET > 0 pre-tensions it)
//   rate        d' = (v2 - v1) . n     (n the unit vector from N1 to N2)
//   force       F = S law(d, d')       (> 0 tension: N1 pulled toward N2)
//
// The laws, by material:
//   *MAT_SPRING_ELASTIC (S01)            F = K d
//   *MAT_DAMPER_VISCOUS (S02)            F = DC d'
//   *MAT_SPRING_NONLINEAR_ELASTIC (S04)  F = curve_LCD(d) (x curve_LCR(d') if given)
// A curve of S04 covers compression (d < 0) and tension (d > 0): one that is
// zero for d > 0 makes a compression-only spring (a cushion the hammer
// leaves). Beyond its first and last points it goes on with its end
// segments' slopes (LS-DYNA extrapolates spring curves; a flat end would let
// a hammer pass through a cushion).
//
// The forces are internal forces of the structure: they act on the nodes'
// internal force and their work counts as internal energy, and on a node of
// a rigid body they act on the body. Masses come from the elements and
// bodies the nodes belong to: a discrete element adds none.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "demfem/base/curve.hpp"
#include "demfem/base/vec3.hpp"

namespace demfem::fem {

// Steps per contact of a spring that only pushes, as the DEM's contacts take
// (core/time_step.hpp's kStepsPerContact; fem does not include core).
inline constexpr double kStepsPerContact = 20.0;

struct DiscreteMaterial {
  enum class Kind : int {
    SpringElastic = 1,           // *MAT_SPRING_ELASTIC, *MAT_S01
    DamperViscous = 2,           // *MAT_DAMPER_VISCOUS, *MAT_S02
    SpringNonlinearElastic = 4,  // *MAT_SPRING_NONLINEAR_ELASTIC, *MAT_S04
  };
  int64_t id = 0;
  Kind kind = Kind::SpringElastic;
  double k = 0.0;       // K [force / length] (S01)
  double dc = 0.0;      // DC [force time / length] (S02)
  int curve = -1;       // LCD (S04): force against elongation; index into the run's curves
  int rate_curve = -1;  // LCR (S04): factor against the elongation rate; -1: none
};

struct DiscreteElement {
  int64_t id = 0;
  int64_t part_id = 0;       // the *PART it belongs to (messages)
  int32_t material = -1;     // index into Model::discrete_materials
  int32_t n1 = -1, n2 = -1;  // node indices
  double scale = 1.0;        // S: scale factor on the force
  double offset = 0.0;       // OFFSET: elongation at t = 0
};

// The discrete elements of a structure while it steps: their initial
// lengths, their forces and their stable step. Fixed after construction
// but for nothing: a discrete element has no state of its own.
class DiscreteSet {
 public:
  DiscreteSet() = default;
  // Checks the elements (two distinct nodes apart at x0, a material of the
  // right kind, S and the coefficients finite and >= 0, curves that exist);
  // throws demfem::Error (InvalidInput) naming the element.
  DiscreteSet(std::vector<DiscreteElement> elements, std::vector<DiscreteMaterial> materials,
              const std::vector<Curve>& curves, const std::vector<Vec3>& x0);

  size_t size() const { return e_.size(); }
  const std::vector<DiscreteElement>& elements() const { return e_; }

  // Adds each element's force to f (positions x, velocities v); returns the
  // index of the first element whose force is not finite (f then partly
  // updated), or -1.
  int64_t add_forces(const Vec3* x, const Vec3* v, Vec3* f) const;
  // The force of element k (> 0 tension) at x, v, and its elongation.
  double force(size_t k, const Vec3* x, const Vec3* v, double* elongation = nullptr) const;

  // The strain energy the springs hold at t = 0 (their elongation OFFSET):
  // S times the integral of the law from 0 to OFFSET at rest.
  double initial_energy() const;

  // The central difference's limit of the springs and dashpots: for each
  // mass they act on (`unit[i]`: the same for every node of one rigid body,
  // the node's own otherwise) Gershgorin's bound on the highest frequency,
  // w^2 <= im K, K the sum over the springs on it of k (S04: the curve's
  // steepest segment) twice, once where the other end is held, im the
  // largest inverse_mass[i] of its nodes they hold (0: held); the step is
  // (2 / w) (sqrt(1 + z^2) - z), z = im C / (2 w), C the dashpots' sum alike.
  // Several springs on one rigid body (a cushion of four under a ram) add:
  // each alone would allow twice the step. A spring that only pushes (an
  // S04 curve zero on one side of 0) starts and ends within a step, as a
  // contact: its mass takes at most pi / (kStepsPerContact w), the DEM's
  // steps per contact. An element with both ends on one body exerts no net
  // force on it and is left out. Infinite with none.
  double stable_time_step(const std::vector<double>& inverse_mass, const std::vector<int64_t>& unit) const;

 private:
  double law(const DiscreteMaterial& m, double elongation, double rate) const;
  // Element k at x, v: its length, unit vector N1 -> N2, elongation and force.
  struct State {
    double length, elongation, force;
    Vec3 n;
  };
  State state(size_t k, const Vec3* x, const Vec3* v) const;
  std::vector<DiscreteElement> e_;
  std::vector<DiscreteMaterial> mat_;
  std::vector<Curve> curves_;                // the curves the materials use, by index (copied from the run's)
  std::vector<double> length0_;              // [elements] L0
  std::vector<double> stiffness_, damping_;  // [elements] S k (steepest), S c
  std::vector<uint8_t> contact_;             // [elements] an S04 curve zero on one side of 0
};

}  // namespace demfem::fem
