add_library(vaup_ablation STATIC
  published.cpp
  episode.cpp
  ablation.cpp
  ablation_unit.cpp
  ablation_seeds.cpp
  trial_exact.cpp)
target_link_libraries(vaup_ablation PUBLIC vaup_study vaup_planning)
