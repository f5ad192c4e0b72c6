# Rendering only: the report model from the dataset and the published tables, figures,
# templates, LaTeX.
# What `make report` runs, from the Makefile (make_report_steps.cmake).
set(VAUP_MAKEFILE ${PROJECT_SOURCE_DIR}/Makefile)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VAUP_MAKEFILE})
include(${CMAKE_CURRENT_SOURCE_DIR}/make_report_steps.cmake)
configure_file(make_report_steps.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/make_report_steps.cpp @ONLY)
# Every report/*.cpp belongs to the library (figures/ is its own, below).
file(GLOB VAUP_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vaup_report STATIC ${VAUP_REPORT_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/make_report_steps.cpp)
target_link_libraries(vaup_report PUBLIC vaup_dataset vaup_published vaup_figures
                                         nlohmann_json::nlohmann_json fmt::fmt)
vaup_build_fast(vaup_report PCH vaup_pch UPPER)
