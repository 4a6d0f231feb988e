#pragma once
// Materials and parts: what does not change during a run.
#include <cstdint>
#include <numbers>
#include <string>

#include "demfem/base/rules.hpp"

namespace demfem {

struct Material {
  int64_t id = 0;
  double density = 0.0;  // RO
  double youngs = 0.0;   // E
  double poisson = 0.0;  // PR

  double bulk_modulus() const;   // E / (3 (1 - 2 nu))
  double shear_modulus() const;  // E / (2 (1 + nu))
  // RO and E positive and finite, PR in (-1, 0.5).
  FieldCheck check() const;
};

// The mass and the moment of inertia of a solid sphere.
inline double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}
inline double sphere_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

struct Part {
  int64_t id = 0;
  std::string title;
  int material = -1;  // index into Model::materials
};

}  // namespace demfem
