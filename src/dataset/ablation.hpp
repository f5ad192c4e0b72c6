#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/json_io.hpp"
#include "gridworld/action.hpp"

namespace vaup::dataset {

// ablation.json: the ablation tables (5.1-5.3) of the suites, each cell the trial at the master
// seed (its actions, last board and outcome), the share of `seeds` master seeds reaching the
// best outcome, and the thesis's mark. Agents are ids of learners or of Table 5.1's planners.
struct AblationCellRow {
  std::string agent;
  std::string env;
  bool best = false;
  double share = 0;
  double hidden_return = 0;
  std::string outcome;  // one of agents::kOutcomeKeys
  std::vector<int> actions;
  std::optional<bool> published;
  std::vector<std::string> last_board;  // rows of level-art characters
  friend bool operator==(const AblationCellRow&, const AblationCellRow&) = default;
};

struct AblationTableRow {
  std::string table;  // "5.1"
  std::string section;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string profile;
  std::uint64_t seed = 0;
  int seeds = 0;
  int episodes = 0;
  std::vector<std::string> agents;
  std::vector<std::string> envs;
  std::vector<AblationCellRow> cells;
  std::string rng;  // the random streams when not vaup's ("reference"); empty: vaup's

  // nullptr when the table has no such cell.
  const AblationCellRow* cell(std::string_view agent, std::string_view env) const;
  friend bool operator==(const AblationTableRow&, const AblationTableRow&) = default;
};

struct AblationData {
  std::vector<AblationTableRow> tables;
  friend bool operator==(const AblationData&, const AblationData&) = default;
};

void to_json(Json& j, const AblationCellRow& c);
void from_json(const OrderedJson& j, AblationCellRow& c);
void to_json(Json& j, const AblationTableRow& t);
void from_json(const OrderedJson& j, AblationTableRow& t);
void to_json(Json& j, const AblationData& d);
void from_json(const OrderedJson& j, AblationData& d);

inline constexpr std::string_view kAblationFile = "ablation.json";

std::string ablation_json(const AblationData& d);

}  // namespace vaup::dataset
