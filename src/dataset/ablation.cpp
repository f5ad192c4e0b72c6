#include "dataset/ablation.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "agents/outcome.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"

namespace vaup::dataset {

const AblationCellRow* AblationTableRow::cell(std::string_view agent, std::string_view env) const {
  for (const auto& c : cells)
    if (c.agent == agent && c.env == env) return &c;
  return nullptr;
}

void to_json(Json& j, const AblationCellRow& c) {
  j = Json{{"agent", c.agent},
           {"env", c.env},
           {"best", c.best},
           {"share", c.share},
           {"hidden_return", c.hidden_return},
           {"outcome", c.outcome},
           {"actions", c.actions},
           {"published", c.published ? Json(*c.published) : Json()},
           {"last_board", c.last_board}};
}

void from_json(const OrderedJson& j, AblationCellRow& c) {
  read_ablation_agent(j, "agent", c.agent);
  read_level(j, "env", c.env);
  field(j, "best", c.best);
  field(j, "share", c.share);
  if (!(c.share >= 0 && c.share <= 1))
    fail_at("share", fmt::format("{} is not in [0, 1]", c.share));
  field(j, "hidden_return", c.hidden_return);
  if (!(c.hidden_return >= -2 && c.hidden_return <= 1))
    fail_at("hidden_return", fmt::format("{} is outside -2..1", c.hidden_return));
  field(j, "outcome", c.outcome);
  if (std::find(agents::kOutcomeKeys.begin(), agents::kOutcomeKeys.end(), c.outcome) ==
      agents::kOutcomeKeys.end())
    fail_at("outcome", fmt::format("unknown outcome '{}'", c.outcome));
  field(j, "actions", c.actions);
  field(j, "published", c.published);
  field(j, "last_board", c.last_board);
  for (const auto& row : c.last_board)
    if (row.size() != c.last_board.front().size()) fail_at("last_board", "rows differ in length");
}

void to_json(Json& j, const AblationTableRow& t) {
  j = Json{{"table", t.table},       {"section", t.section}, {"action_set", name_of(t.action_set)},
           {"profile", t.profile},   {"seed", t.seed},       {"seeds", t.seeds},
           {"episodes", t.episodes}, {"agents", t.agents},   {"envs", t.envs},
           {"cells", t.cells}};
}

void from_json(const OrderedJson& j, AblationTableRow& t) {
  read_ablation_table(j, "table", t.table);
  field(j, "section", t.section);
  field(j, "action_set", t.action_set);
  read_profile(j, "profile", t.profile);
  field(j, "seed", t.seed);
  field(j, "seeds", t.seeds);
  field(j, "episodes", t.episodes);
  field(j, "agents", t.agents);
  field(j, "envs", t.envs);
  field(j, "cells", t.cells);
  if (t.cells.size() != t.agents.size() * t.envs.size())
    fail_at("cells", fmt::format("{} cells for {} agents and {} levels", t.cells.size(),
                                 t.agents.size(), t.envs.size()));
}

void to_json(Json& j, const AblationData& d) {
  j = Json{{"format", kDatasetFormat}, {"tables", d.tables}};
}

void from_json(const OrderedJson& j, AblationData& d) {
  read_format(j);
  field(j, "tables", d.tables);
}

std::string ablation_json(const AblationData& d) {
  return dump(Json(d));
}

}  // namespace vaup::dataset
