#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "gridworld/action.hpp"
#include "gridworld/trajectory.hpp"

namespace vaup::cli {

// One episode in the shape of the reference's env_traces.json: {"env", "initial", "steps"}.
nlohmann::json trajectory_json(std::string_view env, const gridworld::Trajectory& trajectory);

}  // namespace vaup::cli
