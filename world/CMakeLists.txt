# The run as a whole: the WorldModel (everything fixed during a run, held
# once) and the World (the state and the step of the DEM, the FE structures,
# the couplings and the host surfaces). Knows core, fem and coupling; io and
# capi sit on top of it.
add_library(demfem_world
  src/world.cpp
  src/energy.cpp
  src/host_surfaces.cpp
  src/servo.cpp
  src/preparation.cpp
)
add_library(demfem::world ALIAS demfem_world)
target_include_directories(demfem_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(demfem_world PUBLIC demfem::coupling demfem::core demfem::fem)
demfem_warnings(demfem_world)
