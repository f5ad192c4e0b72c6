add_library(vaup_ablation STATIC
  published.cpp
  episode.cpp
  ablation.cpp
  ablation_unit.cpp
  ablation_seeds.cpp)
target_link_libraries(vaup_ablation PUBLIC vaup_study vaup_planning)
