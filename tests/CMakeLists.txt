# One Boost.Test executable per layer; ctest runs each test case on its own.
set(VAUP_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Boost.Test's main (test_main.cpp), compiled once for every test executable instead of once each.
add_library(vaup_test_main OBJECT test_main.cpp)
target_link_libraries(vaup_test_main PRIVATE Boost::unit_test_framework fmt::fmt)
target_compile_definitions(vaup_test_main PRIVATE BOOST_TEST_DYN_LINK)
# The tests' own files are compiled at -O1: they drive the libraries, which keep the results
# build's -O3, and g++ 12's -O3 inlining of std::string raises false -Wstringop-overflow and
# -Warray-bounds warnings in them. Their floating-point arithmetic is the same at any level
# (-ffp-contract=off, no -ffast-math).
set(VAUP_TEST_OPTIMIZE -O1)
# The precompiled header every test program shares: Boost.Test with vaup_pch's headers
# (cmake/vaup_build_speed.cmake). test_main.cpp defines BOOST_TEST_MODULE before it includes
# Boost.Test, so it is compiled without.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/vaup_test_pch.cpp CONTENT "")
add_library(vaup_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/vaup_test_pch.cpp)
target_link_libraries(vaup_test_pch PRIVATE Boost::unit_test_framework fmt::fmt
                                            nlohmann_json::nlohmann_json)
target_compile_definitions(vaup_test_pch PRIVATE BOOST_TEST_DYN_LINK)
target_compile_options(vaup_test_pch PRIVATE -pthread ${VAUP_TEST_OPTIMIZE})
if(VAUP_PCH)
  target_precompile_headers(vaup_test_pch PRIVATE ${VAUP_PCH_HEADERS} <boost/test/unit_test.hpp>)
endif()

function(vaup_test name)
  add_executable(${name} $<TARGET_OBJECTS:vaup_test_main> ${ARGN})
  target_link_libraries(${name} PRIVATE ${VAUP_TEST_LIBS} Boost::unit_test_framework
                                        nlohmann_json::nlohmann_json fmt::fmt)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                             VAUP_TEST_DATA="${VAUP_TEST_DATA}"
                             VAUP_BINARY="$<TARGET_FILE:vaup>")
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite --report_level=short)
  target_compile_options(${name} PRIVATE ${VAUP_TEST_OPTIMIZE})
  vaup_build_fast(${name} PCH vaup_test_pch)
endfunction()

set(VAUP_TEST_LIBS vaup_mdp)
vaup_test(gridworld_tests gridworld_traces_test.cpp gridworld_rules_test.cpp gridworld_frame_test.cpp
          gridworld_action_sets_test.cpp)
vaup_test(mdp_tests mdp_model_test.cpp)
set(VAUP_TEST_LIBS vaup_study)
vaup_test(agents_tests agents_penalty_test.cpp agents_training_test.cpp)
vaup_test(study_tests study_test.cpp store_test.cpp config_override_test.cpp json_text_test.cpp)
target_compile_definitions(
  study_tests PRIVATE
  VAUP_CODE_FINGERPRINT_INPUTS="${PROJECT_BINARY_DIR}/src/study/code_fingerprint_inputs.txt")
