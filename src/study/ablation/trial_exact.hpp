#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vaup::study {

// One seeded run of the thesis code (a fixture printed by experiments/reference/
// run_reference_trainer.py or run_reference_planner.py) rerun with --rng reference.
struct TrialExactCheck {
  std::string name;  // the fixture's file name
  std::string kind;  // "trainer" or "planner"
  std::string what;  // profile, action set, agent, level, trials x episodes, seed
  long curve_values = 0, curve_values_differing = 0;
  long q_values = 0, q_values_differing = 0;  // trainer: the last trial's non-zero main Q
  bool q_count_matches = true;
  bool tallies_match = true;
  bool plan_matches = true;  // planner: actions and hidden return
  double reference_seconds = 0;
  double vaup_seconds = 0;
  bool identical() const {
    return curve_values_differing == 0 && q_values_differing == 0 && q_count_matches &&
           tallies_match && plan_matches;
  }
};

// Reruns a trainer fixture ({"source": "reference", "profile", "env", "agent", "action_set",
// "seed", "trials", "episodes", "trial_curves", "q_sorted_nonzero", "tallies", "seconds"}).
TrialExactCheck check_trainer_fixture(const nlohmann::json& ref, std::string name);

// Reruns a planner run ({"env", "agent", "episodes", "seed", "actions", "hidden_return"}) as
// the Table 5.1 cell of that seed.
TrialExactCheck check_planner_fixture(const nlohmann::json& ref, std::string name);

// Every *.json in `dir`: trainer fixtures, and planner runs (one object or {"runs": [...]}).
std::vector<TrialExactCheck> check_fixtures(const std::vector<std::filesystem::path>& files);

}  // namespace vaup::study
