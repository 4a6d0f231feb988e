// Internal helpers of the building calls (capi/src/*_calls.cpp): argument
// checks, id lookups, and the reporting of a definition's broken rule in the
// C API's own field names.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include "handle.hpp"

namespace demfem::capi {

template <class Items>
int64_t next_id(const Items& items) {
  int64_t id = 0;
  for (const auto& it : items) id = std::max(id, it.id);
  return id + 1;
}

template <class Items>
void need_unique_id(const Items& items, int64_t id, const char* what) {
  if (id < 0)
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " id " + std::to_string(id) + " is negative");
  for (const auto& it : items)
    if (it.id == id)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " id " + std::to_string(id) + " is taken");
}

inline Vec3 vec(const double* a, size_t k) { return {a[3 * k], a[3 * k + 1], a[3 * k + 2]}; }

void need_finite_vec(const double* a, int64_t count, const char* what);
void need_positive(double v, const char* what);
void need_fraction(double v, const char* what);
void need_nonnegative(double v, const char* what);
// A curve id (0: none) as an index into the model's curves (-1: none).
int32_t curve_index(const Handle* w, demfem_id id, const char* what);
// A sphere part id (0: all) as an index into the parts (-1: all).
int32_t sphere_part_index(const Handle* w, demfem_id id);
// A definition's broken rule (its keyword field) as the C API says it:
// "def->ndamp must lie in [0, 1]".
void fail_field(const FieldCheck& e);
// The fields a coupling and a host surface share.
void fill_coupling(const Handle* w, coupling::CouplingDefinition& c, double frics, double fricd, double damp,
                   double sfp, double sft, int32_t bsort, const demfem_id belt[3]);

}  // namespace demfem::capi
