add_library(vaup_study STATIC
  trial_batch.cpp)
target_link_libraries(vaup_study PUBLIC vaup_agents TBB::tbb nlohmann_json::nlohmann_json)
