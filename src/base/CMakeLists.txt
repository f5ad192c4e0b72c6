# What every layer uses: the id tables, files written whole or not at all, what vaup may
# replace or remove, shell quoting, the text a document can hold, SHA-256, JSON text read with
# its errors placed.
add_library(vaup_base STATIC atomic_file.cpp owned_file.cpp shell_quote.cpp sha256.cpp
                             text_check.cpp)
target_include_directories(vaup_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vaup_base PUBLIC fmt::fmt nlohmann_json::nlohmann_json PkgConfig::NETTLE)
