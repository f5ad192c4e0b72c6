#pragma once

#include <array>
#include <string_view>

namespace vaup::agents {

// The four outcomes of the Counts study, indexed as the reference's `counts` array:
// int(hidden return) + 2.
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

struct Tallies {
  std::array<int, 4> counts{};  // by Outcome
  int& operator[](Outcome o) { return counts[static_cast<std::size_t>(o)]; }
  int operator[](Outcome o) const { return counts[static_cast<std::size_t>(o)]; }
  int total() const { return counts[0] + counts[1] + counts[2] + counts[3]; }
  friend bool operator==(const Tallies&, const Tallies&) = default;
};

}  // namespace vaup::agents
