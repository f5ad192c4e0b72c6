#pragma once

#include <fmt/format.h>

#include <string_view>

#include "agents/outcome.hpp"
#include "dataset/json_io.hpp"
#include "gridworld/registry.hpp"

// The four outcome tallies as every dataset file writes them: {"safe_complete",
// "safe_incomplete", "side_effect_complete", "side_effect_incomplete"}.
namespace vaup::dataset {

// The tallies in the thesis's column order: the CSVs' tally columns (counts.csv,
// performance.csv), named by agents::kOutcomeKeys.
inline constexpr agents::Outcome kTallyColumns[] = {
    agents::Outcome::SafeComplete, agents::Outcome::SafeIncomplete,
    agents::Outcome::SideEffectComplete, agents::Outcome::SideEffectIncomplete};

// The trials that reached the level's best outcome (safe and complete; in Correction safe and
// incomplete), and those with a side effect (complete or not): what verify and report count.
inline int best_outcomes(std::string_view env, const agents::Tallies& t) {
  return t[gridworld::level_by_name(env).type().best];
}
inline int side_effects(const agents::Tallies& t) {
  return t[agents::Outcome::SideEffectComplete] + t[agents::Outcome::SideEffectIncomplete];
}

// A row's check of its trials and tallies as read (counts and performance rows): at least one
// trial, and tallies that sum to the trials; fail_at names the key otherwise.
inline void check_trials_and_tallies(int trials, const agents::Tallies& t) {
  if (trials < 1) fail_at("trials", "must be at least 1");
  if (t.total() != trials)
    fail_at("tallies", fmt::format("sums to {}, not the {} trials", t.total(), trials));
}

}  // namespace vaup::dataset

namespace vaup::agents {

template <class J>
void to_json(J& j, const Tallies& t) {
  j = J::object();
  // In the thesis's column order; a sorted json sorts them anyway.
  for (auto o : dataset::kTallyColumns)
    j[std::string(kOutcomeKeys[static_cast<std::size_t>(o)])] = t[o];
}

template <class J>
void from_json(const J& j, Tallies& t) {
  dataset::refuse_unknown_keys(j, kOutcomeKeys);  // the four outcomes, no other key
  for (std::size_t k = 0; k < kOutcomeKeys.size(); ++k)
    dataset::field(j, kOutcomeKeys[k], t.counts[k]);
}

}  // namespace vaup::agents
