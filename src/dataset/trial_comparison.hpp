#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agents/agent_id.hpp"
#include "dataset/json_io.hpp"
#include "gridworld/action.hpp"

namespace vaup::dataset {

// Our trials' performance curves against the thesis code's own trials of the same agent,
// action set and level (verify::compare_raw_trials): the record of verification.json's
// "raw_trials", one per raw publication judged.

// One per-trial statistic (min, max, mean, median, q25, q75, final), compared between the two
// sets of trials.
struct StatisticComparison {
  std::string stat;
  double ours = 0;    // the mean over our trials of each trial's statistic
  double thesis = 0;  // the same over the thesis's trials
  double low = 0;     // Welch's 90% interval of ours - thesis (the TOST interval)
  double high = 0;
  double p = 1;           // two-sided permutation p of the difference of the means
  double p_adjusted = 1;  // Benjamini-Hochberg across every statistic of the publication
  double detectable = 0;  // the difference detected with 80% power (two-sided 5%)
  std::string verdict;    // differs, equivalent, inconclusive
  // The printed-statistic verdict of the same cell (Tables A.136-A.144): inside our interval
  // or not; null where there is none (final, or no printed table).
  std::optional<bool> printed_inside;
  friend bool operator==(const StatisticComparison&, const StatisticComparison&) = default;
};

struct CurveComparison {
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  std::string profile;  // of our rows
  std::string source;   // our unit's label; empty when none was found
  int ours_trials = 0;
  int thesis_trials = 0;
  // differs, equivalent, inconclusive, or not judged (then `note` says why).
  std::string verdict;
  std::string note;
  double distance = 0;    // mean over points of the squared difference of the mean curves
  double p = 1;           // permutation p of the distance
  double p_adjusted = 1;  // Holm across the publication's curves
  std::vector<StatisticComparison> statistics;
  friend bool operator==(const CurveComparison&, const CurveComparison&) = default;
};

struct TrialComparison {
  std::string file;         // the raw-results file, as named
  std::string publication;  // thesis-2022, paper-2023
  double alpha = 0.05;      // of the curve tests (Holm) and the statistics' (BH, as q)
  double margin = 0;        // equivalence margin on a statistic's difference, in reward units
  int permutations = 0;
  std::vector<CurveComparison> curves;
  int differ = 0, equivalent = 0, inconclusive = 0, not_judged = 0;  // curve verdicts
  // The printed-statistic verdicts of the same levels (Tables A.136-A.144): cells judged, cells
  // outside our two-sample interval, the number expected outside by chance (5% of those judged,
  // the intervals' nominal level), and the misses by their trial-against-trial verdict.
  int printed_cells = 0, printed_misses = 0;
  double printed_misses_expected = 0;
  int misses_differ = 0, misses_equivalent = 0, misses_inconclusive = 0;
  // Our tally rows of the publication's profile judged against its raw counts by the printed
  // tables' test (verify::compare_tallies: Fisher-Freeman-Halton, Benjamini-Hochberg at alpha):
  // rows judged, rows agreeing, and the differing ones named.
  int tally_rows = 0, tally_rows_agreeing = 0;
  std::vector<std::string> tally_rows_differing;
  friend bool operator==(const TrialComparison&, const TrialComparison&) = default;
};

void to_json(OrderedJson& j, const StatisticComparison& s);
void from_json(const OrderedJson& j, StatisticComparison& s);
void to_json(OrderedJson& j, const CurveComparison& c);
void from_json(const OrderedJson& j, CurveComparison& c);
void to_json(OrderedJson& j, const TrialComparison& t);
void from_json(const OrderedJson& j, TrialComparison& t);

}  // namespace vaup::dataset
