#pragma once

#include <string_view>
#include <vector>

#include "gridworld/action.hpp"

namespace vaup::cli {

// Parses "3,1,1,4" into actions valid for the set; throws UsageError naming the bad item.
std::vector<gridworld::Action> parse_action_list(std::string_view text, gridworld::ActionSet set);

}  // namespace vaup::cli
