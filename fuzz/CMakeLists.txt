# Fuzz targets (docs/reliability.md): the keyword reader and the C API.
# With DEMFEM_BUILD_FUZZ (clang, the checking build of scripts/check.sh)
# they are libFuzzer programs, and the suite runs each for a fixed number
# of inputs from a fixed seed; otherwise replay_main.cpp makes each a
# program that runs the seed corpus and the examples once (a regression
# test of every input that ever found something, once it is in corpus/).
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
foreach(target keyword_reader capi)
  if(DEMFEM_BUILD_FUZZ)
    add_executable(demfem_${target}_fuzz ${target}_fuzz.cpp)
    target_link_options(demfem_${target}_fuzz PRIVATE -fsanitize=fuzzer)
    target_compile_options(demfem_${target}_fuzz PRIVATE -fsanitize=fuzzer)
    # Fixed seed and number of inputs: the same inputs on every run; new
    # ones are written to a directory made afresh, never to corpus/.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/${target}_new)
    set(test fuzz.${target})
    add_test(NAME ${test}
             COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && exec '$<TARGET_FILE:demfem_${target}_fuzz>' -seed=1 -runs=20000 -max_len=8192 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 '${work}' '${corpus}'")
  else()
    add_executable(demfem_${target}_fuzz ${target}_fuzz.cpp replay_main.cpp)
    set(test fuzz.${target}_replay)
    add_test(NAME ${test}
             COMMAND demfem_${target}_fuzz ${corpus} ${PROJECT_SOURCE_DIR}/examples)
  endif()
  demfem_warnings(demfem_${target}_fuzz)
  set_tests_properties(${test} PROPERTIES TIMEOUT 600)
endforeach()
target_link_libraries(demfem_keyword_reader_fuzz PRIVATE demfem::io)
target_link_libraries(demfem_capi_fuzz PRIVATE demfem_capi)
