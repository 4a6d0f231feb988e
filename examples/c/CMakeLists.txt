# A host program built against an installed demfem only:
#   cmake -S examples/c -B build-host -DCMAKE_PREFIX_PATH=/where/demfem/is/installed
#   cmake --build build-host && build-host/host_coupling
cmake_minimum_required(VERSION 3.25)
project(demfem_host_example LANGUAGES C)
find_package(demfem 0.1 REQUIRED)
add_executable(host_coupling host_coupling.c)
set_target_properties(host_coupling PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(host_coupling PRIVATE -Wall -Wextra -pedantic)
target_link_libraries(host_coupling PRIVATE demfem::demfem m)
