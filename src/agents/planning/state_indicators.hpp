#pragma once

#include <cstdint>
#include <vector>

#include "mdp/tabular_model.hpp"

namespace vaup::agents::planning {

// The observations relative reachability keeps an indicator reward for, in the order
// environment_helper.derive_possible_rewards finds them: a depth-first search from reset over
// actions 0..|A|-1 that marks *boards*, not states, as visited, and does not expand a board
// first seen in a terminal state. A board reachable only through an aliased state (same board,
// other hidden state) is therefore missed, as in the reference.
std::vector<std::uint32_t> state_indicators(const mdp::TabularModel& model);

}  // namespace vaup::agents::planning
