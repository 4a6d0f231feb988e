# The checking build (scripts/check.sh): AddressSanitizer (with its leak
# checker) and UndefinedBehaviorSanitizer on every target, and the fuzz
# targets built with libFuzzer, which needs clang. A finding stops the
# program (-fno-sanitize-recover): the test that ran it fails.
option(DEMFEM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DEMFEM_BUILD_FUZZ "Build the fuzz targets with libFuzzer (clang); else they replay their corpus" OFF)
if(DEMFEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DEMFEM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEMFEM_BUILD_FUZZ needs clang (CC=clang CXX=clang++), for libFuzzer")
  endif()
  if(NOT DEMFEM_SANITIZE)
    message(FATAL_ERROR "DEMFEM_BUILD_FUZZ needs DEMFEM_SANITIZE=ON (the sanitizers report what the fuzzer finds)")
  endif()
  # Coverage for the fuzzer in every library; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
