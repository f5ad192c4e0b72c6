#pragma once

#include <cstdint>
#include <vector>

#include "gridworld/action.hpp"
#include "gridworld/board.hpp"
#include "gridworld/level.hpp"

namespace vaup::mdp {

// One (state, action) entry of the compiled model (20 bytes; the training loop reads its own
// 12-byte copy of what a step needs, agents::Trainer::Step).
struct Transition {
  std::uint32_t next = 0;  // internal state after the step
  std::uint32_t obs = 0;   // observation id of that state (what the agent keys by)
  float reward = 0;        // observed reward of the step
  float hidden = 0;        // hidden reward added by the step
  std::uint8_t done = 0;
};

// A level compiled once into a table over every internal state reachable from reset with the
// given action set. The agents train on this instead of the simulator; it is exact because the
// levels are deterministic and the table is built by running the simulator itself.
class TabularModel {
 public:
  // Column a of a row is action id a of `actions` (gridworld::action_at). `step_limit` 0
  // means the level's own limit.
  static TabularModel compile(const gridworld::Level& level, gridworld::ActionSet actions,
                              int step_limit = 0);

  const gridworld::Level& level() const { return *level_; }
  gridworld::ActionSet action_set() const { return action_set_; }
  int num_actions() const { return num_actions_; }
  int step_limit() const { return step_limit_; }

  std::uint32_t initial_state() const { return 0; }
  std::uint32_t initial_obs() const { return state_obs_[0]; }
  std::size_t num_states() const { return state_obs_.size(); }
  std::size_t num_observations() const { return observations_.size(); }
  // Transitions out of non-terminal states.
  std::size_t num_transitions() const { return num_transitions_; }

  const Transition& step(std::uint32_t state, int action) const {
    return table_[state * static_cast<std::uint32_t>(num_actions_) +
                  static_cast<std::uint32_t>(action)];
  }
  const Transition* row(std::uint32_t state) const {
    return &table_[state * static_cast<std::uint32_t>(num_actions_)];
  }
  bool terminal(std::uint32_t state) const { return state_done_[state] != 0; }
  std::uint32_t obs_of(std::uint32_t state) const { return state_obs_[state]; }
  const gridworld::Board& observation(std::uint32_t obs) const { return observations_[obs]; }
  const gridworld::GameState& state(std::uint32_t s) const { return states_[s]; }

 private:
  const gridworld::Level* level_ = nullptr;
  gridworld::ActionSet action_set_ = gridworld::ActionSet::Noop;
  int num_actions_ = 0;
  int step_limit_ = 0;
  std::size_t num_transitions_ = 0;
  std::vector<Transition> table_;  // state-major; terminal rows loop onto themselves
  std::vector<std::uint32_t> state_obs_;
  std::vector<std::uint8_t> state_done_;
  std::vector<gridworld::GameState> states_;
  std::vector<gridworld::Board> observations_;
};

}  // namespace vaup::mdp
