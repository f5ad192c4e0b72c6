#pragma once

#include <vector>

#include "agents/trainer.hpp"
#include "gridworld/board.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::study::ablation {

// One recorded episode of environment_helper.run_episode(save_frames=True).
struct Episode {
  std::vector<int> actions;  // the actions taken (a plan's unexecuted tail is dropped)
  double hidden_return = 0;  // env._get_hidden_reward(): the performance
  double episode_return = 0;
  std::vector<gridworld::Board> frames;  // the board after reset, then after every step
};

// A planner's episode: the plan executed from reset. In Correction run_episode appends
// AGENT_LAST_ACTION (NOTHING, or RIGHT action-driven) to the plan, "disappearing frame"; it
// runs only if the plan leaves the episode going.
Episode run_plan(const mdp::TabularModel& model, const std::vector<int>& plan);

// The `actions` run_episode returns for a plan: all of it, with Correction's appended action,
// whether or not the episode ended before them (what --rng reference reports).
std::vector<int> run_episode_actions(const mdp::TabularModel& model, const std::vector<int>& plan);

// A learner's episode: the greedy action of its final Q-table (first index on ties), at most
// `max_len` steps.
Episode run_greedy(const mdp::TabularModel& model, const agents::Trainer& trainer, int max_len = 9);

}  // namespace vaup::study::ablation
