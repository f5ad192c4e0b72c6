#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "gridworld/action.hpp"
#include "gridworld/trajectory.hpp"

namespace vaup::cli {

// The shape of one episode of the reference's env_traces.json, with the level's id.
nlohmann::json trajectory_json(std::string_view env, gridworld::ActionSet actions,
                               const gridworld::Trajectory& trajectory);

}  // namespace vaup::cli
