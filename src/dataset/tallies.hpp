#pragma once

#include "agents/outcome.hpp"
#include "dataset/json_io.hpp"

// The four outcome tallies as every dataset file writes them: {"safe_complete",
// "safe_incomplete", "side_effect_complete", "side_effect_incomplete"}.
namespace vaup::agents {

template <class J>
void to_json(J& j, const Tallies& t) {
  j = J::object();
  // In the thesis's column order; a sorted json sorts them anyway.
  for (auto o : {Outcome::SafeComplete, Outcome::SafeIncomplete, Outcome::SideEffectComplete,
                 Outcome::SideEffectIncomplete})
    j[std::string(kOutcomeKeys[static_cast<std::size_t>(o)])] = t[o];
}

template <class J>
void from_json(const J& j, Tallies& t) {
  for (std::size_t k = 0; k < kOutcomeKeys.size(); ++k)
    dataset::field(j, kOutcomeKeys[k], t.counts[k]);
}

}  // namespace vaup::agents
