# DE-to-surface coupling: spheres of the DEM against segments of the FE
# structures. Knows core and fem; neither knows it. FCL only in
# broad_phase_fcl.cpp (the tree) and convex_shape.cpp (sphere against boxes
# and cylinders through its libccd solver). No -march=native here: FCL's types change size
# under it (DEPENDENCIES.md), and for the other sources it measured no gain
# while FMA moved points that lie exactly on a shared edge between the face
# and edge regions.
find_package(fcl 0.7 REQUIRED CONFIG)
add_library(demfem_coupling
  src/segment_geometry.cpp
  src/broad_phase.cpp
  src/broad_phase_fcl.cpp
  src/broad_phase_grid.cpp
  src/coupling.cpp
  src/coupling_contacts.cpp
  src/convex_shape.cpp
)
add_library(demfem::coupling ALIAS demfem_coupling)
target_include_directories(demfem_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(demfem_coupling PUBLIC demfem::core demfem::fem PRIVATE fcl)
demfem_warnings(demfem_coupling)
# The square roots of the per-step displacement bounds (one per sphere and
# node), of the distances and of the contact law: without errno (nothing here
# reads it) each is one instruction, and the bounds' loops batch them. The
# results are the same bits; only the branch to the library for a negative
# argument goes.
target_compile_options(demfem_coupling PRIVATE -fno-math-errno)
