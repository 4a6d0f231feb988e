#include "demfem/core/material.hpp"

namespace demfem {

double Material::bulk_modulus() const { return youngs / (3.0 * (1.0 - 2.0 * poisson)); }
double Material::shear_modulus() const { return youngs / (2.0 * (1.0 + poisson)); }

FieldCheck Material::check() const {
  if (FieldCheck e = rule::first({rule::positive("RO", density), rule::positive("E", youngs)})) return e;
  if (!(poisson > -1.0 && poisson < 0.5)) return FieldError{"PR", "must lie in (-1, 0.5)"};
  return std::nullopt;
}

}  // namespace demfem
