# Header-only helpers below every layer: the id tables, JSON text read with its errors placed.
add_library(vaup_base INTERFACE)
target_include_directories(vaup_base INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vaup_base INTERFACE fmt::fmt nlohmann_json::nlohmann_json)
