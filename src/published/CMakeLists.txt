# The thesis's published tables: parsed once from its text, kept as JSON in
# experiments/published/, read by the verification and the report.
add_library(vaup_published STATIC
  thesis_parser.cpp
  published_files.cpp
  raw_results.cpp)
target_link_libraries(vaup_published PUBLIC vaup_study vaup_planning
                                            nlohmann_json::nlohmann_json fmt::fmt)
vaup_build_fast(vaup_published PCH vaup_pch UPPER)