set(VAUP_TEST_LIBS vaup_ablation)
vaup_test(ablation_tests ablation_test.cpp ablation_store_test.cpp)
set(VAUP_TEST_LIBS vaup_dataset)
vaup_test(dataset_tests dataset_test.cpp)
# The codebook as derived from the field tables' column and key entries, and report/data/README.md
# as that text.
vaup_test(codebook_tests codebook_test.cpp)
target_compile_definitions(codebook_tests PRIVATE VAUP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(VAUP_TEST_LIBS vaup_published)
vaup_test(published_tests published_test.cpp)
set(VAUP_TEST_LIBS vaup_verify)
vaup_test(verify_tests verify_statistics_test.cpp verify_equivalence_test.cpp verify_judge_tables_test.cpp
           verify_extensions_test.cpp raw_results_test.cpp)
set(VAUP_TEST_LIBS vaup_plan)
vaup_test(plan_tests plan_test.cpp suite_plan_test.cpp)
# The mapping of bad input to a usage error (cli/usage_error.hpp, header only).
set(VAUP_TEST_LIBS vaup_study)
vaup_test(usage_error_tests usage_error_test.cpp)
# The thesis's claims and the text-versus-code switches: statistics, claims.json, the section.
set(VAUP_TEST_LIBS vaup_verify vaup_report)
vaup_test(claims_tests claims_test.cpp claims_data_test.cpp)
set(VAUP_TEST_LIBS vaup_report)
vaup_test(report_render_tests report_render_test.cpp)
set(VAUP_TEST_LIBS vaup_figures)
vaup_test(figures_tests figures_test.cpp frame_png_test.cpp)
set(VAUP_TEST_LIBS vaup_dataset)
vaup_test(cli_tests cli_test.cpp store_cli_test.cpp cli_polish_test.cpp extensions_cli_test.cpp
          replicates_cli_test.cpp)
add_dependencies(cli_tests vaup)
# Its files keep types of the same name (Run, in cli_run.hpp and store_cli_test.cpp): no unity.
set_target_properties(cli_tests PROPERTIES UNITY_BUILD OFF)
target_compile_definitions(cli_tests PRIVATE VAUP_VERSION="${PROJECT_VERSION}"
                                             VAUP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The build info script on its own: a git tree clean, dirty and after a commit; a tree outside git.
add_test(NAME build_info_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_info_test.sh ${CMAKE_COMMAND}
                 ${PROJECT_SOURCE_DIR}/src/study/build_info.cmake)
add_test(NAME layers_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh)
vaup_test(plan_cli_tests plan_cli_test.cpp)
add_dependencies(plan_cli_tests vaup)
# run --dry-run, status, gc, --set and list, through the binary.
vaup_test(script_cli_tests script_cli_test.cpp)
add_dependencies(script_cli_tests vaup)

# A real single-node Slurm (tools/slurm-cluster, as root): quick.json as an 8-task array equals a
# local run byte for byte, and a cancelled array resubmitted loses nothing. It runs its array
# tasks on both cores, so ctest gives it both.
add_test(NAME slurm_array_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:vaup>)
set_tests_properties(slurm_array_test PROPERTIES LABELS slurm PROCESSORS 2 TIMEOUT 900)
set(VAUP_TEST_LIBS vaup_ablation)
# The AVX2 and the portable training loops, bit for bit (state indicators need planning).
vaup_test(agents_isa_tests agents_isa_test.cpp)
# The cases that need what not every machine has are disabled in their suites' own runs and run
# here by name, each skipped (exit 77, shown as skipped) where it cannot run: the AVX2 against
# the portable loops (without AVX2 both runs would take the portable path), the PDF (TeX Live),
# and the re-extraction of the published tables from the thesis text (VAUP_THESIS_TEXT names it;
# the repository ships what was read from it, not the text).
set(VAUP_SKIP_UNLESS ${CMAKE_CURRENT_SOURCE_DIR}/skip_unless.sh)
add_test(NAME agents_isa_avx2
         COMMAND ${VAUP_SKIP_UNLESS} "grep -qw avx2 /proc/cpuinfo" "this CPU has no AVX2"
                 $<TARGET_FILE:agents_isa_tests> --log_level=test_suite --report_level=short
                 "--run_test=isa/avx2_and_portable_loops_give_the_same_bits,larger_action_sets_give_the_same_bits_on_both_paths,state_indicator_clipping_is_the_same_on_both_paths")
add_test(NAME report_pdf
         COMMAND ${VAUP_SKIP_UNLESS} "command -v latexmk && command -v pdflatex"
                 "latexmk or pdflatex is not installed (make test and make report install them)"
                 $<TARGET_FILE:report_render_tests> --log_level=test_suite --report_level=short
                 --run_test=report_render/the_pdf_builds_and_is_the_same_bytes_twice)
add_test(NAME published_reextraction
         COMMAND ${VAUP_SKIP_UNLESS} "test -n \"\$VAUP_THESIS_TEXT\""
                 "set VAUP_THESIS_TEXT to the thesis text to re-extract experiments/published/ from it"
                 $<TARGET_FILE:published_tests> --log_level=test_suite --report_level=short
                 --run_test=published_tables/reextraction_equals_the_committed_files)
set_tests_properties(agents_isa_avx2 report_pdf published_reextraction
                     PROPERTIES SKIP_RETURN_CODE 77)
vaup_test(reference_tests reference_trials_test.cpp forked_pool_test.cpp)
# The reference harnesses themselves, when a reference export is at hand (skipped otherwise).
# Debian's python3 (where python3-numpy installs), not whatever python3 comes first on PATH.
find_program(VAUP_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(VAUP_SYSTEM_PYTHON3)
  add_test(NAME reference_harness
           COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference_harness_test.py
                   $<TARGET_FILE:vaup> ${PROJECT_SOURCE_DIR})
  set_tests_properties(reference_harness PROPERTIES SKIP_RETURN_CODE 77)
else()
  message(STATUS "reference_harness: no /usr/bin/python3, so no test of the reference harnesses")
endif()

# The rendered report as a reader meets it (tests/report_check.py): the committed dataset
# rendered twice into a temporary directory, then page box, LaTeX log, figure references,
# Markdown anchors and tables, byte-identical renders. Needs TeX Live, poppler-utils and python3,
# which `make test` installs (the Makefile's REPORT_PACKAGES); it fails, naming what is missing,
# where they are not.
add_test(NAME report_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_check.py $<TARGET_FILE:vaup>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(report_check PROPERTIES LABELS report TIMEOUT 600)
# The README's install section: `cmake --install` into a clean temporary prefix, the installed
# vaup run from an unrelated directory (shipped files, man page, bash completion).
add_test(NAME install_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_test PROPERTIES PROCESSORS 2)
# CITATION.cff against the CFF 1.2.0 rules it uses, and the build's version.
if(VAUP_SYSTEM_PYTHON3)
  add_test(NAME citation_test
           COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/citation_test.py
                   ${PROJECT_SOURCE_DIR}/CITATION.cff ${PROJECT_VERSION})
endif()
# The dataset as pandas/R users load it: a tiny seeded run read with Python's csv module, its
# columns, string ids and codebook (report/data/README.md), and verify on its custom sweep.
if(VAUP_SYSTEM_PYTHON3)
  add_test(NAME dataset_csv
           COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/dataset_csv_test.py
                   $<TARGET_FILE:vaup> ${PROJECT_SOURCE_DIR})
endif()

# verify --raw: the shipped raw results' transcription check, a planted error named, bad files.
if(VAUP_SYSTEM_PYTHON3)
  add_test(NAME verify_raw
           COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/verify_raw_test.py
                   $<TARGET_FILE:vaup> ${PROJECT_SOURCE_DIR})
endif()

# verify on units of other code than the published rows' (a regularised adv, the text's
# penalty): listed as not published, naming the setting; the rest judged.
if(VAUP_SYSTEM_PYTHON3)
  add_test(NAME verify_settings
           COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/verify_settings_test.py
                   $<TARGET_FILE:vaup> ${PROJECT_SOURCE_DIR})
endif()

# The committed chapter "Beyond the thesis" (report/data/extensions.json) against the committed
# dataset of its runs (report/data/extensions-full/): every run's and sweep's tallies.
if(VAUP_SYSTEM_PYTHON3)
  add_test(NAME extensions_dataset
           COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/extensions_dataset_test.py
                   ${PROJECT_SOURCE_DIR})
endif()

# The docs cannot drift (tests/docs_check.py): links and anchors of README.md and docs/, the
# runnable shell blocks and their shown output against this build, the command reference
# against --help, the config reference against the parser's keys, and no process words in the
# tree.
if(VAUP_SYSTEM_PYTHON3)
  add_test(NAME docs_check
           COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.py
                   $<TARGET_FILE:vaup> ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_check PROPERTIES TIMEOUT 900)
endif()

# Destructive operations and strings that leave vaup (label safety): files of the user's,
# links and hostile strings where gc, report and run work, each case its own test
# (tests/safety_test.py), and the quoting functions by destination (tests/safety_quoting_test.cpp).
set(VAUP_TEST_LIBS vaup_report)
vaup_test(safety_quoting_tests safety_quoting_test.cpp)
set_tests_properties(safety_quoting_tests PROPERTIES LABELS safety)
if(VAUP_SYSTEM_PYTHON3)
  foreach(case gc_links report_out run_data reproduce markdown control_characters tex unit_paths
               degenerate_values against_store status_temporary)
    add_test(NAME safety_${case}
             COMMAND ${VAUP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/safety_test.py
                     $<TARGET_FILE:vaup> ${PROJECT_SOURCE_DIR} ${case})
    set_tests_properties(safety_${case} PROPERTIES LABELS safety SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()
endif()

# The fuzz targets' regressions and seeds, replayed once in this build (tests/fuzz).
add_subdirectory(fuzz)

# Every vaup a test starts without naming a store uses the shared one (src/cli/paths.hpp, rule 4):
# for the tests, a cache of each test's own, emptied before every ctest run (so that nothing one
# run computed is found by the next), never the user's. The Boost.Test programs narrow it to
# one per process (test_main.cpp).
set(VAUP_TEST_CACHES "${CMAKE_CURRENT_BINARY_DIR}/shared-store-of-tests")
add_test(NAME shared_store_of_tests_emptied COMMAND ${CMAKE_COMMAND} -E rm -rf ${VAUP_TEST_CACHES})
set_tests_properties(shared_store_of_tests_emptied PROPERTIES FIXTURES_SETUP shared_store_of_tests)
# (The fuzz replays, in their own directory, read files and start no vaup.)
get_property(vaup_tests DIRECTORY PROPERTY TESTS)
foreach(t ${vaup_tests})
  if(NOT t STREQUAL "shared_store_of_tests_emptied")
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT_MODIFICATION
                 "XDG_CACHE_HOME=set:${VAUP_TEST_CACHES}/${t}" "VAUP_STORE=unset:")
    set_property(TEST ${t} APPEND PROPERTY FIXTURES_REQUIRED shared_store_of_tests)
  endif()
endforeach()
