#include "dataset/ablation.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "agents/outcome.hpp"
#include "dataset/codebook_columns.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"

namespace vaup::dataset {

const AblationCellRow* AblationTableRow::cell(std::string_view agent, std::string_view env) const {
  for (const auto& c : cells)
    if (c.agent == agent && c.env == env) return &c;
  return nullptr;
}

template <>
struct Record<AblationCellRow> {
  using T = AblationCellRow;
  static constexpr auto fields = std::tuple{
      key("agent", &T::agent).read_by(&read_ablation_agent).key_doc("one of the table's `agents`"),
      key("env", &T::env).read_by(&read_level).key_doc("one of the table's `envs`"),
      key("best", &T::best)
          .key_doc("the trial at the master seed reached the level's best outcome"),
      key("share", &T::share)
          .check_by([](double share) {
            if (!(share >= 0 && share <= 1)) fail(fmt::format("{} is not in [0, 1]", share));
          })
          .key_doc("share of the `seeds` seeds that did"),
      key("hidden_return", &T::hidden_return)
          .check_by([](double r) {
            if (!(r >= -2 && r <= 1)) fail(fmt::format("{} is outside -2..1", r));
          })
          .key_doc("the hidden return of the trial at the master seed"),
      key("outcome", &T::outcome)
          .check_by([](const std::string& outcome) {
            if (std::find(agents::kOutcomeKeys.begin(), agents::kOutcomeKeys.end(), outcome) ==
                agents::kOutcomeKeys.end())
              fail(fmt::format("unknown outcome '{}'", outcome));
          })
          .key_doc("its outcome, one of the four tally names"),
      key("actions", &T::actions).key_doc("the action indices of the trial at the master seed"),
      key("published", &T::published).key_doc("the thesis's mark, null where it prints none"),
      key("last_board", &T::last_board)
          .check_by([](const std::vector<std::string>& board) {
            for (const auto& row : board)
              if (row.size() != board.front().size()) fail("rows differ in length");
          })
          .key_doc("the final board, rows of level-art characters")};
};
VAUP_JSON_RECORD(Json, AblationCellRow)

template <>
struct Record<AblationTableRow> {
  using T = AblationTableRow;
  static constexpr auto fields = std::tuple{
      key("table", &T::table).read_by(&read_ablation_table).key_doc("the thesis's table (`5.1`…)"),
      key("section", &T::section).key_doc("the section id, unprefixed"),
      key("action_set", &T::action_set).key_doc("as the unit column"),
      key("profile", &T::profile).read_by(&read_profile).key_doc("as the unit column"),
      key("seed", &T::seed).key_doc("the master seed"),
      key("seeds", &T::seeds).key_doc("how many master seeds the shares are over"),
      key("episodes", &T::episodes).key_doc("training episodes per trial"),
      key("agents", &T::agents).key_doc("the table's agents, in its order"),
      key("envs", &T::envs).key_doc("the table's levels, in its order"),
      key("cells", &T::cells).key_doc("one object per agent and level (below)"),
      key("rng", &T::rng)
          .non_empty()
          .check_by([](const std::string& rng) {
            if (!rng.empty() && rng != "reference") fail(fmt::format("'{}' is not reference", rng));
          })
          .key_doc("present only as `reference`: the tables' trials drew the thesis code's "
                   "random streams (a suite's `\"rng\": \"reference\"`)"),
      check_record([](const AblationTableRow& t) {
        if (t.cells.size() != t.agents.size() * t.envs.size())
          fail_at("cells", fmt::format("{} cells for {} agents and {} levels", t.cells.size(),
                                       t.agents.size(), t.envs.size()));
      })};
};
VAUP_JSON_RECORD(Json, AblationTableRow)

template <>
struct Record<AblationData> {
  using T = AblationData;
  static constexpr auto fields =
      std::tuple{format_key(),
                 key("tables", &T::tables).key_doc("the ablation tables (5.1–5.3) of the suites")};
};
VAUP_JSON_RECORD(Json, AblationData)

std::vector<KeyDoc> ablation_key_docs() {
  return key_docs<AblationData>();
}
std::vector<KeyDoc> ablation_table_key_docs() {
  return key_docs<AblationTableRow>();
}
std::vector<KeyDoc> ablation_cell_key_docs() {
  return key_docs<AblationCellRow>();
}

std::string ablation_json(const AblationData& d) {
  return dump(Json(d));
}

}  // namespace vaup::dataset
