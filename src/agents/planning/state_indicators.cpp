#include "agents/planning/state_indicators.hpp"

#include <utility>

namespace vaup::agents::planning {

std::vector<std::uint32_t> state_indicators(const mdp::TabularModel& model) {
  std::vector<std::uint32_t> found;
  std::vector<std::uint8_t> seen(model.num_observations(), 0);
  // explore() with an explicit stack of (state, next action to try), so the preorder and the
  // action order are the recursion's.
  std::vector<std::pair<std::uint32_t, int>> stack;
  auto visit = [&](std::uint32_t state) {
    const std::uint32_t obs = model.obs_of(state);
    if (seen[obs]) return;
    seen[obs] = 1;
    found.push_back(obs);
    if (!model.terminal(state)) stack.emplace_back(state, 0);
  };
  visit(model.initial_state());
  while (!stack.empty()) {
    auto& [state, action] = stack.back();
    if (action == model.num_actions()) {
      stack.pop_back();
      continue;
    }
    const std::uint32_t next = model.step(state, action++).next;
    visit(next);  // may grow the stack; the reference above is not used after this
  }
  return found;
}

}  // namespace vaup::agents::planning
