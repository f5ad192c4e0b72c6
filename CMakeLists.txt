cmake_minimum_required(VERSION 3.25)
project(vaup VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Results must be bit-identical across machines of this kind: no fused
# multiply-add contraction and no -march=native in results builds.
option(VAUP_WERROR "Treat warnings as errors" ON)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off)
if(VAUP_WERROR)
  add_compile_options(-Werror)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3")

# `make fuzz`: a separate build (build-fuzz, clang) of the libFuzzer targets in tests/fuzz. All
# code is compiled with coverage for libFuzzer and with AddressSanitizer and UBSan, every
# finding fatal. Off by default; the normal build does not change.
option(VAUP_FUZZ "Build the libFuzzer targets (clang) instead of vaup and its tests" OFF)
if(VAUP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VAUP_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++), not "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  # A sanitizer build, not a results build: -O1, as libFuzzer's documentation advises, keeps
  # the stacks readable and compiles the training loops in a fraction of -O3's time.
  set(CMAKE_CXX_FLAGS_RELEASE "-O1")
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
# The report's animated episodes (Debian libgif-dev).
pkg_check_modules(GIF REQUIRED IMPORTED_TARGET libgif)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)

include(GNUInstallDirs)
include(cmake/vaup_build_speed.cmake)
add_subdirectory(src)

# `cmake --install build --prefix P`: the binary, and what it reads (cli/paths.hpp) in
# P/share/vaup laid out as in this tree, the man page, the bash completion and the docs. The
# install test (tests/install_test.sh) runs the installed vaup from an unrelated directory.
if(NOT VAUP_FUZZ)
  set(VAUP_SHARE_DEST ${CMAKE_INSTALL_DATADIR}/vaup)
  install(TARGETS vaup RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY templates/ DESTINATION ${VAUP_SHARE_DEST}/templates
          FILES_MATCHING PATTERN "*.mustache")
  # The suites, the published tables and the reference runs; not the Python harnesses.
  install(DIRECTORY experiments/ DESTINATION ${VAUP_SHARE_DEST}/experiments
          FILES_MATCHING PATTERN "*.json")
  install(FILES tests/data/env_traces.json DESTINATION ${VAUP_SHARE_DEST}/tests/data)
  install(DIRECTORY tests/data/reference_trials DESTINATION ${VAUP_SHARE_DEST}/tests/data
          FILES_MATCHING PATTERN "*.json")
  install(FILES ${PROJECT_BINARY_DIR}/share/man/man1/vaup.1
          DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${PROJECT_BINARY_DIR}/share/bash-completion/completions/vaup
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  # The front door, the licence and what derives from which upstream work, the history, and the
  # handbook (docs/, whose links into it are relative, so they hold in the installed copy).
  install(FILES README.md CITATION.cff LICENSE NOTICE CHANGELOG.md
          DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
  # The raw results' layout and licence, where the handbook's relative link finds it.
  install(FILES experiments/published/raw/README.md
          DESTINATION ${CMAKE_INSTALL_DOCDIR}/experiments/published/raw)
  # The dataset's codebook beside the docs, as report/data/README.md in this tree.
  install(FILES report/data/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/data)
endif()

enable_testing()
if(VAUP_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(tests)
endif()
