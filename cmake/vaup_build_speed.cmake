# What makes a clean build cheaper without changing what it builds (docs/performance.md, "Build
# cost"; `make build-cost` prints where the time goes):
#
# - Precompiled headers. nlohmann/json, fmt and the standard library's containers and
#   <filesystem> are parsed once for all libraries of the study layer and above (vaup_pch), once
#   for the tests (with Boost.Test, vaup_test_pch) and once for the command line (with CLI11),
#   instead of once in every file. The layers that compute results (base, gridworld, mdp,
#   agents) are compiled exactly as before, without them.
# - Unity batches. The files of those libraries and of each test program are compiled a few at a
#   time as one unit, so the JSON and formatting code they all instantiate is generated and
#   optimised once a batch rather than once a file.
# - -O1 for the layers that only read, judge and show results (dataset, published, verify,
#   report, the command line): most of their compile time is g++ optimising the JSON and
#   formatting code they instantiate, which -O3 does not make faster where it matters. Their
#   floating-point arithmetic is the same at any level (-ffp-contract=off, no -ffast-math);
#   `make report` from an empty store writes the same bytes.
# - ccache, when it is installed (never required).
#
# Each is an option, on by default: -DVAUP_PCH=OFF, -DVAUP_UNITY=OFF, -DVAUP_CCACHE=OFF, and
# -DVAUP_UPPER_OPTIMIZE=-O3 to compile the upper layers as the rest.
option(VAUP_PCH "Precompile the third-party headers once per kind of target" ON)
option(VAUP_UNITY "Compile the files of the study layer and above, and of each test, in batches" ON)
option(VAUP_CCACHE "Compile through ccache when it is installed" ON)
set(VAUP_UPPER_OPTIMIZE -O1 CACHE STRING "Optimisation of the layers above study")
set(VAUP_UNITY_BATCH 16 CACHE STRING "Files in one unity batch (VAUP_UNITY)")

if(VAUP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(VAUP_CCACHE_PROGRAM ccache)
  if(VAUP_CCACHE_PROGRAM)
    # ccache caches the users of a precompiled header only with these sloppiness settings.
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env
        "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
        ${VAUP_CCACHE_PROGRAM})
  endif()
endif()

# The headers of vaup_pch: what most files of the upper layers include.
set(VAUP_PCH_HEADERS
    <algorithm> <array> <cstddef> <cstdint> <filesystem> <functional> <map> <memory>
    <optional> <set> <stdexcept> <string> <string_view> <utility> <variant> <vector>
    <fmt/format.h> <nlohmann/json.hpp>)

# vaup_build_fast(target [PCH pch] [NO_UNITY] [UPPER]): gives `target` the shared precompiled header
# `pch` (vaup_pch or vaup_test_pch) and, unless NO_UNITY, the unity batches (for files whose
# file-local names would clash in one batch); does nothing for an option that is off.
#
# A precompiled header is used only where it was compiled with the same predefined macros. The
# report's libraries get -pthread (which defines _REENTRANT) from Pango's pkg-config flags, so
# the shared headers are compiled with -pthread and so is every target that uses them; for g++,
# which defines _GNU_SOURCE, glibc's headers are the same with it or without.
# UPPER compiles it at VAUP_UPPER_OPTIMIZE; vaup_pch is compiled so, as a precompiled header
# carries its optimisation level to the files that use it.
function(vaup_build_fast target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_UNITY;UPPER" "PCH" "")
  if(arg_UPPER)
    target_compile_options(${target} PRIVATE ${VAUP_UPPER_OPTIMIZE})
  endif()
  if(VAUP_PCH AND arg_PCH)
    target_precompile_headers(${target} REUSE_FROM ${arg_PCH})
    target_compile_options(${target} PRIVATE -pthread)
  endif()
  if(VAUP_UNITY AND NOT arg_NO_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                                               UNITY_BUILD_BATCH_SIZE ${VAUP_UNITY_BATCH})
  endif()
endfunction()
