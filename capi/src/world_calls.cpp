// Worlds and decks: create, destroy, load a keyword deck (the C header's
// "World" section and the start of "Building").
#include <atomic>

#include "building.hpp"

namespace demfem::capi {
namespace {

std::atomic<uint32_t> next_serial{0};

uint32_t new_serial() {
  // 0 never appears, so an id of 0 or of a never-created world is always stale.
  uint32_t s = 0;
  while (s == 0) s = next_serial.fetch_add(1) + 1;
  return s;
}

bool deck_empty(const Handle* w) {
  const world::WorldModel& d = w->model;
  return !w->deck_loaded && d.dem.materials.empty() && d.dem.parts.empty() && d.spheres.size() == 0 &&
         d.fem.nodes() == 0 && d.fem.parts.empty() && d.loading.curves.empty() && d.dem.walls.empty() &&
         d.hosts.empty() && w->couplings.empty();
}

void load(Handle* w, world::WorldModel deck) {
  w->model = std::move(deck);
  w->deck_loaded = true;
}

void need_empty(const Handle* w) {
  need_building(w);
  if (!deck_empty(w))
    fail(DEMFEM_STATUS_WRONG_PHASE,
         "a deck is loaded into an empty world, before anything is added by calls");
}

const demfem_world_def kWorldDefault{sizeof(demfem_world_def), DEMFEM_BROAD_PHASE_TREE, 0};

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_world_def_init(demfem_world_def* def, int64_t size) {
  return init_def(def, size, kWorldDefault, "demfem_world_def_init");
}

demfem_status demfem_world_create(const demfem_world_def* def, demfem_world** world) {
  return guard(nullptr, "demfem_world_create", [&] {
    need(world, "world");
    *world = nullptr;
    const demfem_world_def d = def ? read_def(def, kWorldDefault, "def") : kWorldDefault;
    if (d.surface_broad_phase != DEMFEM_BROAD_PHASE_TREE && d.surface_broad_phase != DEMFEM_BROAD_PHASE_GRID)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT,
           "def->surface_broad_phase must be DEMFEM_BROAD_PHASE_TREE or _GRID");
    auto w = std::make_unique<Handle>();
    w->serial = new_serial();
    w->broad_phase = d.surface_broad_phase == DEMFEM_BROAD_PHASE_GRID ? coupling::BroadPhaseKind::Grid
                                                                      : coupling::BroadPhaseKind::FclTree;
    *world = c_handle(w.release());
  });
}

demfem_status demfem_world_destroy(demfem_world* c_world) {
  auto* world = handle(c_world);
  // Refused while locked, the world lives on and keeps the message.
  if (world && world->locked)
    return guard(world, "demfem_world_destroy", [] {
      fail(DEMFEM_STATUS_LOCKED, "a world cannot be destroyed from its own host callback");
    });
  return guard(nullptr, "demfem_world_destroy", [&] {
    if (!world) return;
    // Closing writes the XDMF index; an error there must not leak the world.
    std::unique_ptr<Handle> owned(world);
    if (owned->output) owned->output->close();
  });
}

demfem_status demfem_world_load_deck(demfem_world* c_world, const char* path) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_load_deck", [&] {
    need_empty(world);
    need(path, "path");
    load(world, io::read_deck(path));
  });
}

demfem_status demfem_world_load_deck_text(demfem_world* c_world, const char* text, const char* name) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_load_deck_text", [&] {
    need_empty(world);
    need(text, "text");
    load(world, io::parse_deck(text, name ? name : "deck text"));
  });
}

}  // extern "C"
