# One file per kind of figure and per drawing concern; every figures/*.cpp is part of the library.
file(GLOB VAUP_FIGURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vaup_figures STATIC ${VAUP_FIGURE_SOURCES})
target_link_libraries(vaup_figures PUBLIC vaup_gridworld PkgConfig::CAIRO PkgConfig::PANGOCAIRO
                                          PkgConfig::GIF fmt::fmt)
# Compiled as before, each file on its own without the shared precompiled header: each figure
# file keeps its own layout constants (kLeft, kRight, ...), and with the header g++ 12 warns
# falsely (-Warray-bounds, -Wmaybe-uninitialized) on the legends' strings.
