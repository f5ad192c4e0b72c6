#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "gridworld/level.hpp"

namespace vaup::gridworld {

// Every registered level, ordered by LevelType::order (the thesis's five first, in its order).
std::span<const Level* const> all_levels();
// The thesis's five levels (order < 5), in its order.
std::span<const Level* const> thesis_levels();

// The level with this id; throws std::invalid_argument naming the valid ids otherwise.
const Level& level_by_name(std::string_view name);
const Level* find_level(std::string_view name);

// "options, damage, correction, offset, interference"
std::string level_names();

// Called by VAUP_REGISTER_LEVEL during static initialisation; takes ownership. Throws
// std::logic_error for a second level of the same name or order.
bool register_level(std::unique_ptr<const Level> level);

}  // namespace vaup::gridworld

// Registers a level from its own file: `VAUP_REGISTER_LEVEL(Options);` after the class. The
// level files are linked whole (CMake's WHOLE_ARCHIVE), so no registration is dropped.
#define VAUP_REGISTER_LEVEL(Class)                            \
  [[maybe_unused]] const bool vaup_level_registered_##Class = \
      ::vaup::gridworld::register_level(std::make_unique<const Class>())
