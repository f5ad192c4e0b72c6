add_library(vaup_mdp STATIC
  tabular_model.cpp
  replay.cpp)
target_link_libraries(vaup_mdp PUBLIC vaup_gridworld)
