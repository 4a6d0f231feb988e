#pragma once
// Validity rules of definitions, written once beside each definition and
// reported by every front end in its own words. A rule names the field by
// its keyword name (NDAMP, FRIC, ...; one name per quantity from keyword to
// law); a deck says where (file, line, keyword: "field NDAMP must lie in
// [0, 1]"), the C API names its struct member (def->ndamp).
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <optional>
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

}  // namespace rule

// The C API's name of a keyword field: its struct member, in lower case.
inline std::string c_field_name(const std::string& field) {
  std::string s = field;
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace demfem
