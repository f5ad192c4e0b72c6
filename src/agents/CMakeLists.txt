add_library(vaup_agents STATIC
  isa.cpp
  penalty.cpp
  train_spec.cpp
  trainer.cpp)
target_link_libraries(vaup_agents PUBLIC vaup_mdp fmt::fmt)
add_subdirectory(planning)
