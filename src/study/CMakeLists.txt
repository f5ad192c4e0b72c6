# The rooms of the study layer, each a folder: config/ (what a suite asks for and the units it
# makes), trials/ (a unit's trials), store/ (the stored results and their staleness), schedule/
# (what runs when, shown and sharded), statistics/ (of stored curves and rows), ablation/ and
# plan/; tests/layers_test.sh holds their order.
# The code fingerprint: a hash of the sources that determine a unit's results, computed by the
# build, never by hand. Hashed: base, gridworld (levels/ too), mdp and agents (planning/ too),
# whole; of study the trial code only — what turns a unit into trials and its stored result
# (trial_batch, unit, unit_result, sweep_param, forked_pool; scheduler too, which picks the
# trial runner and sets up the seeds and shared streams of a unit) and what computes an ablation
# table (ablation/ but for trial_exact, which checks fixtures) — and the compiler with its
# flags. Not hashed: how work is stored, planned, shown or sharded (result_store, staleness,
# progress, shard, plan/, suite_config, ...). A changed fingerprint makes `vaup run`
# sample the stored units (store/staleness.hpp).
set(VAUP_SRC ${PROJECT_SOURCE_DIR}/src)
file(GLOB_RECURSE VAUP_RESULT_SOURCES CONFIGURE_DEPENDS
     ${VAUP_SRC}/base/*.hpp ${VAUP_SRC}/base/*.cpp
     ${VAUP_SRC}/gridworld/*.hpp ${VAUP_SRC}/gridworld/*.cpp
     ${VAUP_SRC}/mdp/*.hpp ${VAUP_SRC}/mdp/*.cpp
     ${VAUP_SRC}/agents/*.hpp ${VAUP_SRC}/agents/*.cpp
     ${VAUP_SRC}/study/ablation/*.hpp ${VAUP_SRC}/study/ablation/*.cpp)
list(FILTER VAUP_RESULT_SOURCES EXCLUDE REGEX "/study/ablation/trial_exact\\.(hpp|cpp)$")
foreach(f trials/trial_batch.hpp trials/trial_batch.cpp config/unit.hpp config/unit.cpp
          store/unit_result.hpp store/unit_result.cpp config/sweep_param.hpp trials/forked_pool.hpp
          trials/forked_pool.cpp config/ablation_table.hpp schedule/scheduler.hpp
          schedule/scheduler.cpp)
  list(APPEND VAUP_RESULT_SOURCES ${VAUP_SRC}/study/${f})
endforeach()
list(SORT VAUP_RESULT_SOURCES)
set(VAUP_FINGERPRINT_LIST "")
foreach(f IN LISTS VAUP_RESULT_SOURCES)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
  string(APPEND VAUP_FINGERPRINT_LIST "${rel}\n")
endforeach()
string(TOUPPER "${CMAKE_BUILD_TYPE}" VAUP_BUILD_TYPE)
get_directory_property(VAUP_COMPILE_OPTIONS COMPILE_OPTIONS)
string(APPEND VAUP_FINGERPRINT_LIST
       "flags: ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} "
       "${CMAKE_CXX_FLAGS_${VAUP_BUILD_TYPE}} ${VAUP_COMPILE_OPTIONS}\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/code_fingerprint_inputs.txt
     CONTENT "${VAUP_FINGERPRINT_LIST}")
set(VAUP_FINGERPRINT_CPP ${CMAKE_CURRENT_BINARY_DIR}/code_fingerprint_value.cpp)
add_custom_command(
  OUTPUT ${VAUP_FINGERPRINT_CPP}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -DLIST=${CMAKE_CURRENT_BINARY_DIR}/code_fingerprint_inputs.txt
          -DOUT=${VAUP_FINGERPRINT_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/code_fingerprint.cmake
  DEPENDS ${VAUP_RESULT_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/code_fingerprint_inputs.txt
          ${CMAKE_CURRENT_SOURCE_DIR}/code_fingerprint.cmake
  COMMENT "Fingerprinting the code that determines results"
  VERBATIM)

# The build info (build_info.hpp): regenerated before every build, rewritten only when the
# version, the commit or the dirty state changed. Not among the fingerprinted sources.
find_package(Git QUIET)
set(VAUP_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info_value.cpp)
add_custom_target(vaup_build_info
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${VAUP_BUILD_INFO_CPP}
          -DVERSION=${PROJECT_VERSION} -DGIT=${GIT_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${VAUP_BUILD_INFO_CPP}
  COMMENT "Recording the version and git commit of the build"
  VERBATIM)

add_library(vaup_study STATIC
  trials/trial_batch.cpp
  config/suite_config.cpp
  config/config_override.cpp
  config/unit.cpp
  store/unit_result.cpp
  schedule/shard.cpp
  store/result_store.cpp
  store/store_snapshot.cpp
  store/store_lock.cpp
  store/staleness.cpp
  schedule/progress.cpp
  schedule/scheduler.cpp
  statistics/curve_statistics.cpp
  store/stored_curves.cpp
  trials/forked_pool.cpp
  statistics/shared_streams.cpp
  build_info.cpp
  store/force_marker.cpp
  store/store_gc.cpp
  store/store_survey.cpp
  ${VAUP_BUILD_INFO_CPP}
  ${VAUP_FINGERPRINT_CPP})
add_dependencies(vaup_study vaup_build_info)
target_link_libraries(vaup_study PUBLIC vaup_agents TBB::tbb nlohmann_json::nlohmann_json)
add_subdirectory(ablation)
add_subdirectory(plan)
# Unity batches only: the shared precompiled header is compiled for the upper layers' -O1.
vaup_build_fast(vaup_study)
# The files that turn a unit into trials are compiled exactly as the layers below them: each on
# its own, without the shared precompiled header.
set_source_files_properties(trials/trial_batch.cpp config/unit.cpp store/unit_result.cpp
                            trials/forked_pool.cpp schedule/scheduler.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
