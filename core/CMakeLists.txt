add_library(demfem_core
  src/material.cpp
  src/model.cpp
  src/contact_model.cpp
  src/particles.cpp
  src/neighbour_list.cpp
  src/neighbour_insert.cpp
  src/wall_contacts.cpp
  src/forces.cpp
  src/pair_batch.cpp
  src/time_step.cpp
  src/overlaps.cpp
  src/simulation.cpp
  src/injector.cpp
  src/bonds.cpp
  src/spatial_sort.cpp
  src/measure.cpp
  src/packing.cpp
  src/radius_growth.cpp
)
add_library(demfem::core ALIAS demfem_core)
target_include_directories(demfem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(demfem_core PUBLIC demfem::base)
demfem_warnings(demfem_core)
demfem_native(demfem_core)
# The library never reads errno: without it a square root is one
# instruction, free to be computed ahead of a test that may discard it (the
# batched kernels' Coulomb limit) and to be vectorised. Same results.
target_compile_options(demfem_core PRIVATE -fno-math-errno)
