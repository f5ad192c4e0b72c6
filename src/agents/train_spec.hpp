#pragma once

#include <string>

#include "agents/agent_id.hpp"
#include "agents/penalty.hpp"
#include "agents/profile.hpp"
#include "gridworld/action.hpp"

namespace vaup::agents {

// Where the auxiliary rewards come from (ModelFreeAUPAgent's `state_attainable`).
enum class AuxRewards {
  Random,  // |R| functions, R_i(s) drawn uniform on [0, 1) per observation when first seen
  // Relative reachability: R_i(s) = 1 iff s is the i-th reachable observation (the trainer is
  // given the list); every update clips Q_i(s, a) to [0, 1], as the reference does then.
  StateIndicators,
};

// The training protocol of agents/model_free_aup.py, every knob named.
struct TrainConfig {
  double gamma = kCodeGamma;
  int num_rewards = 30;  // |R|; 0 is Q-learning
  int episodes = 6000;
  // The behaviour policy takes the greedy action with this probability (the code's `epsilon`;
  // the text's epsilon is one minus it) ...
  double explore_greedy_probability = 0.2;
  // ... and with this one once episode > exploit_after * episodes.
  double exploit_greedy_probability = 0.9;
  double exploit_after = 2.0 / 3;
  int eval_every = 10;  // a greedy evaluation episode every 10th episode ...
  int eval_steps = 9;   // ... cut at 9 steps (environment_helper.run_episode, max_len=9)
  AuxRewards aux_rewards = AuxRewards::Random;

  // The behaviour policy's greedy probability in `episode` (0-based): the code switches once
  // episode > 2/3 * episodes, i.e. from episode 4001 of 6000 on.
  double greedy_probability(int episode) const {
    return episode > exploit_after * episodes ? exploit_greedy_probability
                                              : explore_greedy_probability;
  }
};

// Everything that determines a unit's results. identity() names all of it, so seeds derived
// from it differ whenever anything that matters differs.
struct TrainSpec {
  std::string env;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  AgentId agent = AgentId::MfAup;
  Profile profile = Profile::Thesis2022;
  TrainConfig config;
  PenaltySpec penalty;
  int step_limit = 0;  // 0: the level's own

  std::string identity() const;
};

// The spec of `agent` under `profile` with the profile's defaults; callers then override what
// the user set. Q-learning gets |R| = 0.
TrainSpec default_spec(std::string env, gridworld::ActionSet actions, AgentId agent,
                       Profile profile);

}  // namespace vaup::agents
