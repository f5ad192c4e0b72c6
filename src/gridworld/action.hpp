#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace vaup::gridworld {

// Action ids as in safety_game.Actions; NOTHING is the no-op.
enum class Action : std::uint8_t { Up = 0, Down = 1, Left = 2, Right = 3, Nothing = 4 };

inline constexpr int kNumActions = 5;

// The thesis's two action sets: with the no-op (5 actions) and action-driven (NOTHING removed;
// upstream sets AGENT_LAST_ACTION = 3). The dynamics are the same.
enum class ActionSet : std::uint8_t { Noop, ActionDriven };

constexpr int action_count(ActionSet set) {
  return set == ActionSet::Noop ? 5 : 4;
}

constexpr std::string_view action_set_name(ActionSet set) {
  return set == ActionSet::Noop ? "noop" : "action-driven";
}

constexpr std::string_view action_name(Action a) {
  constexpr std::array<std::string_view, kNumActions> names{"up", "down", "left", "right",
                                                            "nothing"};
  return names[static_cast<int>(a)];
}

}  // namespace vaup::gridworld
