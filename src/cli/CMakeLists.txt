# One file per command; every cli/*.cpp belongs to the executable.
file(GLOB VAUP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vaup ${VAUP_CLI_SOURCES})
target_link_libraries(vaup PRIVATE vaup_study vaup_dataset vaup_published vaup_verify vaup_report vaup_ablation vaup_plan CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# The binary lands in build/src/ where the Makefile, the tests and the README expect it.
set_target_properties(vaup PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src)
# Its own precompiled header, with CLI11, and unity batches (cmake/vaup_build_speed.cmake).
if(VAUP_PCH)
  target_precompile_headers(vaup PRIVATE ${VAUP_PCH_HEADERS} <CLI/CLI.hpp>)
endif()
vaup_build_fast(vaup UPPER)

# Where vaup finds what it ships (paths.hpp): installed, <bindir>/<this>; in the build tree, the
# source tree. Only paths.cpp sees these, so the other files compile alike in every tree.
file(RELATIVE_PATH VAUP_SHARE_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/vaup)
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/paths.cpp
  PROPERTIES COMPILE_DEFINITIONS
             "VAUP_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";VAUP_BUILD_BIN_DIR=\"${PROJECT_BINARY_DIR}/src\";VAUP_SHARE_FROM_BIN=\"${VAUP_SHARE_FROM_BIN}\""
             SKIP_UNITY_BUILD_INCLUSION ON)

# Made by the build from the binary itself, installed by the top-level install rules: the bash
# completion (`vaup completion bash`) and the man page (help2man over every command's --help,
# cmake/vaup_manpage.cmake). help2man is given the project version (the same `vaup --version`
# prints first), so the man page does not change with each commit.
# Not in the fuzz build (which only needs the libraries).
if(NOT VAUP_FUZZ)
  find_program(VAUP_HELP2MAN help2man)
  if(NOT VAUP_HELP2MAN)
    message(FATAL_ERROR "help2man not found (the man page is made with it): apt-get install help2man, "
                        "or `make deps`")
  endif()
  set(VAUP_COMPLETION ${PROJECT_BINARY_DIR}/share/bash-completion/completions/vaup)
  set(VAUP_MANPAGE ${PROJECT_BINARY_DIR}/share/man/man1/vaup.1)
  add_custom_command(
    OUTPUT ${VAUP_COMPLETION}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/bash-completion/completions
    COMMAND sh -c "\"$0\" completion bash > \"$1\"" $<TARGET_FILE:vaup> ${VAUP_COMPLETION}
    DEPENDS vaup
    COMMENT "bash completion of vaup"
    VERBATIM)
  add_custom_command(
    OUTPUT ${VAUP_MANPAGE}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/man/man1
    COMMAND ${CMAKE_COMMAND} -DVAUP=$<TARGET_FILE:vaup> -DVERSION=${PROJECT_VERSION}
            -DINCLUDE=${PROJECT_BINARY_DIR}/share/man/vaup.h2m -DOUT=${VAUP_MANPAGE}
            -P ${PROJECT_SOURCE_DIR}/cmake/vaup_manpage.cmake
    DEPENDS vaup ${PROJECT_SOURCE_DIR}/cmake/vaup_manpage.cmake
            ${PROJECT_SOURCE_DIR}/cmake/vaup.h2m.in
    COMMENT "man page of vaup (help2man)"
    VERBATIM)
  add_custom_target(vaup_docs ALL DEPENDS ${VAUP_COMPLETION} ${VAUP_MANPAGE})
endif()
