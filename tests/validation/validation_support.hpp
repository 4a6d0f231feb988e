#pragma once
// Small helpers shared by the validation tests (not a test file: the suite
// globs only *.cpp).
#include <cmath>
#include <cstddef>
#include <vector>

#include "demfem/base/vec3.hpp"

namespace demfem::validation {

// Least-squares slope of y(t): the acceleration from a sampled velocity.
inline double fit_slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  double st = 0.0, sy = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    st += t[k];
    sy += y[k];
  }
  const double tm = st / n, ym = sy / n;
  double num = 0.0, den = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    num += (t[k] - tm) * (y[k] - ym);
    den += (t[k] - tm) * (t[k] - tm);
  }
  return num / den;
}

inline double relative_error(double measured, double expected) {
  return std::fabs(measured - expected) / std::fabs(expected);
}

// Unit vector.
inline Vec3 unit(const Vec3& a) { return (1.0 / norm(a)) * a; }

// The head-on impact of the linear-law restitution tests
// (restitution_linear_test.cpp at a fine step, restitution_default_step_test.cpp
// at the automatic one): two spheres or a sphere and a wall.
namespace impact {
constexpr double kRho = 2500.0;  // kg/m^3
constexpr double kE = 1.0e8;     // Pa
constexpr double kNu = 0.3;
constexpr double kR = 0.01;  // m
constexpr double kV = 0.5;   // approach speed, m/s
constexpr double kNormk = 0.01;

// e = exp(-pi z / sqrt(1 - z^2)) of the linear spring-dashpot, z = NDAMP.
inline double linear_restitution(double z) {
  return std::exp(-3.14159265358979323846 * z / std::sqrt(1.0 - z * z));
}
}  // namespace impact

}  // namespace demfem::validation
