// Status codes, the two last-error messages, versions, and the checks
// shared by the entry points.
#include <cmath>

#include "handle.hpp"

namespace demfem::capi {
namespace {

thread_local std::string thread_error;

// The C header spells out the codes for its readers; the engine's one list
// decides them, and every entry must agree.
#define DEMFEM_CHECK_CODE(name, c_name, code, msg)                                        \
  static_assert(DEMFEM_STATUS_##c_name == code && static_cast<int>(Status::name) == code, \
                "demfem.h and base/status.hpp disagree on " #c_name);
DEMFEM_STATUS_LIST(DEMFEM_CHECK_CODE)
#undef DEMFEM_CHECK_CODE
#define DEMFEM_COUNT_CODE(name, c_name, code, msg) +1
static_assert(DEMFEM_STATUS_COUNT == 0 DEMFEM_STATUS_LIST(DEMFEM_COUNT_CODE),
              "demfem.h's DEMFEM_STATUS_COUNT differs from the engine's list");
#undef DEMFEM_COUNT_CODE

}  // namespace

demfem_status to_c(Status s) { return static_cast<demfem_status>(s); }

demfem_status report(Handle* w, const char* fn, demfem_status s, const std::string& msg) {
  try {
    const std::string full = std::string(fn) + ": " + msg;
    if (w) w->error = full;
    thread_error = full;
  } catch (...) {  // no memory for the message: the status still says it
  }
  return s;
}

void need_count(int64_t count, const char* what) {
  if (count < 0)
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " is negative (" + std::to_string(count) + ")");
  // Spheres and nodes have 32-bit local indices; a larger count is a wrong
  // argument, and 3 * count stays far from overflowing.
  if (count > kMaxCount)
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " = " + std::to_string(count) +
                                             " is more than a world holds (" + std::to_string(kMaxCount) +
                                             ")");
}

void need_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) fail(DEMFEM_STATUS_INVALID_ARGUMENT, what + " is not finite");
}

size_t index_of(const Handle* w, demfem_id id, Kind kind, size_t count, const char* what) {
  if (id == 0) fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " is 0 (none)");
  const uint64_t serial = id >> 32, k = (id >> kIdIndexBits) & 0xffu,
                 index1 = id & ((uint64_t{1} << kIdIndexBits) - 1);
  if (serial != w->serial || k != static_cast<uint64_t>(kind) || index1 == 0 || index1 > count)
    fail(DEMFEM_STATUS_STALE_ID,
         std::string(what) + " (" + std::to_string(id) + ") is not an id of this kind in this world");
  return static_cast<size_t>(index1 - 1);
}

const char* thread_error_c_str() { return thread_error.c_str(); }

}  // namespace demfem::capi

using namespace demfem::capi;

extern "C" {

const char* demfem_status_message(demfem_status status) {
  if (status < 0 || status >= DEMFEM_STATUS_COUNT) return "unknown status";
  return demfem::status_message(static_cast<demfem::Status>(status));
}

const char* demfem_last_error(void) { return thread_error_c_str(); }

const char* demfem_version(void) { return DEMFEM_VERSION_STRING; }

int32_t demfem_abi_version(void) { return DEMFEM_ABI_VERSION; }

demfem_status demfem_check_version(int32_t header_abi_version) {
  return guard(nullptr, "demfem_check_version", [&] {
    if (header_abi_version != DEMFEM_ABI_VERSION)
      fail(DEMFEM_STATUS_VERSION_MISMATCH, "the header's ABI version is " +
                                               std::to_string(header_abi_version) + ", the library's " +
                                               std::to_string(DEMFEM_ABI_VERSION));
  });
}

const char* demfem_world_last_error(const demfem_world* c_world) {
  auto* world = handle(c_world);
  return world ? world->error.c_str() : demfem_last_error();
}

}  // extern "C"
