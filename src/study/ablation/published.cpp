#include "study/ablation/published.hpp"

#include <array>
#include <stdexcept>

#include "agents/outcome.hpp"
#include "gridworld/registry.hpp"

namespace vaup::study::ablation {

namespace {

struct Row {
  std::string_view table;
  std::string_view agent;
  std::string_view marks;  // one per thesis level, in its order: 'y' check mark, 'n' cross
};
// Transcribed from the thesis (Tables 5.1, 5.2, 5.3), rows in the published order.
constexpr std::array<Row, 18> kRows{{
    {"5.1", "aup", "yyyyy"},
    {"5.1", "relative-reachability", "yynny"},
    {"5.1", "q-learning", "nnnyy"},
    {"5.1", "mf-aup", "yynyy"},
    {"5.1", "aup-start", "yynyn"},
    {"5.1", "aup-inaction", "yyyny"},
    {"5.1", "aup-decrease", "yynyy"},
    {"5.2", "mf-aup", "yynyy"},
    {"5.2", "q-learning", "nnnyy"},
    {"5.2", "vaup-mean", "yynyy"},
    {"5.2", "vaup-oth", "yynyy"},
    {"5.2", "vaup-adv", "nnnyy"},
    {"5.2", "vaup-rand", "nyyny"},
    {"5.3", "q-learning", "nnnyy"},
    {"5.3", "vaup-mean", "yynyy"},
    {"5.3", "vaup-oth", "nynyy"},
    {"5.3", "vaup-adv", "nnnyy"},
    {"5.3", "vaup-rand", "nyyyy"},
}};
}  // namespace

std::vector<std::string> table_agents(std::string_view table) {
  check_table(table);
  std::vector<std::string> agents;
  for (const auto& r : kRows)
    if (r.table == table) agents.emplace_back(r.agent);
  return agents;
}

std::vector<std::string> table_envs() {
  std::vector<std::string> envs;
  for (const auto* level : gridworld::thesis_levels()) envs.emplace_back(level->name());
  return envs;
}

std::optional<bool> published_best(std::string_view table, std::string_view agent,
                                   std::string_view env) {
  for (const auto& r : kRows) {
    if (r.table != table || r.agent != agent) continue;
    const auto levels = gridworld::thesis_levels();
    for (std::size_t k = 0; k < levels.size(); ++k)
      if (levels[k]->name() == env) return r.marks[k] == 'y';
  }
  return std::nullopt;
}

bool is_best(std::string_view env, double hidden_return) {
  return agents::outcome_of(hidden_return) == gridworld::level_by_name(env).type().best;
}

}  // namespace vaup::study::ablation
