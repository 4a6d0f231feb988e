// Checkpoints through the C API (docs/restart.md): a host that checkpoints
// itself saves the world's run state and, after rebuilding the world the same
// way, loads it.
#include "demfem/io/checkpoint.hpp"
#include "handle.hpp"

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_world_save(demfem_world* c_world, const char* path) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_save", [&] {
    world::World& w = need_running_unlocked(world);
    need(path, "path");
    io::write_checkpoint(path, w);
  });
}

demfem_status demfem_world_load(demfem_world* c_world, const char* path) {
  auto* world = handle(c_world);
  return guard(world, "demfem_world_load", [&] {
    world::World& w = need_running_unlocked(world);
    need(path, "path");
    io::read_checkpoint(path, w);
  });
}

}  // extern "C"
