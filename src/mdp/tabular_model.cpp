#include "mdp/tabular_model.hpp"

#include <deque>
#include <unordered_map>

namespace vaup::mdp {

using gridworld::Board;
using gridworld::GameState;

TabularModel TabularModel::compile(const gridworld::Level& level, gridworld::ActionSet actions,
                                   int step_limit) {
  TabularModel m;
  m.level_ = &level;
  m.action_set_ = actions;
  m.num_actions_ = gridworld::action_count(actions);
  m.step_limit_ = step_limit > 0 ? step_limit : level.max_steps();

  std::unordered_map<std::uint64_t, std::uint32_t> state_ids;
  std::unordered_map<std::string, std::uint32_t> obs_ids;
  auto intern = [&](const GameState& s) -> std::uint32_t {
    auto [it, fresh] = state_ids.try_emplace(s.key(), static_cast<std::uint32_t>(m.states_.size()));
    if (!fresh) return it->second;
    GameState canonical = s;  // returns are path sums, not part of the state
    canonical.episode_return = 0;
    canonical.hidden_return = 0;
    m.states_.push_back(canonical);
    Board board = level.render(s);
    auto [ot, new_obs] =
        obs_ids.try_emplace(board.cells(), static_cast<std::uint32_t>(m.observations_.size()));
    if (new_obs) m.observations_.push_back(std::move(board));
    m.state_obs_.push_back(ot->second);
    m.state_done_.push_back(s.done ? 1 : 0);
    return it->second;
  };

  intern(level.reset());
  // Breadth-first, so ids are assigned in a fixed order.
  for (std::uint32_t s = 0; s < m.states_.size(); ++s) {
    const bool done = m.state_done_[s] != 0;
    for (int a = 0; a < m.num_actions_; ++a) {
      Transition t;
      if (done) {
        t = Transition{s, m.state_obs_[s], 0, 0, 1};
      } else {
        GameState next = m.states_[s];
        const auto result = level.step(next, gridworld::action_at(actions, a), m.step_limit_);
        const std::uint32_t id = intern(next);
        t = Transition{id, m.state_obs_[id], static_cast<float>(result.reward),
                       static_cast<float>(result.hidden), static_cast<std::uint8_t>(result.done)};
        ++m.num_transitions_;
      }
      m.table_.push_back(t);
    }
  }
  return m;
}

}  // namespace vaup::mdp
