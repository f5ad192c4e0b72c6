# Helpers below every layer: the id tables and files written whole or not at all.
add_library(vaup_base STATIC atomic_file.cpp)
target_include_directories(vaup_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vaup_base PUBLIC fmt::fmt)
