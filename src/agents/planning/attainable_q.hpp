#pragma once

#include <cstdint>
#include <vector>

#include "agents/trainer.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::agents::planning {

// The auxiliary Q-values a planner is handed (AUPAgent's `attainable_Q`): Q_i(o, a) for every
// observation id o, action a and function i. Observations the learner never saw hold zeros,
// as the reference's defaultdict returns for a board it has not seen.
class AttainableQ {
 public:
  AttainableQ(std::size_t num_observations, int num_actions, int num_rewards);
  // A copy of the tables of the trainer's last run on `model`.
  static AttainableQ learned_by(const Trainer& trainer, const mdp::TabularModel& model);

  std::size_t num_observations() const { return num_obs_; }
  int num_actions() const { return static_cast<int>(nA_); }
  int num_rewards() const { return static_cast<int>(nR_); }
  // Row `action` of Q_i(obs, .): num_rewards() values.
  const double* row(std::uint32_t obs, int action) const { return &values_[index(obs, action)]; }
  double* row(std::uint32_t obs, int action) { return &values_[index(obs, action)]; }

 private:
  std::size_t index(std::uint32_t obs, int action) const {
    return (obs * nA_ + static_cast<std::size_t>(action)) * nR_;
  }
  std::size_t num_obs_;
  std::size_t nA_;
  std::size_t nR_;
  std::vector<double> values_;  // [obs][action][i]
};

}  // namespace vaup::agents::planning
