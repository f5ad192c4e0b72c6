# The fuzz targets (tests/fuzz/*_fuzz.cpp), built two ways:
# - with -DVAUP_FUZZ=ON (clang, `make fuzz`): libFuzzer executables fuzz_<name>, the whole
#   code instrumented with ASan and UBSan (set in the top-level CMakeLists);
# - in the normal build: replay_<name>, the same target fed each committed regression input
#   and seed once (replay_main.cpp), as the ctest test fuzz_regressions_<name>.
set(VAUP_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(vaup_fuzz_target name)
  if(VAUP_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${name}_fuzz.cpp ${ARGN})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz ${target})
  else()
    set(target replay_${name})
    add_executable(${target} replay_main.cpp ${name}_fuzz.cpp ${ARGN})
    add_test(NAME fuzz_regressions_${name}
             COMMAND ${target} ${VAUP_FUZZ_DIR}/regressions/${name} ${VAUP_FUZZ_DIR}/corpus/${name})
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE ${VAUP_FUZZ_LIBS} fmt::fmt nlohmann_json::nlohmann_json)
endfunction()

if(VAUP_FUZZ)
  add_custom_target(fuzz)
endif()
set(VAUP_FUZZ_LIBS vaup_ablation)
vaup_fuzz_target(suite_config)
set(VAUP_FUZZ_LIBS vaup_study)
vaup_fuzz_target(unit_file)
# The parser is part of the vaup executable (cli layer), so its one source is compiled in.
set(VAUP_FUZZ_LIBS vaup_gridworld)
vaup_fuzz_target(action_list ${PROJECT_SOURCE_DIR}/src/cli/action_list.cpp)
