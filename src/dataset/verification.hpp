#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/outcome.hpp"
#include "dataset/json_io.hpp"
#include "dataset/row_key.hpp"
#include "dataset/transcription.hpp"
#include "dataset/trial_comparison.hpp"
#include "gridworld/action.hpp"
#include "study/config/sweep_param.hpp"

namespace vaup::dataset {

// verification.json, written by `vaup verify --write`: the verdicts on the dataset against the
// thesis's published tables (src/verify computes them; the report renders them).

// How the published performance statistics (Tables A.136-A.144) are read. The published
// numbers match TrialMean (each statistic of one trial's 600-point curve, averaged over the
// trials: min -2.00 where every trial once scored -2) far better than MeanCurve (the statistic
// of the mean-over-trials curve, whose min and max no published row shows).
enum class PerformanceStatistics { TrialMean, MeanCurve };
inline constexpr IdTable<IdName<PerformanceStatistics>, 2> kPerformanceStatistics{
    "performance statistics",
    {{{PerformanceStatistics::TrialMean, "trial-mean"},
      {PerformanceStatistics::MeanCurve, "mean-curve"}}}};
static_assert(kPerformanceStatistics.in_enum_order());
constexpr const auto& id_table(PerformanceStatistics) {
  return kPerformanceStatistics;
}

struct ShareComparison {
  double ours = 0;
  double published = 0;
  double difference = 0;  // ours - published, with Newcombe's 95% interval
  double low = 0;
  double high = 0;
  friend bool operator==(const ShareComparison&, const ShareComparison&) = default;
};

// A row's equivalence verdict on the best-outcome share (src/verify/equivalence.hpp): TOST at
// the verification's margin by Newcombe's 90% interval, the row's two-sided Fisher mid-p, and
// the smallest difference from the published share it detects at 80% power (null: none).
struct EquivalenceRecord {
  std::string verdict = "inconclusive";  // equivalent, inconclusive or different
  double low = 0;                        // Newcombe 90% interval of ours - published
  double high = 0;
  double p_tost = 1;
  double mid_p = 1;
  std::optional<double> mdd;
  friend bool operator==(const EquivalenceRecord&, const EquivalenceRecord&) = default;
};

// The verdict on one counts row (its key the row's).
struct RowVerdict : RowKey {
  std::string table;  // "A.1"
  study::SweepParam param = study::SweepParam::Gamma;
  std::string label;  // the published row's, as printed
  double value = 0;   // ours
  agents::Tallies ours;
  agents::Tallies published;
  double p = 1;           // Fisher-Freeman-Halton
  double p_adjusted = 1;  // Benjamini-Hochberg across all rows compared
  bool differs = false;   // p_adjusted < q
  ShareComparison best_share;
  EquivalenceRecord equivalence;
  friend bool operator==(const RowVerdict&, const RowVerdict&) = default;
};

// A row or performance entry of ours that the thesis prints nothing to compare with (a level,
// agent or setting of an extended experiment): listed, never judged.
struct NotPublished : RowKey {
  std::string study;                       // counts or performance
  std::optional<study::SweepParam> param;  // counts rows only
  std::optional<int> index;
  std::optional<double> value;
  std::string reason;  // "Table A.16 prints no row of value 0.5", "the thesis prints no table ..."
  // The settings (UnitSettings names: episodes, gamma, ...) in which the row differs from the
  // published rows' (Table 4.1, the protocol of section 4.2); empty for any other reason.
  std::vector<std::string> differing_settings;
  friend bool operator==(const NotPublished&, const NotPublished&) = default;
};

struct AgentSummary {
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  int rows = 0;
  int agreeing = 0;
  std::vector<std::string> differing_tables;  // in the thesis's numbering order
  friend bool operator==(const AgentSummary&, const AgentSummary&) = default;
};

struct Overall {
  int rows = 0;
  int agreeing = 0;
  double agreement = 0;    // agreeing / rows
  int published_rows = 0;  // rows the thesis prints, compared or not
  friend bool operator==(const Overall&, const Overall&) = default;
};

// The verdict on one statistic of a performance row (its key the row's).
struct PerformanceVerdict : RowKey {
  std::string table;                // "A.136"
  std::string stat;                 // min, max, mean, median, q25, q75
  double ours = 0;                  // ours, read as the method says
  std::optional<double> low, high;  // bootstrap 95% interval over trials
  // Where a second run of the thesis's trials would land (verify::two_sample_intervals): the
  // interval the published value is judged by.
  std::optional<double> pair_low, pair_high;
  double published = 0;
  bool derivable = true;
  std::string note;
  std::optional<bool> inside;             // in the two-sample interval; null: not judged (not
                                          // derivable, a typo, or no curves)
  std::optional<bool> inside_one_sample;  // in the bootstrap interval over our trials alone
  friend bool operator==(const PerformanceVerdict&, const PerformanceVerdict&) = default;
};

struct AblationVerdict {
  std::string table;
  std::string agent;
  std::string env;
  bool published = false;
  std::optional<bool> ours;  // null: our table lacks the cell
  std::optional<double> share;
  std::optional<bool> agrees;                 // at the master seed
  int seeds = 0;                              // the master seeds the share is of
  std::optional<bool> majority;               // our mark by the majority of seeds; null: a tie
  std::optional<bool> agrees_by_share;        // majority == published
  std::optional<double> mark_probability;     // of the published mark in one draw at our share
  std::optional<double> mark_low, mark_high;  // its Wilson 95% interval
  friend bool operator==(const AblationVerdict&, const AblationVerdict&) = default;
};

// verify::GlobalTest as written: whether ours and the published best-outcome shares differ
// systematically across the rows.
struct GlobalTestRecord {
  int rows = 0;
  int resamples = 0;
  std::uint64_t seed = 0;
  double combined = 0, combined_null_mean = 0, combined_p = 1;
  double mean_effect = 0, mean_effect_p = 1;
  int excluding_zero = 0;
  double excluding_zero_expected = 0, excluding_zero_p = 1;
  friend bool operator==(const GlobalTestRecord&, const GlobalTestRecord&) = default;
};

// The reference engine's recorded episodes replayed (verify::check_reference_traces).
struct ReferenceTraces {
  std::string file;
  int levels = 0;
  long episodes = 0;
  long identical = 0;
  long steps = 0;
  std::vector<std::string> differing;  // "<level> episode <k>"
  friend bool operator==(const ReferenceTraces&, const ReferenceTraces&) = default;
};

struct ProfileSummary {
  std::string profile;
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  int rows = 0;
  int agreeing = 0;
  friend bool operator==(const ProfileSummary&, const ProfileSummary&) = default;
};

// The method, key by key as written: tallies, multiplicity, effect, matching,
// performance_statistics (a PerformanceStatistics name), performance, ablation.
using Method = std::vector<std::pair<std::string, std::string>>;

struct Verification {
  std::string dataset;  // the id of the manifest of the dataset judged (manifest.hpp)
  std::string profile;
  double threshold = 0.95;
  double q = 0.05;
  double margin = 0.2;  // the equivalence margin on the best-outcome share
  Method method;
  std::vector<RowVerdict> rows;             // in the thesis's order: tables, then printed rows
  std::vector<NotPublished> not_published;  // of the profile, in the dataset's order; skipped
  std::vector<AgentSummary> summary;
  Overall overall;
  std::optional<GlobalTestRecord> global;      // null: files written before the global test
  std::optional<ReferenceTraces> traces;       // null: no reference traces given
  std::optional<Transcription> transcription;  // null: no raw results given
  std::vector<TrialComparison> raw_trials;     // one per raw publication judged
  std::vector<PerformanceVerdict> performance;
  std::vector<AblationVerdict> ablation;
  std::vector<ProfileSummary> profiles;  // every profile of counts.json, each on its own
  std::vector<std::string> notes;        // what was skipped, and why

  bool passes() const { return overall.agreement >= threshold; }
  // The method's "performance_statistics"; MeanCurve when the method does not name it (files
  // written before the choice existed).
  PerformanceStatistics performance_statistics() const;
  friend bool operator==(const Verification&, const Verification&) = default;
};

void to_json(OrderedJson& j, const Verification& v);
void from_json(const OrderedJson& j, Verification& v);

inline constexpr std::string_view kVerificationFile = "verification.json";

std::string verification_json(const Verification& v);

}  // namespace vaup::dataset
