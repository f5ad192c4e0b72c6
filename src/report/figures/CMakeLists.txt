# One file per kind of figure and per drawing concern; every figures/*.cpp is part of the library.
file(GLOB VAUP_FIGURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vaup_figures STATIC ${VAUP_FIGURE_SOURCES})
target_link_libraries(vaup_figures PUBLIC vaup_gridworld PkgConfig::CAIRO PkgConfig::PANGOCAIRO
                                          PkgConfig::GIF fmt::fmt)
