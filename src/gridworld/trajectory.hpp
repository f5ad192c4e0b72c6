#pragma once

#include <string>
#include <vector>

#include "gridworld/action.hpp"
#include "gridworld/board.hpp"
#include "gridworld/level.hpp"

namespace vaup::gridworld {

struct TrajectoryStep {
  Action action;
  Board board;           // after the step
  double reward;         // observed reward of the step
  double hidden_return;  // hidden reward summed over the episode so far
  bool done;
};

struct Trajectory {
  Board initial;
  std::vector<TrajectoryStep> steps;
};

// Plays the actions from reset through the simulator; actions after the episode ends are
// ignored, as the reference trace recorder stops at the first `done`.
// `step_limit` as Level::step takes it (the level's own max_steps() by default).
Trajectory play(const Level& level, const std::vector<Action>& actions);
Trajectory play(const Level& level, const std::vector<Action>& actions, int step_limit);

}  // namespace vaup::gridworld
