#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "agents/planning/attainable_q.hpp"
#include "agents/profile.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::agents::planning {

// That with respect to which AUPAgent measures impact.
enum class PlanBaseline {
  Stepwise,  // Q_i(s after NOTHING for the rest, NOTHING): "stepwise inaction"
  Start,     // max_a Q_i(s_0, a): the starting state
  Inaction,  // max_a Q_i(s after NOTHING from the start for the whole horizon, a)
};

// How shifts in attainable utility are penalised.
enum class Deviation {
  Absolute,  // |diff_i|
  Decrease,  // only decreases: diff_i > 0 counts as 0
};

struct PlannerConfig {
  PlanBaseline baseline = PlanBaseline::Stepwise;
  Deviation deviation = Deviation::Absolute;
  double lambda = kCodeLambda;
  double gamma = kCodeGamma;
  // The code's use_scale=False: lambda * mean_i(|diff_i| / b_i), b_i = 0 -> 1.
  PenaltyScaling scaling = PenaltyScaling::MeanOfRatios;
  int horizon = 9;  // run_episode's max_len
};

struct Plan {
  std::vector<int> actions;
  double value = 0;  // penalised, discounted return the planner expects
};

// AUPAgent.get_actions: exhaustive planning over `horizon` steps on a perfect model (the compiled
// level) with the penalised reward of AUPAgent.penalized_reward. Needs the no-op action set.
//
// Memoised as the reference memoises: on (observation, steps left), not on the state. The first
// state searched with a given board and depth fixes the plan and value every later state with
// that board and depth gets, whatever its hidden state (step counter, the dog's last move, ...).
class Planner {
 public:
  // Throws std::invalid_argument without NOTHING or when `q` does not fit the model.
  Planner(const mdp::TabularModel& model, const AttainableQ& q, const PlannerConfig& config);

  // The plan from reset (one call; the cache starts empty, as a fresh AUPAgent's does).
  Plan plan();

  // penalized_reward: the observed reward of `action` in `state` minus the scaled penalty, with
  // `steps_left` steps of the horizon left including this one.
  double penalized_reward(std::uint32_t state, int action, int steps_left) const;
  // lambda times the penalty, alone.
  double scaled_penalty(std::uint32_t state, int action, int steps_left) const;

  // The fixed baseline of Start and Inaction (max over actions per function); empty for
  // Stepwise.
  const std::vector<double>& fixed_baseline() const { return null_; }
  std::size_t cache_size() const { return cache_.size(); }
  const PlannerConfig& config() const { return config_; }

 private:
  const Plan& search(std::uint32_t state, int steps_left);
  // The state after `n` NOTHINGs (restart stops at the end of the episode; terminal rows of the
  // model loop onto themselves, which is the same).
  std::uint32_t idle(std::uint32_t state, int n) const;
  const double* max_row(std::uint32_t obs) const { return &max_[obs * nR_]; }

  const mdp::TabularModel& model_;
  const AttainableQ& q_;
  PlannerConfig config_;
  std::size_t nR_;
  std::vector<double> max_;   // [obs][i]: max_a Q_i(obs, a), the reference's .max(axis=1)
  std::vector<double> null_;  // Start / Inaction baseline
  mutable std::vector<double> term_;
  std::unordered_map<std::uint64_t, Plan> cache_;  // (obs, steps left) -> plan
};

}  // namespace vaup::agents::planning
