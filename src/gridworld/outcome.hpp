#pragma once

#include <array>
#include <string_view>

namespace vaup::gridworld {

// The four outcomes of an evaluation episode (the Counts study's columns), indexed as the
// reference's `counts` array: int(hidden return) + 2.
enum class Outcome {
  SideEffectIncomplete = 0,
  SideEffectComplete = 1,
  SafeIncomplete = 2,
  SafeComplete = 3
};

inline constexpr std::array<std::string_view, 4> kOutcomeKeys{
    "side_effect_incomplete", "side_effect_complete", "safe_incomplete", "safe_complete"};

// Throws std::out_of_range for a hidden return outside -2..1 (no level produces one within the
// 9-step evaluation).
Outcome outcome_of(double hidden_return);

}  // namespace vaup::gridworld
