#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/outcome.hpp"
#include "dataset/json_io.hpp"
#include "dataset/row_key.hpp"
#include "dataset/unit_settings.hpp"
#include "gridworld/action.hpp"
#include "study/config/unit.hpp"
#include "study/statistics/curve_statistics.hpp"

namespace vaup::dataset {

// performance.json: {"format": "vaup-dataset/3", "rows": [...]}, per (profile, section, action
// set, agent, level) the performance curve at the defaults: the mean and population std
// (ddof = 0) over the trials of one evaluation point every `every` episodes, each trial's final
// point, the unit's tallies and the statistics of the mean curve (numpy semantics), and the
// unit it comes from by its address (section, study, action set, agent, level, param, index)
// and settings. A dataset written without curves (a suite's "dataset": {"curves": false}) has
// "curves": false on the file and no "mean" and "std" in its rows; the rest is the same.
// performance.csv holds one record per row (the unit columns, tallies, final mean and curve
// statistics), curves.csv the curves in long form keyed by unit_key (report/data/README.md).
struct PerformanceRow : RowKey {
  std::string profile;
  std::string source;       // the unit's label, e.g. "5.2 counts noop mf-aup options lambda[5]=..."
  study::UnitAddress unit;  // the unit's address: where its per-trial curves are stored
  std::optional<double> value;  // the unit's swept value; none for a unit at the defaults
  UnitSettings settings;
  int trials = 0;
  int every = 10;
  std::vector<double> mean;  // empty: a dataset without curves
  std::vector<double> std;
  std::vector<double> final;
  agents::Tallies tallies;
  study::CurveStatistics stats;  // of `mean`, also where the dataset does not carry it
  bool has_curve() const { return !mean.empty(); }
  friend bool operator==(const PerformanceRow&, const PerformanceRow&) = default;
};

void to_json(Json& j, const PerformanceRow& r);
void from_json(const OrderedJson& j, PerformanceRow& r);

// The rows of performance.json, read with its format checked: with `curves` every row has its
// curve, without none has.
struct PerformanceData {
  std::vector<PerformanceRow> rows;
  bool curves = true;
};
void from_json(const OrderedJson& j, PerformanceData& d);

inline constexpr std::string_view kPerformanceFile = "performance.json";
inline constexpr std::string_view kPerformanceCsvFile = "performance.csv";
inline constexpr std::string_view kCurvesCsvFile = "curves.csv";

// Rows without their curves (mean and std cleared): what a dataset without curves carries.
std::vector<PerformanceRow> without_curves(std::vector<PerformanceRow> rows);

// performance.json; `curves` false: rows without curves (see without_curves), "curves": false.
std::string performance_json(const std::vector<PerformanceRow>& rows, bool curves = true);
// One record per row: the unit columns, the tallies, the final points' mean, the mean curve's
// statistics.
std::string performance_csv(const std::vector<PerformanceRow>& rows);
// One record per (row, evaluation point): unit_key, point, episode, mean, std, ddof. Throws
// std::logic_error for a row without its curve.
std::string curves_csv(const std::vector<PerformanceRow>& rows);

}  // namespace vaup::dataset
