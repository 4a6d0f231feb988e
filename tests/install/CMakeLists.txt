# The installed library: a host program built against it alone (headers, .so,
# CMake package and pkg-config), run.
add_test(NAME install.host_program
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_host_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(install.host_program PROPERTIES TIMEOUT 300)
