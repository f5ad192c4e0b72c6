add_library(vaup_agents STATIC
  isa.cpp
  penalty.cpp
  train_spec.cpp
  trainer.cpp
  # The training loops, a few action counts a file (agents/trainer_loops.hpp): small units that
  # compile in parallel.
  trainer_loops_4.cpp
  trainer_loops_5.cpp
  trainer_loops_8_9.cpp
  trainer_loops_12_13.cpp
  trainer_loops_16_17.cpp)
target_link_libraries(vaup_agents PUBLIC vaup_mdp fmt::fmt)
add_subdirectory(planning)
