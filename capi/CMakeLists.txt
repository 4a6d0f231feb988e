# libdemfem.so: the C API (include/demfem/demfem.h) over the C++ engine,
# which is linked in statically and hidden: only demfem_* symbols leave the
# library (visibility plus a version script), under the SONAME
# libdemfem.so.<DEMFEM_ABI_VERSION>.
configure_file(include/demfem/demfem_version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/demfem/demfem_version.h @ONLY)
# The version node DEMFEM_<ABI version> of every exported symbol.
configure_file(demfem.map.in ${CMAKE_CURRENT_BINARY_DIR}/demfem.map @ONLY)

add_library(demfem_capi SHARED
  src/errors.cpp
  src/building.cpp
  src/world_calls.cpp
  src/model_calls.cpp
  src/source_calls.cpp
  src/fe_calls.cpp
  src/surface_calls.cpp
  src/measure_calls.cpp
  src/checkpoint_calls.cpp
  src/run.cpp
  src/data.cpp
)
add_library(demfem::demfem ALIAS demfem_capi)
target_include_directories(demfem_capi PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(demfem_capi PRIVATE demfem::io demfem::world demfem::coupling demfem::core demfem::fem)
target_compile_definitions(demfem_capi PRIVATE DEMFEM_BUILDING_LIBRARY)
# -g: abidw reads the public types from the debug information (the ABI check).
target_compile_options(demfem_capi PRIVATE -g)
target_link_options(demfem_capi PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_BINARY_DIR}/demfem.map)
# Every symbol resolved at link time; not under the sanitizers, whose
# runtime the program that loads the library brings (clang links it there).
if(NOT DEMFEM_SANITIZE)
  target_link_options(demfem_capi PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(demfem_capi PROPERTIES
  OUTPUT_NAME demfem
  EXPORT_NAME demfem
  VERSION ${DEMFEM_ABI_VERSION}.${PROJECT_VERSION_MINOR}.${PROJECT_VERSION_PATCH}
  SOVERSION ${DEMFEM_ABI_VERSION}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/demfem.map)
demfem_warnings(demfem_capi)

install(TARGETS demfem_capi EXPORT demfemTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/demfem/demfem.h ${CMAKE_CURRENT_BINARY_DIR}/include/demfem/demfem_version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/demfem)
install(EXPORT demfemTargets NAMESPACE demfem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demfem)
include(CMakePackageConfigHelpers)
configure_package_config_file(demfemConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/demfemConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demfem)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/demfemConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/demfemConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/demfemConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demfem)
configure_file(demfem.pc.in ${CMAKE_CURRENT_BINARY_DIR}/demfem.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/demfem.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
