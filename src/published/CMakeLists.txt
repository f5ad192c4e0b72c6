# The thesis's published tables: parsed once from its text, kept as JSON in
# experiments/published/, read by the verification and the report.
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
add_library(vaup_published STATIC
  thesis_parser.cpp
  published_files.cpp
  sha256.cpp)
target_link_libraries(vaup_published PUBLIC vaup_study vaup_planning PkgConfig::NETTLE
                                            nlohmann_json::nlohmann_json fmt::fmt)
