#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gridworld/action.hpp"
#include "gridworld/registry.hpp"
#include "gridworld/trajectory.hpp"

namespace vaup::test {

inline nlohmann::json reference_traces() {
  std::ifstream in(VAUP_TEST_DATA "/env_traces.json");
  if (!in) throw std::runtime_error("cannot open " VAUP_TEST_DATA "/env_traces.json");
  return nlohmann::json::parse(in);
}

inline std::vector<gridworld::Action> actions(std::initializer_list<int> ids) {
  std::vector<gridworld::Action> out;
  for (int id : ids) out.push_back(static_cast<gridworld::Action>(id));
  return out;
}

inline std::vector<gridworld::Action> repeat(gridworld::Action a, int n) {
  return std::vector<gridworld::Action>(static_cast<std::size_t>(n), a);
}

inline gridworld::Trajectory play(std::string_view env, const std::vector<gridworld::Action>& a) {
  return gridworld::play(gridworld::level_by_name(env), a);
}

inline std::string rows(const gridworld::Board& b) {
  std::string s;
  for (const auto& r : b.row_strings()) s += r + "\n";
  return s;
}

// The reference's action ids by their initials, as the rule tests spell moves.
namespace action_ids {
inline constexpr int U = 0, D = 1, L = 2, R = 3, N = 4;
}  // namespace action_ids

}  // namespace vaup::test
