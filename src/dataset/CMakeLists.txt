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
  verification.cpp
  manifest.cpp
  claims.cpp
  differences.cpp
  extensions.cpp
  dataset.cpp
  collect.cpp
  reference_evidence.cpp)
target_link_libraries(vaup_dataset PUBLIC vaup_study vaup_ablation nlohmann_json::nlohmann_json
                                          fmt::fmt)
