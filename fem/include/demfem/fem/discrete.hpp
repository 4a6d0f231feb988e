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

  // The central difference's limit for the springs and dashpots on each pair
  // of nodes, in parallel: (2 / w) (sqrt(1 + z^2) - z), w^2 = k (1/m1 + 1/m2),
  // z = c (1/m1 + 1/m2) / (2 w); k the springs' stiffness (S04: the curve's
  // steepest segment), c the dashpots'; inverse_mass[i] what a force on
  // node i moves (0: held). Infinite with none.
  double stable_time_step(const std::vector<double>& inverse_mass) const;

 private:
  double law(const DiscreteMaterial& m, double elongation, double rate) const;
  std::vector<DiscreteElement> e_;
  std::vector<DiscreteMaterial> mat_;
  std::vector<Curve> curves_;                // the curves the materials use, by index (copied from the run's)
  std::vector<double> length0_;              // [elements] L0
  std::vector<double> stiffness_, damping_;  // [elements] S k (steepest), S c
};

}  // namespace demfem::fem
