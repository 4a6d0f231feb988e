cmake_minimum_required(VERSION 3.25)
project(demfem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEMFEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DEMFEM_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" OFF)
option(DEMFEM_WERROR "Treat warnings as errors" OFF)
# The contact and element kernels gain about 15 % from FMA and wider vectors.
# Only core and fem get it: FCL's types change size under -march=native on
# AVX-512 machines (../shared/DEPENDENCIES.md), so coupling code must not use it.
option(DEMFEM_NATIVE "Compile core and fem for this machine's CPU (-march=native)" ON)

# The C ABI's version: bumped by every incompatible change of capi/include/demfem/demfem.h,
# together with the baseline in capi/abi/ (the SONAME is libdemfem.so.<this>).
set(DEMFEM_ABI_VERSION 1)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DemfemWarnings)
include(DemfemNative)
include(DemfemSanitize)

find_package(HDF5 REQUIRED COMPONENTS C)

add_subdirectory(base)
add_subdirectory(core)
add_subdirectory(fem)
add_subdirectory(coupling)
add_subdirectory(world)
add_subdirectory(io)
add_subdirectory(capi)
add_subdirectory(apps)

if(DEMFEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(DEMFEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
