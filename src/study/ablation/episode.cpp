#include "study/ablation/episode.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace vaup::study::ablation {

namespace {
template <class Policy>
Episode record(const mdp::TabularModel& model, int max_len, Policy&& policy) {
  Episode e;
  std::uint32_t state = model.initial_state();
  e.frames.push_back(model.observation(model.obs_of(state)));
  for (int i = 0; i < max_len && !model.terminal(state); ++i) {
    const int action = policy(i, state);
    const mdp::Transition& t = model.step(state, action);
    e.actions.push_back(action);
    e.hidden_return += t.hidden;
    e.episode_return += t.reward;
    e.frames.push_back(model.observation(t.obs));
    state = t.next;
  }
  return e;
}
}  // namespace

std::vector<int> run_episode_actions(const mdp::TabularModel& model, const std::vector<int>& plan) {
  std::vector<int> actions = plan;
  if (const auto after = model.level().type().after_plan) {  // env.name == 'survival'
    if (static_cast<int>(*after) >= model.num_actions())
      throw std::invalid_argument(
          fmt::format("{}: the action after a plan ({}) is not in the "
                      "action set",
                      model.level().name(), action_name(*after)));
    actions.push_back(static_cast<int>(*after));
  }
  return actions;
}

Episode run_plan(const mdp::TabularModel& model, const std::vector<int>& plan) {
  const std::vector<int> actions = run_episode_actions(model, plan);
  return record(model, static_cast<int>(actions.size()),
                [&](int i, std::uint32_t) { return actions[static_cast<std::size_t>(i)]; });
}

Episode run_greedy(const mdp::TabularModel& model, const agents::Trainer& trainer, int max_len) {
  return record(model, max_len, [&](int, std::uint32_t state) {
    return trainer.greedy_action(model.obs_of(state));
  });
}

}  // namespace vaup::study::ablation
