add_library(vaup_report STATIC
  published_tables.cpp
  sha256.cpp
  statistics.cpp)
target_link_libraries(vaup_report PUBLIC vaup_study nlohmann_json::nlohmann_json fmt::fmt)
