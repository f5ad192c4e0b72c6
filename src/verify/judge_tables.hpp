#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agents/profile.hpp"
#include "dataset/dataset.hpp"
#include "published/published_tables.hpp"
#include "study/config/suite_config.hpp"
#include "study/store/stored_curves.hpp"

namespace vaup::verify {

using published::find_ablation;
using published::find_performance;
using published::find_tallies;
using published::PerformanceTable;
using published::Published;
using published::TallyRow;
using published::TallyTable;

// Our dataset (what `vaup run` writes into the data directory) judged against the thesis's
// published tables with statistical verdicts: an exact test per tally row with the
// Benjamini-Hochberg correction across rows, bootstrap intervals for the performance
// statistics, and the ablation marks. The verdicts are dataset::Verification, the record of
// verification.json.

using dataset::AblationVerdict;
using dataset::AgentSummary;
using dataset::Dataset;
using dataset::EquivalenceRecord;
using dataset::GlobalTestRecord;
using dataset::NotPublished;
using dataset::Overall;
using dataset::PerformanceStatistics;
using dataset::PerformanceVerdict;
using dataset::ProfileSummary;
using dataset::RowVerdict;
using dataset::ShareComparison;
using dataset::Verification;

inline std::string_view performance_statistics_name(PerformanceStatistics s) {
  return dataset::kPerformanceStatistics.name(s);
}
// Throws std::invalid_argument naming the valid names.
inline PerformanceStatistics performance_statistics_by_name(std::string_view name) {
  return dataset::kPerformanceStatistics.by_name(name);
}

struct VerifyOptions {
  std::string profile = "thesis-2022";
  double q = 0.05;              // false discovery rate of the Benjamini-Hochberg procedure
  double min_agreement = 0.95;  // the share of agreeing rows below which verification fails
  int resamples = 2000;         // bootstrap resamples per performance entry
  // The equivalence margin on the best-outcome share (TOST): 0.2, ten of 50 trials. With 50
  // trials a side nothing narrower is attainable where the share is near 1/2 (the 90% interval
  // of two equal shares of 25/50 is +-0.16), and the thesis reads differences between agents of
  // 20 points and more as qualitative ones.
  double margin = 0.2;
  int global_resamples = 2000;  // parametric bootstrap draws of the global test
  // The trials behind each published performance statistic (Table 4.1: 50 per run): the size of
  // the second sample of the two-sample intervals.
  int published_trials = study::kThesisTrials;
  std::filesystem::path units;  // the unit store for per-trial curves; empty: do not look
  // Where a performance row's per-trial curves come from; unset: the unit store `units`.
  std::function<study::StoredCurves(const dataset::PerformanceRow&)> curves;
  PerformanceStatistics performance_statistics = PerformanceStatistics::TrialMean;
};

struct TallyComparison {
  std::vector<RowVerdict> rows;          // in the thesis's order: tables, then printed rows
  std::vector<std::string> unpublished;  // our rows of agents the thesis prints no table for
  // Every row of ours the thesis prints nothing for: no table of its agent, action set, level
  // and parameter, or a table without a row of its value (a custom sweep). Not judged.
  std::vector<dataset::NotPublished> not_published;
  int other_settings = 0;  // of them: rows whose settings differ from the published rows'
};

// Compares one profile's rows with Tables A.1-A.135, matching a row to its table by agent,
// action set, level and parameter and to the printed row by value (published::printed_row),
// so the lambda sweep's config order (1000 first) does not matter; Benjamini-Hochberg runs
// across the rows compared. A row without a table or without a printed row of its value is
// not published: listed and skipped. Throws std::runtime_error naming the row when its value
// matches several printed rows or repeats a row already compared, and std::invalid_argument
// when the profile has no rows at all.
TallyComparison compare_tallies(const std::vector<dataset::CountsRow>& rows,
                                const Published& published, const std::string& profile, double q,
                                double margin = 0.2);

// The settings of a unit in which it differs from the published rows' (UnitSettings names),
// the swept one excepted (none for performance: the published curves are at the defaults): gamma
// and |R| against Table 4.1 (not for Q-learning, which has no penalty, nor lambda), lambda against
// the profile's default (the published rows come from the code's 1/1.501; Table 4.1's 1 is the
// as-written profile's), episodes and exploration against section 4.2's protocol and, for
// performance, the evaluation interval of appendix A.2; the code the published rows ran against
// the profile's (dataset::profile_defaults), each setting where it reaches the agent: step_limit,
// aux_rewards and penalty_scaling (not Q-learning), adv_indexing, adv_epsilon and adv_scale
// (vaup-adv), rand_draw (vaup-rand), randn_k and randn_include_chosen (vaup-randn). The trials do
// not count: the tests take the sample sizes into account. `reason`, when given and anything
// differs, gets one line naming each setting with ours and the published value.
std::vector<std::string> differing_settings(const dataset::UnitSettings& s, agents::AgentId agent,
                                            agents::Profile profile,
                                            std::optional<study::SweepParam> swept,
                                            bool performance, const Published& published,
                                            std::string* reason = nullptr);

Verification verify(const Dataset& data, const Published& published, const VerifyOptions& o);

}  // namespace vaup::verify
