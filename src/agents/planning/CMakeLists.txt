add_library(vaup_planning STATIC
  attainable_q.cpp
  state_indicators.cpp
  planner.cpp
  planner_id.cpp)
target_link_libraries(vaup_planning PUBLIC vaup_agents)
