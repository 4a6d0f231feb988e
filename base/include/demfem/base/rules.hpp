#pragma once
// Validity rules of definitions, written once beside each definition and
// reported by every front end in its own words. A rule names the field by
// its keyword name (NDAMP, FRIC, ...; one name per quantity from keyword to
// law); a deck says where (file, line, keyword: "field NDAMP must lie in
// [0, 1]"), the C API names its struct member (def->ndamp).
#include <cctype>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>

namespace demfem {

struct FieldError {
  std::string field;  // the keyword field, upper case
  std::string rule;   // what it must be: "must lie in [0, 1]"
};
using FieldCheck = std::optional<FieldError>;

namespace rule {

// The first broken rule of a list, or none.
inline FieldCheck first(std::initializer_list<FieldCheck> checks) {
  for (const FieldCheck& c : checks)
    if (c) return c;
  return std::nullopt;
}

inline FieldCheck fraction(const char* field, double v) {  // NaN fails every rule
  if (!(v >= 0.0 && v <= 1.0)) return FieldError{field, "must lie in [0, 1]"};
  return std::nullopt;
}
inline FieldCheck not_negative(const char* field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) return FieldError{field, "must not be negative"};
  return std::nullopt;
}
inline FieldCheck positive(const char* field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return FieldError{field, "must be positive"};
  return std::nullopt;
}
inline FieldCheck within(const char* field, double v, double lo, double hi, const char* range) {
  if (!(v > lo && v < hi)) return FieldError{field, std::string("must lie in ") + range};
  return std::nullopt;
}

// Values that pass their rules but that no material has, in any consistent
// unit system: a wave speed sqrt(E / RO) outside [1e-7, 1e9] length per time.
// Solids run from about 1 (gels) to 1.2e4 m/s (diamond); LS-DYNA's unit
// systems scale that number by 1e-4 (cm, microsecond) to 1e3 (mm, second),
// and DEM runs soften moduli by up to 1e4 (1e2 on the speed). Beyond, a value
// is almost surely a typo or a unit slip (E = 1e-90 gives a step longer than
// the run). A warning, not a refusal: the run itself is legal.
inline constexpr double kWaveSpeedMin = 1e-7, kWaveSpeedMax = 1e9;
inline std::optional<std::string> implausible_material(int64_t id, double youngs, double density) {
  const double c = std::sqrt(youngs / density);
  if (c >= kWaveSpeedMin && c <= kWaveSpeedMax) return std::nullopt;
  std::ostringstream os;
  os << "material " << id << ": E = " << youngs << " and RO = " << density
     << " give a wave speed sqrt(E/RO) of " << c
     << " length/time units, outside [1e-7, 1e9]: no solid has it in any consistent unit system (a typo or "
     << "a unit slip?)";
  return os.str();
}

}  // namespace rule

// The C API's name of a keyword field: its struct member, in lower case.
inline std::string c_field_name(const std::string& field) {
  std::string s = field;
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace demfem
