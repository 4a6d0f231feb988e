# Explicit FEM: nodes, shells, membranes, rigid bodies, loads and
# constraints. Knows base, not the DEM. Eigen only inside the sources (the
# headers use base's Vec3).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(demfem_fem
  src/material.cpp
  src/model.cpp
  src/plane_stress.cpp
  src/membrane.cpp
  src/shell_bt.cpp
  src/rigid_body.cpp
  src/structure.cpp
  src/structure_subcycle.cpp
  src/enclosed_volume.cpp
  src/discrete.cpp
)
add_library(demfem::fem ALIAS demfem_fem)
target_include_directories(demfem_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(demfem_fem PUBLIC demfem::base PRIVATE Eigen3::Eigen)
demfem_warnings(demfem_fem)
demfem_native(demfem_fem)
