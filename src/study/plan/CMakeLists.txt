# The work of a run as a flat list (units and ablation seeds) with costs and shards: what
# `vaup plan` prints and what `vaup run --shard` and `vaup slurm` split.
add_library(vaup_plan STATIC plan.cpp plan_survey.cpp suite_plan.cpp)
target_link_libraries(vaup_plan PUBLIC vaup_ablation)
vaup_build_fast(vaup_plan PCH vaup_pch UPPER)
