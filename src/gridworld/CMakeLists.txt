add_library(vaup_gridworld STATIC
  board.cpp
  level.cpp
  options.cpp
  damage.cpp
  correction.cpp
  offset.cpp
  interference.cpp
  registry.cpp
  trajectory.cpp
  frame.cpp)
target_include_directories(vaup_gridworld PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vaup_gridworld PUBLIC PkgConfig::CAIRO)
