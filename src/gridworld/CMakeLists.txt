# The engine, and the levels as their own library: each level registers itself from its file
# (VAUP_REGISTER_LEVEL), so every file of levels/ is linked whole into whatever uses the
# gridworld. A new level is a new file there: no list to edit. The engine draws nothing (no
# Cairo): a frame is cells of colours (frame.hpp), drawn by report/figures.
add_library(vaup_gridworld_core STATIC
  action.cpp
  board.cpp
  level.cpp
  outcome.cpp
  registry.cpp
  trajectory.cpp
  frame.cpp)
target_include_directories(vaup_gridworld_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vaup_gridworld_core PUBLIC vaup_base fmt::fmt)

file(GLOB VAUP_LEVEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/levels/*.cpp)
add_library(vaup_levels STATIC ${VAUP_LEVEL_SOURCES})
target_link_libraries(vaup_levels PUBLIC vaup_gridworld_core)

add_library(vaup_gridworld INTERFACE)
target_link_libraries(vaup_gridworld INTERFACE vaup_gridworld_core
                                               "$<LINK_LIBRARY:WHOLE_ARCHIVE,vaup_levels>")
