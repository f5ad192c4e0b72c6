# Rendering only: the report model from the dataset and the published tables, figures,
# templates, LaTeX.
# What `make report` runs, from the Makefile (make_report_steps.cmake).
set(VAUP_MAKEFILE ${PROJECT_SOURCE_DIR}/Makefile)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VAUP_MAKEFILE})
include(${CMAKE_CURRENT_SOURCE_DIR}/make_report_steps.cmake)
configure_file(make_report_steps.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/make_report_steps.cpp @ONLY)
add_library(vaup_report STATIC
  text_escape.cpp
  report_dataset.cpp
  report_index.cpp
  report_front.cpp
  report_results.cpp
  report_appendix.cpp
  report_frames.cpp
  episode_replay.cpp
  report_model.cpp
  figure_job.cpp
  template_renderer.cpp
  markdown_toc.cpp
  markdown_links.cpp
  latex_build.cpp
  report_writer.cpp
  report_raw_data.cpp
  trial_band.cpp
  report_streams.cpp
  report_verdicts.cpp
  report_claims.cpp
  report_differences.cpp
  report_article.cpp
  software.cpp
  report_extensions.cpp
  report_extensions_shared.cpp
  report_extensions_randn.cpp
  report_extensions_actions.cpp
  report_extensions_rand.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/make_report_steps.cpp)
target_link_libraries(vaup_report PUBLIC vaup_dataset vaup_published vaup_figures
                                         nlohmann_json::nlohmann_json fmt::fmt)
vaup_build_fast(vaup_report PCH vaup_pch UPPER)
