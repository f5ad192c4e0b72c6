add_library(vaup_study STATIC
  trial_batch.cpp
  suite_config.cpp
  unit.cpp
  unit_result.cpp
  shard.cpp
  result_store.cpp
  progress.cpp
  scheduler.cpp
  curve_statistics.cpp
  stored_curves.cpp
  forked_pool.cpp
  shared_streams.cpp)
target_link_libraries(vaup_study PUBLIC vaup_agents TBB::tbb nlohmann_json::nlohmann_json)
add_subdirectory(ablation)
add_subdirectory(plan)
