# One file per command; every cli/*.cpp belongs to the executable.
file(GLOB VAUP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vaup ${VAUP_CLI_SOURCES})
target_link_libraries(vaup PRIVATE vaup_study vaup_dataset vaup_published vaup_verify vaup_report vaup_ablation vaup_plan CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# The binary lands in build/src/ where the Makefile, the tests and the README expect it.
set_target_properties(vaup PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src)

# Where vaup finds what it ships (paths.hpp): installed, <bindir>/<this>; in the build tree, the
# source tree. Only paths.cpp sees these, so the other files compile alike in every tree.
file(RELATIVE_PATH VAUP_SHARE_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/vaup)
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/paths.cpp
  PROPERTIES COMPILE_DEFINITIONS
             "VAUP_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";VAUP_BUILD_BIN_DIR=\"${PROJECT_BINARY_DIR}/src\";VAUP_SHARE_FROM_BIN=\"${VAUP_SHARE_FROM_BIN}\"")
