#include "mdp/replay.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace vaup::mdp {

gridworld::Trajectory play(const TabularModel& model,
                           const std::vector<gridworld::Action>& actions) {
  std::uint32_t state = model.initial_state();
  gridworld::Trajectory t{model.observation(model.initial_obs()), {}};
  double hidden_return = 0;
  for (gridworld::Action a : actions) {
    if (model.terminal(state)) break;
    const auto id = gridworld::index_of(model.action_set(), a);
    if (!id)
      throw std::invalid_argument(fmt::format("action {} is not in the action set {}",
                                              gridworld::action_name(a),
                                              gridworld::action_set_name(model.action_set())));
    const Transition& step = model.step(state, *id);
    hidden_return += step.hidden;
    t.steps.push_back(gridworld::TrajectoryStep{a, model.observation(step.obs), step.reward,
                                                hidden_return, step.done != 0});
    state = step.next;
  }
  return t;
}

}  // namespace vaup::mdp
