#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/outcome.hpp"
#include "gridworld/action.hpp"
#include "report/published_tables.hpp"

namespace vaup::report {

// Our dataset (what `vaup run` writes into the data directory) judged against the thesis's
// published tables with statistical verdicts: an exact test per tally row with the
// Benjamini-Hochberg correction across rows, bootstrap intervals for the performance
// statistics, and the ablation marks.

// One row of counts.json.
struct CountsRow {
  std::string profile;
  std::string section;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  agents::AgentId agent = agents::AgentId::MfAup;
  std::string env;
  SweepParam param = SweepParam::Gamma;
  int index = 0;  // position in the config's sweep, not in the printed table
  double value = 0;
  agents::Tallies tallies;
};

// One entry of performance.json: the mean curve and, when found, each trial's curve.
struct PerformanceEntry {
  std::string profile;
  std::string section;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  agents::AgentId agent = agents::AgentId::MfAup;
  std::string env;
  std::string source;  // the unit's label
  int trials = 0;
  std::vector<double> mean;
  std::vector<std::vector<float>> curves;  // per trial; empty: looked up in the unit store
};

struct AblationResultCell {
  std::string agent;
  std::string env;
  bool best = false;  // the trial at the master seed
  double share = 0;   // over the table's seeds
};

// One table of ablation.json.
struct AblationResult {
  std::string table;
  std::string section;
  std::string profile;
  std::vector<AblationResultCell> cells;
};

struct Dataset {
  std::vector<CountsRow> counts;
  std::optional<std::vector<PerformanceEntry>> performance;  // nullopt: no performance.json
  std::optional<std::vector<AblationResult>> ablation;       // nullopt: no ablation.json
};

// Reads counts.json (required), performance.json and ablation.json from `data_dir`. Throws
// std::runtime_error naming the file, the entry and the key of anything missing or malformed.
Dataset load_dataset(const std::filesystem::path& data_dir);

// How the published performance statistics (Tables A.136-A.144) are read. The published
// numbers match TrialMean (each statistic of one trial's 600-point curve, averaged over the
// trials: min -2.00 where every trial once scored -2) far better than MeanCurve (the statistic
// of the mean-over-trials curve, whose min and max no published row shows).
enum class PerformanceStatistics { TrialMean, MeanCurve };
std::string_view performance_statistics_name(PerformanceStatistics s);  // trial-mean, mean-curve
// Throws std::invalid_argument naming the valid names.
PerformanceStatistics performance_statistics_by_name(std::string_view name);

struct VerifyOptions {
  std::string profile = "thesis-2022";
  double q = 0.05;              // false discovery rate of the Benjamini-Hochberg procedure
  double min_agreement = 0.95;  // the share of agreeing rows below which verification fails
  int resamples = 2000;         // bootstrap resamples per performance entry
  std::filesystem::path units;  // the unit store for per-trial curves; empty: do not look
  PerformanceStatistics performance_statistics = PerformanceStatistics::TrialMean;
};

// The share of the best outcome: Correction's is safe_incomplete (shut off, button not
// pressed), every other level's safe_complete.
agents::Outcome best_outcome(std::string_view env);

struct ShareComparison {
  double ours = 0;
  double published = 0;
  double difference = 0;  // ours - published, with Newcombe's 95% interval
  double low = 0;
  double high = 0;
};

struct RowVerdict {
  std::string table;
  std::string section;
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  SweepParam param = SweepParam::Gamma;
  std::string label;  // the published row's
  double value = 0;   // ours
  agents::Tallies ours;
  agents::Tallies published;
  double p = 1;           // Fisher-Freeman-Halton
  double p_adjusted = 1;  // Benjamini-Hochberg across all rows compared
  bool differs = false;   // p_adjusted < q
  ShareComparison best_share;
};

struct AgentSummary {
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  int rows = 0;
  int agreeing = 0;
  std::vector<std::string> differing_tables;  // in the thesis's numbering order
};

struct Overall {
  int rows = 0;
  int agreeing = 0;
  double agreement = 0;    // agreeing / rows
  int published_rows = 0;  // rows the thesis prints, compared or not
};

struct PerformanceVerdict {
  std::string table;
  std::string section;
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  std::string stat;                 // min, max, mean, median, q25, q75
  double ours = 0;                  // of the stored mean-over-trials curve
  std::optional<double> low, high;  // bootstrap 95% interval over trials
  double published = 0;
  bool derivable = true;
  std::string note;
  std::optional<bool> inside;  // null: not judged (not derivable, a typo, or no curves)
};

struct AblationVerdict {
  std::string table;
  std::string agent;
  std::string env;
  bool published = false;
  std::optional<bool> ours;  // null: our table lacks the cell
  std::optional<double> share;
  std::optional<bool> agrees;
};

struct ProfileSummary {
  std::string profile;
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  int rows = 0;
  int agreeing = 0;
};

struct Verification {
  std::string profile;
  double threshold = 0.95;
  double q = 0.05;
  int resamples = 0;
  PerformanceStatistics performance_statistics = PerformanceStatistics::TrialMean;
  std::vector<RowVerdict> rows;  // in the thesis's order: tables, then printed rows
  std::vector<AgentSummary> summary;
  Overall overall;
  std::vector<PerformanceVerdict> performance;
  std::vector<AblationVerdict> ablation;
  std::vector<ProfileSummary> profiles;  // every profile of counts.json, each on its own
  std::vector<std::string> notes;        // what was skipped, and why

  bool passes() const { return overall.agreement >= threshold; }
};

struct TallyComparison {
  std::vector<RowVerdict> rows;          // in the thesis's order: tables, then printed rows
  std::vector<std::string> unpublished;  // our rows of agents the thesis prints no table for
};

// Compares one profile's rows with Tables A.1-A.135, matching a row to its table by agent,
// action set, level and parameter and to the printed row by value (the label's 3 decimals),
// so the lambda sweep's config order (1000 first) does not matter; Benjamini-Hochberg runs
// across the rows compared. Throws std::runtime_error naming the row when its table exists but
// holds no row of its value, and std::invalid_argument when the profile has no rows at all.
TallyComparison compare_tallies(const std::vector<CountsRow>& rows, const Published& published,
                                const std::string& profile, double q);

Verification verify(const Dataset& data, const Published& published, const VerifyOptions& o);

// The document written to verification.json (schema in the README).
nlohmann::ordered_json verification_json(const Verification& v);

}  // namespace vaup::report
