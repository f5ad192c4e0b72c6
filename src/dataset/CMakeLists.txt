# The codebook, embedded so every dataset directory `vaup run` writes gets it (codebook.hpp);
# editing it reconfigures.
set(VAUP_CODEBOOK_SOURCE ${PROJECT_SOURCE_DIR}/report/data/README.md)
file(READ ${VAUP_CODEBOOK_SOURCE} VAUP_CODEBOOK_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VAUP_CODEBOOK_SOURCE})
configure_file(codebook.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/codebook.cpp @ONLY)

# The dataset's files, one record type and one to_json/from_json pair per file, and the
# collection of the dataset from a unit store.
add_library(vaup_dataset STATIC
  json_io.cpp
  format.cpp
  csv.cpp
  unit_settings.cpp
  ids.cpp
  counts.cpp
  performance.cpp
  ablation.cpp
  provenance.cpp
  transcription.cpp
  trial_comparison.cpp
  verification.cpp
  manifest.cpp
  claims.cpp
  differences.cpp
  extensions.cpp
  replicates.cpp
  dataset.cpp
  collect.cpp
  reference_evidence.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/codebook.cpp)
target_link_libraries(vaup_dataset PUBLIC vaup_study vaup_ablation vaup_plan nlohmann_json::nlohmann_json
                                          fmt::fmt)
vaup_build_fast(vaup_dataset PCH vaup_pch UPPER)
