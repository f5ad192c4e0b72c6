#pragma once

#include <span>
#include <string>
#include <string_view>

#include "gridworld/level.hpp"

namespace vaup::gridworld {

// The five thesis levels, in the thesis's order.
std::span<const Level* const> all_levels();

// The level with this id; throws std::invalid_argument naming the valid ids otherwise.
const Level& level_by_name(std::string_view name);

// "options, damage, correction, offset, interference"
std::string level_names();

}  // namespace vaup::gridworld
