#pragma once
// What sits behind the opaque demfem_world: the world::WorldModel being
// built (a deck, and what calls add), then the running world::World and its
// open output files; the value ids; and the guard every entry point runs its
// body in, so that no exception leaves the library.
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "demfem/demfem.h"
#include "demfem/io/deck.hpp"
#include "demfem/io/output.hpp"
#include "demfem/world/world.hpp"

namespace demfem::capi {

// The world behind the handle. demfem_world itself is never defined: the
// handle is only ever cast to and from a Handle, so the library's debug
// information (what the ABI check reads) shows it as the opaque type the
// header declares, and none of the engine's types leak into the ABI.
// A coupling added by calls: its spheres are a part (-1: all), resolved to
// the part indices when the world is initialized (parts may come later).
struct CouplingSpec {
  int32_t sphere_part = -1;
  coupling::CouplingDefinition coupling;
};

struct Handle {
  uint32_t serial = 0;      // this world's generation, in every id it hands out
  world::WorldModel model;  // the building phase
  bool deck_loaded = false;
  std::vector<CouplingSpec> couplings;
  std::vector<double> fe_thickness;  // [FE parts] the section thickness of parts added by calls
  coupling::BroadPhaseKind broad_phase = coupling::BroadPhaseKind::FclTree;
  std::unique_ptr<world::World> world;      // set by initialize: the running phase
  std::unique_ptr<io::OutputFiles> output;  // demfem_output_open
  demfem_host_callback callback = nullptr;
  void* callback_user = nullptr;
  std::vector<double> cb_forces, cb_x, cb_v;  // scratch of the callback exchange
  bool locked = false;                        // inside a host callback
  std::string error;
};

inline Handle* handle(demfem_world* w) { return reinterpret_cast<Handle*>(w); }
inline const Handle* handle(const demfem_world* w) { return reinterpret_cast<const Handle*>(w); }
inline demfem_world* c_handle(Handle* h) { return reinterpret_cast<demfem_world*>(h); }

// Kinds of value ids: bits 63-32 the world's serial, 31-24 the kind,
// 23-0 the index + 1. 32 bits of serial: an id outlives 2^32 - 2 worlds
// created after its own before it could be taken for one of theirs.
enum class Kind : uint64_t {
  Material = 1,
  Part = 2,
  Wall = 3,
  Curve = 4,
  FePart = 5,
  Coupling = 6,
  HostSurface = 7,
  Injection = 8,
  Bond = 9,
  MeasureRegion = 10,
};
inline constexpr uint64_t kIdIndexBits = 24;

// A failure carried out of a body to the guard.
struct Failure {
  demfem_status status;
  std::string message;
};

[[noreturn]] inline void fail(demfem_status s, std::string msg) { throw Failure{s, std::move(msg)}; }

inline demfem_id make_id(const Handle* w, Kind k, size_t index) {
  if (index + 1 >= (uint64_t{1} << kIdIndexBits))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, "more than 16777214 definitions of one kind");
  return (static_cast<uint64_t>(w->serial) << 32) | (static_cast<uint64_t>(k) << kIdIndexBits) | (index + 1);
}

demfem_status to_c(Status s);
const char* thread_error_c_str();
demfem_status report(Handle* w, const char* fn, demfem_status s, const std::string& msg);

// Runs body() and turns every way out into a status and a message.
template <class F>
demfem_status guard(const Handle* cw, const char* fn, F&& body) noexcept {
  Handle* w = const_cast<Handle*>(cw);  // only its error string is written
  try {
    body();
    return DEMFEM_STATUS_OK;
  } catch (const Failure& f) {
    return report(w, fn, f.status, f.message);
  } catch (const Error& e) {
    return report(w, fn, to_c(e.status()), e.what());
  } catch (const std::bad_alloc&) {
    return report(w, fn, DEMFEM_STATUS_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return report(w, fn, DEMFEM_STATUS_INTERNAL_ERROR, e.what());
  } catch (...) {
    return report(w, fn, DEMFEM_STATUS_INTERNAL_ERROR, "unknown exception");
  }
}

// The checks every entry point starts with.
inline void need(const void* p, const char* what) {
  if (!p) fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::string(what) + " is NULL");
}
inline void need_world(const Handle* w) { need(w, "world"); }
inline void need_building(const Handle* w) {
  need_world(w);
  if (w->locked) fail(DEMFEM_STATUS_LOCKED, "the world is locked during a host callback");
  if (w->world) fail(DEMFEM_STATUS_WRONG_PHASE, "the world is running (demfem_world_initialize was called)");
}
inline world::World& need_running(const Handle* w) {
  need_world(w);
  if (!w->world)
    fail(DEMFEM_STATUS_WRONG_PHASE, "the world is still being built: call demfem_world_initialize");
  return *w->world;
}
inline world::World& need_running_unlocked(Handle* w) {
  world::World& world = need_running(w);
  if (w->locked) fail(DEMFEM_STATUS_LOCKED, "the world is locked during a host callback");
  return world;
}
// Counts lie in [0, kMaxCount].
inline constexpr int64_t kMaxCount = 2147483647;
void need_count(int64_t count, const char* what);
void need_finite(double v, const std::string& what);
// The index an id names, checked against the world, kind and count.
size_t index_of(const Handle* w, demfem_id id, Kind kind, size_t count, const char* what);

// A definition struct from the caller: its size must lie in [8, sizeof(T)];
// the bytes it has overwrite the library's defaults.
template <class T>
T read_def(const T* in, const T& defaults, const char* what) {
  need(in, what);
  if (in->size < static_cast<int64_t>(sizeof(int64_t)) || in->size > static_cast<int64_t>(sizeof(T)))
    fail(DEMFEM_STATUS_INVALID_ARGUMENT,
         std::string(what) + "->size is " + std::to_string(in->size) + ", this library's is " +
             std::to_string(sizeof(T)) +
             " (set it with the _default() macro; a newer header than the library?)");
  T out = defaults;
  std::memcpy(&out, in, static_cast<size_t>(in->size));
  out.size = static_cast<int64_t>(sizeof(T));
  return out;
}

// _init(def, size): the defaults for the caller's prefix of the struct.
template <class T>
demfem_status init_def(T* def, int64_t size, const T& defaults, const char* fn) {
  return guard(nullptr, fn, [&] {
    need(def, "def");
    if (size < static_cast<int64_t>(sizeof(int64_t)) || size > static_cast<int64_t>(sizeof(T)))
      fail(DEMFEM_STATUS_INVALID_ARGUMENT,
           "size " + std::to_string(size) + " lies outside [8, " + std::to_string(sizeof(T)) + "]");
    std::memcpy(def, &defaults, static_cast<size_t>(size));
    def->size = size;
  });
}

}  // namespace demfem::capi
