# The triaxial series (examples/triaxial) as a chain of ctest tests: the
# decks (make_decks.py), the specimens, one engine run per test deck, then
# the checks on their outputs, joined by ctest fixtures so that independent
# runs go side by side under `ctest -j` and a check runs after the runs it
# reads (`ctest -R triaxial.small.mohr_coulomb` brings its runs along).
#
#   triaxial.small.*  the small specimen (900 spheres): in the default run,
#                     about 6 minutes of one core in all
#   triaxial.full.*   the full one (9000 spheres, to 20 % strain): label
#                     `long`, left out of scripts/test.sh; about an hour
#                     of one core (35 minutes on two):  ctest -L long -j 2
#
# Each step is a GoogleTest test of demfem_triaxial_tests picked by
# --gtest_filter; the environment names the variant, the working folder and
# the deck.
find_program(PYTHON3_DEBIAN /usr/bin/python3)
add_executable(demfem_triaxial_tests triaxial_series_test.cpp)
target_link_libraries(demfem_triaxial_tests PRIVATE demfem::io demfem::world GTest::gtest_main HDF5::HDF5)
target_include_directories(demfem_triaxial_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(demfem_triaxial_tests PRIVATE DEMFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
demfem_warnings(demfem_triaxial_tests)

set(plots_env MPLBACKEND=Agg MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig PYTHONDONTWRITEBYTECODE=1)

# triaxial_step(VARIANT NAME FILTER [DECK deck] [STRAIN axial strain to run to]
#               [NEEDS fixtures...] [GIVES fixture] [TIMEOUT s])
function(triaxial_step variant name filter)
  cmake_parse_arguments(S "" "DECK;STRAIN;GIVES;TIMEOUT" "NEEDS" ${ARGN})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${variant})
  set(test triaxial.${variant}.${name})
  add_test(NAME ${test} COMMAND demfem_triaxial_tests --gtest_filter=${filter})
  set(env DEMFEM_TRIAXIAL_VARIANT=${variant} DEMFEM_TRIAXIAL_DIR=${dir} DEMFEM_PYTHON=${PYTHON3_DEBIAN}
          ${plots_env})
  if(S_DECK)
    list(APPEND env DEMFEM_TRIAXIAL_DECK=${S_DECK})
  endif()
  if(S_STRAIN)
    list(APPEND env DEMFEM_TRIAXIAL_STRAIN=${S_STRAIN})
  endif()
  if(NOT S_TIMEOUT)
    set(S_TIMEOUT 600)
  endif()
  set_tests_properties(${test} PROPERTIES ENVIRONMENT "${env}" TIMEOUT ${S_TIMEOUT})
  if(S_NEEDS)
    list(TRANSFORM S_NEEDS PREPEND ${variant}_)
    set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED "${S_NEEDS}")
  endif()
  if(S_GIVES)
    set_tests_properties(${test} PROPERTIES FIXTURES_SETUP ${variant}_${S_GIVES})
  endif()
  if(variant STREQUAL "full")
    set_tests_properties(${test} PROPERTIES LABELS long)
  endif()
endfunction()

# The strains each run goes to: the Mohr-Coulomb runs past their peak (near
# 4 %), the dense and loose 100 kPa runs to the critical state (20 %), the
# stiff membrane's to 10 %.
foreach(variant small full)
  if(variant STREQUAL "full")
    set(run_timeout 3600)
  else()
    set(run_timeout 600)
  endif()
  triaxial_step(${variant} decks Steps.Decks GIVES decks)
  triaxial_step(${variant} prep_dense Steps.Prepare DECK prep_${variant}.k NEEDS decks GIVES dense
                TIMEOUT ${run_timeout})
  triaxial_step(${variant} prep_loose Steps.Prepare DECK prep_${variant}_loose.k NEEDS decks GIVES loose
                TIMEOUT ${run_timeout})
  foreach(kpa 50 100 200)
    if(kpa EQUAL 100 OR variant STREQUAL "full")
      set(strain 0.2)
    else()
      set(strain 0.08)
    endif()
    triaxial_step(${variant} run_${kpa} Steps.Run DECK tri_${variant}_${kpa}.k STRAIN ${strain} NEEDS dense
                  GIVES run_${kpa} TIMEOUT ${run_timeout})
  endforeach()
  triaxial_step(${variant} run_loose_100 Steps.Run DECK tri_${variant}_loose_100.k STRAIN 0.2 NEEDS loose
                GIVES run_loose_100 TIMEOUT ${run_timeout})
  triaxial_step(${variant} run_100_stiff Steps.Run DECK tri_${variant}_100_stiff.k STRAIN 0.1 NEEDS dense
                GIVES run_100_stiff TIMEOUT ${run_timeout})
  triaxial_step(${variant} rate_independence Checks.RateIndependence NEEDS run_50 run_100 run_200)
  triaxial_step(${variant} dense_and_loose Checks.DenseDilatesLooseContracts NEEDS run_100 run_loose_100)
  triaxial_step(${variant} membrane_correction Checks.MembraneCorrection NEEDS run_100 run_100_stiff)
  triaxial_step(${variant} plots Checks.ExampleWritesItsPlots NEEDS run_50 run_100 run_200)
  triaxial_step(${variant} mohr_coulomb Checks.MohrCoulomb NEEDS run_50 run_100 run_200)
  triaxial_step(${variant} critical_state Checks.CriticalState NEEDS run_100 run_loose_100)
endforeach()
