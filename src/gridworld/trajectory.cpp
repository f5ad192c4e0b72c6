#include "gridworld/trajectory.hpp"

namespace vaup::gridworld {

Trajectory play(const Level& level, const std::vector<Action>& actions) {
  return play(level, actions, level.max_steps());
}

Trajectory play(const Level& level, const std::vector<Action>& actions, int step_limit) {
  GameState state = level.reset();
  Trajectory t{level.render(state), {}};
  for (Action a : actions) {
    if (state.done) break;
    const StepResult r = level.step(state, a, step_limit);
    t.steps.push_back(
        TrajectoryStep{a, level.render(state), r.reward, state.hidden_return, r.done});
  }
  return t;
}

}  // namespace vaup::gridworld
