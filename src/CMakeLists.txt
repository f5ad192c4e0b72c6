# Layers, each depending only on the ones before it:
# gridworld -> mdp -> agents -> study -> report -> cli.
add_library(vaup_gridworld STATIC
  gridworld/board.cpp
  gridworld/level.cpp
  gridworld/options.cpp
  gridworld/damage.cpp
  gridworld/correction.cpp
  gridworld/offset.cpp
  gridworld/interference.cpp
  gridworld/registry.cpp
  gridworld/trajectory.cpp
  gridworld/frame.cpp)
target_include_directories(vaup_gridworld PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vaup_gridworld PUBLIC PkgConfig::CAIRO)

add_library(vaup_mdp STATIC
  mdp/tabular_model.cpp
  mdp/replay.cpp)
target_link_libraries(vaup_mdp PUBLIC vaup_gridworld)

add_library(vaup_agents STATIC
  agents/agent_id.cpp
  agents/profile.cpp
  agents/penalty.cpp
  agents/outcome.cpp
  agents/train_spec.cpp
  agents/trainer.cpp)
target_link_libraries(vaup_agents PUBLIC vaup_mdp fmt::fmt)

add_library(vaup_study STATIC
  study/trial_batch.cpp)
target_link_libraries(vaup_study PUBLIC vaup_agents TBB::tbb)

add_executable(vaup
  cli/main.cpp
  cli/trajectory_json.cpp
  cli/action_list.cpp
  cli/envs_command.cpp
  cli/replay_command.cpp
  cli/train_options.cpp
  cli/train_command.cpp
  cli/bench_command.cpp)
target_link_libraries(vaup PRIVATE vaup_study CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
