# What every layer uses: the id tables, files written whole or not at all, SHA-256, JSON
# text read with its errors placed.
add_library(vaup_base STATIC atomic_file.cpp sha256.cpp)
target_include_directories(vaup_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vaup_base PUBLIC fmt::fmt nlohmann_json::nlohmann_json PkgConfig::NETTLE)
