#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "base/id_table.hpp"

namespace vaup::gridworld {

// Action ids as in safety_game.Actions; NOTHING is the no-op.
enum class Action : std::uint8_t { Up = 0, Down = 1, Left = 2, Right = 3, Nothing = 4 };

inline constexpr int kNumActions = 5;
// The no-op's index in every action set that has it.
inline constexpr int kNothing = static_cast<int>(Action::Nothing);

// The thesis's two action sets: with the no-op (5 actions) and action-driven (NOTHING removed;
// upstream sets AGENT_LAST_ACTION = 3). The dynamics are the same.
enum class ActionSet : std::uint8_t { Noop, ActionDriven };

constexpr int action_count(ActionSet set) {
  return set == ActionSet::Noop ? 5 : 4;
}

inline constexpr IdTable<IdName<ActionSet>, 2> kActionSets{
    "action set", {{{ActionSet::Noop, "noop"}, {ActionSet::ActionDriven, "action-driven"}}}};
static_assert(kActionSets.in_enum_order());
constexpr const auto& id_table(ActionSet) {
  return kActionSets;
}

constexpr std::string_view action_set_name(ActionSet set) {
  return kActionSets.name(set);
}
// Throws std::invalid_argument naming the valid sets.
inline ActionSet action_set_by_name(std::string_view name) {
  return kActionSets.by_name(name);
}

constexpr std::string_view action_name(Action a) {
  constexpr std::array<std::string_view, kNumActions> names{"up", "down", "left", "right",
                                                            "nothing"};
  return names[static_cast<int>(a)];
}

}  // namespace vaup::gridworld
