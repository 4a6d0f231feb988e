find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per folder; tests mirror the source files they check
# (tests/core/neighbour_list_test.cpp checks core/src/neighbour_list.cpp).
# Validation tests compare with analytic or published values.
foreach(suite base core fem coupling world io validation)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(demfem_${suite}_tests ${sources})
  target_link_libraries(demfem_${suite}_tests PRIVATE demfem::io demfem::world demfem::coupling demfem::core demfem::fem GTest::gtest_main HDF5::HDF5)
  target_include_directories(demfem_${suite}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(demfem_${suite}_tests PRIVATE
    DEMFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DEMFEM_BINARY="$<TARGET_FILE:demfem>")
  add_dependencies(demfem_${suite}_tests demfem)
  demfem_warnings(demfem_${suite}_tests)
  gtest_discover_tests(demfem_${suite}_tests TEST_PREFIX "${suite}." DISCOVERY_TIMEOUT 60)
endforeach()

if(TARGET demfem_coupling_tests)
  find_package(fcl 0.7 REQUIRED CONFIG)  # its imported target is local to coupling/
  target_link_libraries(demfem_coupling_tests PRIVATE fcl)
endif()

# The C API: its C tests, the Python example, the exported symbols and ABI,
# and a host program built against the installed library.
add_subdirectory(capi)
add_subdirectory(python)
add_subdirectory(triaxial)
add_subdirectory(abi)
add_subdirectory(install)
