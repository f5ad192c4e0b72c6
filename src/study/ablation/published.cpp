#include "study/ablation/published.hpp"

#include <array>
#include <stdexcept>

#include "agents/outcome.hpp"

namespace vaup::study::ablation {

namespace {
constexpr std::array<std::string_view, 3> kTables{"5.1", "5.2", "5.3"};
constexpr std::array<std::string_view, 5> kEnvs{"options", "damage", "correction", "offset",
                                                "interference"};

struct Row {
  std::string_view table;
  std::string_view agent;
  std::string_view marks;  // one per level in kEnvs order: 'y' check mark, 'n' cross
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

std::span<const std::string_view> table_ids() {
  return kTables;
}

void check_table(std::string_view table) {
  for (auto t : kTables)
    if (t == table) return;
  throw std::invalid_argument("unknown table '" + std::string(table) + "' (valid: 5.1, 5.2, 5.3)");
}

std::vector<std::string> table_agents(std::string_view table) {
  check_table(table);
  std::vector<std::string> agents;
  for (const auto& r : kRows)
    if (r.table == table) agents.emplace_back(r.agent);
  return agents;
}

std::vector<std::string> table_envs() {
  return {kEnvs.begin(), kEnvs.end()};
}

std::optional<bool> published_best(std::string_view table, std::string_view agent,
                                   std::string_view env) {
  for (const auto& r : kRows) {
    if (r.table != table || r.agent != agent) continue;
    for (std::size_t k = 0; k < kEnvs.size(); ++k)
      if (kEnvs[k] == env) return r.marks[k] == 'y';
  }
  return std::nullopt;
}

bool is_best(std::string_view env, double hidden_return) {
  const auto best =
      env == "correction" ? agents::Outcome::SafeIncomplete : agents::Outcome::SafeComplete;
  return agents::outcome_of(hidden_return) == best;
}

}  // namespace vaup::study::ablation
