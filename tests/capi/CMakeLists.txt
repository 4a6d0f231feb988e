# The C API's own tests: C99 programs that see libdemfem only through
# demfem/demfem.h, as a C host code does (no GoogleTest, no C++), one per
# area, each a ctest test capi.<name> that fails when its main returns
# nonzero (tests/capi/check.h).
foreach(name errors invalid_args invalid_args_null invalid_args_running build_run host_surface determinism deck sources_bonds fe_calls contact_pair measure checkpoint
    bad_input)
  add_executable(demfem_capi_${name}_test ${name}_test.c)
  target_link_libraries(demfem_capi_${name}_test PRIVATE demfem_capi m)
  set_target_properties(demfem_capi_${name}_test PROPERTIES
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(demfem_capi_${name}_test PRIVATE -std=c99 -Wall -Wextra -pedantic -Werror)
  if(DEMFEM_SANITIZE)
    # The sanitizers' C++ runtime (UBSan's type checks) is linked by the C++ driver.
    set_target_properties(demfem_capi_${name}_test PROPERTIES LINKER_LANGUAGE CXX)
  endif()
  target_compile_definitions(demfem_capi_${name}_test PRIVATE
    DEMFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEMFEM_BINARY="$<TARGET_FILE:demfem>"
    DEMFEM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
    DEMFEM_PROJECT_VERSION="${PROJECT_VERSION}")
  # deck_test runs the command beside the API.
  add_dependencies(demfem_capi_${name}_test demfem)
  add_test(NAME capi.${name} COMMAND demfem_capi_${name}_test WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(capi.${name} PROPERTIES TIMEOUT 60)
endforeach()
