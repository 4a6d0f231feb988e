// The helpers shared by the building calls (building.hpp).
#include "building.hpp"

#include <map>

namespace demfem::capi {

void need_finite_vec(const double* a, int64_t count, const char* what) {
  for (int64_t k = 0; k < count; ++k)
    for (int64_t c = 0; c < 3; ++c)
      if (!std::isfinite(a[3 * k + c]))
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             std::string(what) + "[" + std::to_string(3 * k + c) + "] is not finite");
}

int32_t curve_index(const Handle* w, demfem_id id, const char* what) {
  if (id == 0) return -1;
  return static_cast<int32_t>(index_of(w, id, Kind::Curve, w->model.loading.curves.size(), what));
}

int32_t sphere_part_index(const Handle* w, demfem_id id) {
  if (id == 0) return -1;
  return static_cast<int32_t>(index_of(w, id, Kind::Part, w->model.dem.parts.size(), "def->spheres"));
}

void need_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " must be positive");
}

void need_fraction(double v, const char* what) {
  if (!(v >= 0.0 && v <= 1.0))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " must lie in [0, 1]");
}

void need_nonnegative(double v, const char* what) {
  if (!(v >= 0.0) || !std::isfinite(v))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " must be finite and not negative");
}

// The fields a coupling and a host surface share.

void fail_field(const FieldCheck& e) {
  if (!e) return;
  // The keyword fields whose C name is not their lower-case spelling.
  static const std::map<std::string, std::string> renamed = {
      {"RO", "density"},    {"E", "youngs"},        {"PR", "poisson"}, {"VOL", "capvol"}, {"ANG", "capang"},
      {"CAP", "capillary"}, {"ENDTIM", "end_time"}, {"DT", "death"},   {"XC", "centre"},  {"XL", "length_x"},
      {"YL", "length_y"},   {"RMASS", "mass_rate"}, {"RMIN", "r_min"}, {"RMAX", "r_max"}, {"VX", "velocity"},
      {"TBEG", "t_begin"},  {"TEND", "t_end"}};
  const auto it = renamed.find(e->field);
  fail(DEMFEM_STATUS_INVALID_ARGUMENT,
       "def->" + (it != renamed.end() ? it->second : c_field_name(e->field)) + " " + e->rule);
}

void fill_coupling(const Handle* w, coupling::CouplingDefinition& c, double frics, double fricd, double damp,
                   double sfp, double sft, int32_t bsort, const demfem_id belt[3]) {
  c.frics = frics;
  c.fricd = fricd;
  c.damp = damp;
  c.sfp = sfp;
  c.sft = sft;
  c.bsort = bsort;
  fail_field(c.check());
  c.lcvx = curve_index(w, belt[0], "def->belt_velocity[0]");
  c.lcvy = curve_index(w, belt[1], "def->belt_velocity[1]");
  c.lcvz = curve_index(w, belt[2], "def->belt_velocity[2]");
}

}  // namespace demfem::capi
