add_library(demfem_io
  src/keyword_reader.cpp
  src/keyword_family.cpp
  src/deck.cpp
  src/run_keywords.cpp
  src/de_keywords.cpp
  src/fem_keywords.cpp
  src/fem_discrete.cpp
  src/fem_build.cpp
  src/stl_reader.cpp
  src/stl_keyword.cpp
  src/coupling_keywords.cpp
  src/source_keywords.cpp
  src/bond_keywords.cpp
  src/lab_keywords.cpp
  src/csv_file.cpp
  src/glstat.cpp
  src/rbforc.cpp
  src/rcforc.cpp
  src/measure_csv.cpp
  src/specimen.cpp
  src/states_h5.cpp
  src/checkpoint.cpp
  src/summary.cpp
  src/run_case.cpp
  src/output_files.cpp
)
add_library(demfem::io ALIAS demfem_io)
target_include_directories(demfem_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(demfem_io PUBLIC demfem::world demfem::core demfem::fem demfem::coupling PRIVATE HDF5::HDF5)
target_compile_definitions(demfem_io PRIVATE DEMFEM_VERSION_STRING="${PROJECT_VERSION}")
demfem_warnings(demfem_io)
