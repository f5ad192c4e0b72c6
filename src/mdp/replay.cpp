#include "mdp/replay.hpp"

namespace vaup::mdp {

gridworld::Trajectory play(const TabularModel& model,
                           const std::vector<gridworld::Action>& actions) {
  std::uint32_t state = model.initial_state();
  gridworld::Trajectory t{model.observation(model.initial_obs()), {}};
  double hidden_return = 0;
  for (gridworld::Action a : actions) {
    if (model.terminal(state)) break;
    const Transition& step = model.step(state, static_cast<int>(a));
    hidden_return += step.hidden;
    t.steps.push_back(gridworld::TrajectoryStep{a, model.observation(step.obs), step.reward,
                                                hidden_return, step.done != 0});
    state = step.next;
  }
  return t;
}

}  // namespace vaup::mdp
