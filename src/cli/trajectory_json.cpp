#include "cli/trajectory_json.hpp"

namespace vaup::cli {

nlohmann::json trajectory_json(std::string_view env, const gridworld::Trajectory& trajectory) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : trajectory.steps) {
    steps.push_back({{"action", static_cast<int>(s.action)},
                     {"board", s.board.row_strings()},
                     {"reward", s.reward},
                     {"hidden_return", s.hidden_return},
                     {"done", s.done}});
  }
  return {{"env", env}, {"initial", trajectory.initial.row_strings()}, {"steps", std::move(steps)}};
}

}  // namespace vaup::cli
