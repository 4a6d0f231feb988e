#include "demfem/fem/material.hpp"

#include <cmath>

namespace demfem::fem {

double Material::plate_wave_speed() const {
  return std::sqrt(youngs / (density * (1.0 - poisson * poisson)));
}

unsigned axis_mask(int code) {
  switch (code) {
    case 1:
      return 1u;
    case 2:
      return 2u;
    case 3:
      return 4u;
    case 4:
      return 1u | 2u;
    case 5:
      return 2u | 4u;
    case 6:
      return 4u | 1u;
    case 7:
      return 7u;
    default:
      return 0u;
  }
}

FieldCheck Material::check() const {
  if (kind != MaterialKind::Null)
    if (FieldCheck e = rule::positive("RO", density)) return e;
  if (kind == MaterialKind::Viscoelastic) {
    if (FieldCheck e = rule::first({rule::positive("BULK", bulk), rule::positive("G0", g0)})) return e;
    if (!(gi >= 0.0 && gi <= g0)) return FieldError{"GI", "must lie in [0, G0]"};
    return rule::not_negative("BETA", beta);
  }
  if (kind == MaterialKind::Rubber) {
    if (FieldCheck e =
            rule::first({rule::not_negative("A", mooney_rivlin_a), rule::not_negative("B", mooney_rivlin_b)}))
      return e;
    if (!(mooney_rivlin_a + mooney_rivlin_b > 0.0)) return FieldError{"A", "and B must not both be zero"};
    if (!(poisson >= 0.49 && poisson <= 0.5))
      return FieldError{"PR", "must lie in [0.49, 0.5] (rubber is nearly incompressible)"};
    return std::nullopt;
  }
  if (FieldCheck e = rule::positive("E", youngs)) return e;
  if (!(poisson > -1.0 && poisson < 0.5)) return FieldError{"PR", "must lie in (-1, 0.5)"};
  return std::nullopt;
}

}  // namespace demfem::fem
