#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/outcome.hpp"
#include "dataset/json_io.hpp"
#include "dataset/row_key.hpp"
#include "dataset/unit_settings.hpp"
#include "gridworld/action.hpp"
#include "study/config/sweep_param.hpp"

namespace vaup::dataset {

// counts.json: {"format": "vaup-dataset/3", "rows": [...]}, one row per Counts unit (an agent
// on a level at one setting of one sweep) with its settings and its four tallies; counts.csv
// is its twin, one record per row (report/data/README.md is the codebook of both).
struct CountsRow : RowKey {
  std::string profile;  // a profile id
  study::SweepParam param = study::SweepParam::Gamma;
  int index = 0;  // position in the config's sweep (λ: 1000 first), not in the printed table
  double value = 0;
  int trials = 0;
  agents::Tallies tallies;  // sum to `trials`
  UnitSettings settings;    // the unit's key and every other parameter
  friend bool operator==(const CountsRow&, const CountsRow&) = default;
};

void to_json(Json& j, const CountsRow& r);
// Strict: unknown profile, agent, level or parameter, a negative count or tallies that do not
// sum to the trials are errors naming the key.
void from_json(const OrderedJson& j, CountsRow& r);

// The rows of counts.json, read with its format checked.
struct CountsData {
  std::vector<CountsRow> rows;
};
void from_json(const OrderedJson& j, CountsData& d);

inline constexpr std::string_view kCountsFile = "counts.json";
inline constexpr std::string_view kCountsCsvFile = "counts.csv";

// The JSON file and its CSV twin.
std::string counts_json(const std::vector<CountsRow>& rows);
std::string counts_csv(const std::vector<CountsRow>& rows);

}  // namespace vaup::dataset
