# The shared library's boundary: what it exports, and its ABI against the baseline.
add_test(NAME abi.symbols COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/symbols_check.sh $<TARGET_FILE:demfem_capi> ${DEMFEM_ABI_VERSION})
add_test(NAME abi.baseline
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/abi_check.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:demfem_capi>
          ${PROJECT_BINARY_DIR}/capi/include ${CMAKE_CURRENT_BINARY_DIR})
