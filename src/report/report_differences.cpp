// Each text-versus-code difference on its own (report/data/differences.json, written by
// `vaup differences --write`): one row per switch, profile, agent and action set, one cell per
// level with the effect on the best-outcome share and its interval.
#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

#include "agents/text_code_switch.hpp"
#include "gridworld/registry.hpp"
#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

// The formulas in the switches' descriptions (agents/text_code_switch.hpp), marked so the
// report sets them as mathematics; |R| there is the thesis's ℛ.
std::string with_formulas(std::string_view meaning) {
  std::string out(meaning);
  for (const auto& [plain, marked] : std::initializer_list<std::pair<std::string, std::string>>{
           {"|Q_i(s,a) − b_i| / b_i (b_i = 0 → 1)", "⟦|Q_i(s,a) − b_i| / b_i⟧ (⟦b_i = 0 → 1⟧)"},
           {"λ/|R| · Σ|Q_i(s,a) − b_i|", "⟦λ/|ℛ| · Σ_i |Q_i(s,a) − b_i|⟧"}}) {
    if (const auto at = out.find(plain); at != std::string::npos)
      out.replace(at, plain.size(), marked);
  }
  return out;
}

}  // namespace

Json differences_context(const DataIndex& index) {
  const auto& d = index.data().differences;
  if (!d) return Json{{"present", false}};
  Json switches = Json::array();
  for (const auto& info : agents::kTextCodeSwitches)
    switches.push_back({{"name", std::string(info.name)},
                        {"values", fmt::format("{} / {}", info.values[0], info.values[1])},
                        {"meaning", with_formulas(info.meaning)}});
  // Rows in the record's order, grouped by (switch, profile, action set, agent).
  using Key =
      std::tuple<std::string, std::string, std::string, gridworld::ActionSet, agents::AgentId>;
  std::vector<Key> order;
  std::map<Key, std::map<std::string, const dataset::DifferenceRow*>> cells;
  int excluding_zero = 0;
  for (const auto& r : d->rows) {
    const Key k{r.name, r.value, r.profile, r.action_set, r.agent};
    if (!cells.count(k)) order.push_back(k);
    cells[k][r.env] = &r;
    excluding_zero += (r.low > 0 || r.high < 0) ? 1 : 0;
  }
  Json levels = Json::array();
  for (const auto* level : gridworld::thesis_levels())
    levels.push_back({{"title", std::string(level->type().title)}});
  Json rows = Json::array();
  for (const auto& k : order) {
    const auto& [name, value, profile, set, agent] = k;
    Json out = Json::array();
    for (const auto* level : gridworld::thesis_levels()) {
      const auto it = cells[k].find(std::string(level->name()));
      if (it == cells[k].end()) {
        out.push_back({{"text", std::string(kNone)}, {"clear", false}});
        continue;
      }
      const auto& r = *it->second;
      out.push_back(
          {{"text", fmt::format("{} [{}, {}]", points(r.effect), points(r.low), points(r.high))},
           {"base", fmt::format("{}→{}", r.base_best, r.switched_best)},
           {"clear", r.low > 0 || r.high < 0}});
    }
    rows.push_back({{"switch", name},
                    {"value", value},
                    {"profile", profile},
                    {"set", set_title(set)},
                    {"agent", agent_title(agents::agent_name(agent))},
                    {"cells", out}});
  }
  return {{"present", true},
          {"config", d->config},
          {"trials", d->trials},
          {"seed", std::to_string(d->seed)},
          {"runs", d->rows.size()},
          {"clear", excluding_zero},
          {"switches", switches},
          {"levels", levels},
          {"rows", rows}};
}

}  // namespace vaup::report
