#include "demfem/core/model.hpp"

#include <algorithm>
#include <cmath>

namespace demfem {
namespace {

FieldCheck de_fractions_and_frictions(double ndamp, double tdamp, double fric, double fricr, double frict) {
  return rule::first({rule::fraction("NDAMP", ndamp), rule::fraction("TDAMP", tdamp),
                      rule::not_negative("FRIC", fric), rule::not_negative("FRICR", fricr),
                      rule::not_negative("FRICT", frict)});
}

FieldCheck restitution(double cor) {
  if (!(cor > 0.0 && cor <= 1.0)) return FieldError{"COR", "must lie in (0, 1]"};
  return std::nullopt;
}

}  // namespace

FieldCheck DeControl::check() const {
  if (FieldCheck e = de_fractions_and_frictions(ndamp, tdamp, fric, fricr, frict)) return e;
  if (FieldCheck e = rule::not_negative("SHEARK", sheark)) return e;
  if (normk == 0.0 || !std::isfinite(normk)) return FieldError{"NORMK", "must be non-zero and finite"};
  if (cap != 0 && cap != 1) return FieldError{"CAP", "must be 0 or 1"};
  if (cap == 1) {
    if (FieldCheck e = rule::first({rule::positive("GAMMA", gamma), rule::positive("VOL", capvol)})) return e;
    if (!(capang >= 0.0 && capang < 90.0)) return FieldError{"ANG", "must lie in [0, 90) degrees"};
  }
  if (!(pentol > 0.0 && pentol <= 1.0)) return FieldError{"PENTOL", "must lie in (0, 1]"};
  if (penchk != 0 && penchk != 1) return FieldError{"PENCHK", "must be 0 or 1"};
  return restitution(cor);
}

FieldCheck DePair::check() const {
  // An unset field is not checked (0 passes every rule below).
  auto v = [](const std::optional<double>& x) { return x.value_or(0.0); };
  if (FieldCheck e = de_fractions_and_frictions(v(ndamp), v(tdamp), v(fric), v(fricr), v(frict))) return e;
  return cor ? restitution(*cor) : std::nullopt;
}

FieldCheck Injection::check() const {
  if (!finite(centre)) return FieldError{"XC", "(and YC, ZC) must be finite"};
  if (FieldCheck e = rule::first({rule::positive("XL", length_x), rule::positive("YL", length_y),
                                  rule::positive("RMASS", mass_rate), rule::positive("RMIN", r_min)}))
    return e;
  if (!(r_max >= r_min) || !std::isfinite(r_max)) return FieldError{"RMAX", "must not be below RMIN"};
  if (2.0 * r_max > length_x || 2.0 * r_max > length_y)
    return FieldError{"RMAX", "is too large: a sphere of radius RMAX does not fit in the XL x YL rectangle"};
  if (!finite(velocity)) return FieldError{"VX", "(and VY, VZ) must be finite"};
  if (!std::isfinite(t_begin)) return FieldError{"TBEG", "must be finite"};
  if (!(t_end >= t_begin)) return FieldError{"TEND", "must not precede TBEG"};
  return std::nullopt;
}

PairCoefficients Model::pair_coefficients(int32_t a, int32_t b) const {
  PairCoefficients c;
  double cor = de.cor;
  c.fric = de.fric;
  c.fricr = de.fricr;
  c.frict = de.frict;
  c.ndamp = de.ndamp;
  c.tdamp = de.tdamp;
  for (const DePair& p : pairs)
    if ((p.part_i == a && p.part_j == b) || (p.part_i == b && p.part_j == a)) {
      c.fric = p.fric.value_or(c.fric);
      c.fricr = p.fricr.value_or(c.fricr);
      c.frict = p.frict.value_or(c.frict);
      c.ndamp = p.ndamp.value_or(c.ndamp);
      c.tdamp = p.tdamp.value_or(c.tdamp);
      cor = p.cor.value_or(cor);
    }
  c.beta = law::hertz_beta(cor);
  return c;
}

int32_t Model::check_pairs(std::string& what) const {
  const int32_t n = static_cast<int32_t>(parts.size());
  for (size_t k = 0; k < pairs.size(); ++k) {
    const DePair& p = pairs[k];
    if (p.part_i < 0 || p.part_i >= n || p.part_j < 0 || p.part_j >= n) {
      what = "names a part that holds no spheres";
      return static_cast<int32_t>(k);
    }
    if (FieldCheck e = p.check()) {
      what = "field " + e->field + " " + e->rule;
      return static_cast<int32_t>(k);
    }
    for (size_t q = 0; q < k; ++q)
      if (std::minmax(pairs[q].part_i, pairs[q].part_j) == std::minmax(p.part_i, p.part_j)) {
        what = "the pair of parts " + std::to_string(parts[static_cast<size_t>(p.part_i)].id) + " and " +
               std::to_string(parts[static_cast<size_t>(p.part_j)].id) + " is named twice";
        return static_cast<int32_t>(k);
      }
  }
  return -1;
}

}  // namespace demfem
