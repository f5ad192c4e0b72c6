#pragma once

#include <vector>

#include "gridworld/trajectory.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::mdp {

// The same as gridworld::play, but through the compiled table: each action plays as its first
// id in the model's action set; throws std::invalid_argument for one the set lacks.
gridworld::Trajectory play(const TabularModel& model,
                           const std::vector<gridworld::Action>& actions);

}  // namespace vaup::mdp
