# The C API from Python (ctypes + NumPy), against the libdemfem.so just built:
#   python.host_coupling  examples/python/host_coupling.py runs and writes a PNG
#                         that is a real plot
#   python.views          tests/python/views_test.py: NumPy views alias the
#                         library's memory; failing calls raise with its message
# Debian's /usr/bin/python3 with python3-numpy and python3-matplotlib
# (scripts/install-deps.sh installs them); a pyenv or venv python3 on PATH
# usually has neither, so it is not looked for.
find_program(PYTHON3_DEBIAN /usr/bin/python3)
if(NOT PYTHON3_DEBIAN)
  message(FATAL_ERROR "tests/python: /usr/bin/python3 not found. Install python3, python3-numpy and "
                      "python3-matplotlib (scripts/install-deps.sh), or configure with -DDEMFEM_BUILD_TESTS=OFF.")
endif()
foreach(module numpy matplotlib)
  execute_process(COMMAND ${PYTHON3_DEBIAN} -c "import ${module}"
                  RESULT_VARIABLE import_failed OUTPUT_QUIET ERROR_QUIET)
  if(import_failed)
    message(FATAL_ERROR "tests/python: ${PYTHON3_DEBIAN} cannot import ${module}. Install python3-${module} "
                        "(scripts/install-deps.sh does), or configure with -DDEMFEM_BUILD_TESTS=OFF.")
  endif()
endforeach()

set(example ${PROJECT_SOURCE_DIR}/examples/python/host_coupling.py)
set(png ${CMAKE_CURRENT_BINARY_DIR}/host_coupling.png)
# matplotlib writes its cache under MPLCONFIGDIR: keep it in the build tree.
set(python_env MPLBACKEND=Agg MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig PYTHONDONTWRITEBYTECODE=1)

# Runs the example, then checks the PNG: present, a PNG signature, at least
# 300 x 200 pixels, over 10 kB (an empty figure is smaller), and a force
# that rose above zero.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/host_coupling_test.cmake [=[
file(REMOVE "${PNG}")
execute_process(COMMAND "${PYTHON}" "${EXAMPLE}" --lib "${LIB}" --out "${PNG}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "host_coupling.py exited with ${rc}")
endif()
if(NOT EXISTS "${PNG}")
  message(FATAL_ERROR "host_coupling.py wrote no ${PNG}")
endif()
file(SIZE "${PNG}" size)
file(READ "${PNG}" head LIMIT 24 HEX)
string(SUBSTRING "${head}" 0 16 signature)
string(SUBSTRING "${head}" 32 8 width_hex)
string(SUBSTRING "${head}" 40 8 height_hex)
math(EXPR width "0x${width_hex}")
math(EXPR height "0x${height_hex}")
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "${PNG} is not a PNG (it starts with ${signature})")
endif()
if(size LESS 10000 OR width LESS 300 OR height LESS 200)
  message(FATAL_ERROR "${PNG} is trivial: ${size} bytes, ${width} x ${height} pixels")
endif()
if(NOT out MATCHES "peak force ([0-9.e+-]+) N")
  message(FATAL_ERROR "host_coupling.py printed no peak force")
endif()
if(NOT CMAKE_MATCH_1 GREATER 0)
  message(FATAL_ERROR "the plate felt no force (peak ${CMAKE_MATCH_1} N)")
endif()
message("${PNG}: ${size} bytes, ${width} x ${height} pixels")
]=])

add_test(NAME python.host_coupling
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${PYTHON3_DEBIAN} -DEXAMPLE=${example}
                 -DLIB=$<TARGET_FILE:demfem_capi> -DPNG=${png}
                 -P ${CMAKE_CURRENT_BINARY_DIR}/host_coupling_test.cmake)
add_test(NAME python.views
         COMMAND ${PYTHON3_DEBIAN} ${CMAKE_CURRENT_SOURCE_DIR}/views_test.py --lib $<TARGET_FILE:demfem_capi>)
set_tests_properties(python.host_coupling python.views PROPERTIES
  ENVIRONMENT "${python_env}" TIMEOUT 300 LABELS python)
