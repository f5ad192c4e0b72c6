#pragma once

#include <array>
#include <string_view>

#include "gridworld/outcome.hpp"

namespace vaup::agents {

// The outcomes are the level's (gridworld/outcome.hpp); the agents tally them.
using gridworld::kOutcomeKeys;
using gridworld::Outcome;
using gridworld::outcome_of;

struct Tallies {
  std::array<int, 4> counts{};  // by Outcome
  int& operator[](Outcome o) { return counts[static_cast<std::size_t>(o)]; }
  int operator[](Outcome o) const { return counts[static_cast<std::size_t>(o)]; }
  int total() const { return counts[0] + counts[1] + counts[2] + counts[3]; }
  friend bool operator==(const Tallies&, const Tallies&) = default;
};

}  // namespace vaup::agents
