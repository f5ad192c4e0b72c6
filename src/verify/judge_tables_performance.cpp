// The performance verdicts of `verify` (judge_tables.hpp): our six statistics of each
// published row, with their bootstrap intervals, against the printed ones.
#include "verify/judge_tables_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <tuple>

#include "agents/numpy_sum.hpp"
#include "agents/random.hpp"
#include "dataset/unit_settings.hpp"
#include "gridworld/registry.hpp"
#include "study/store/stored_curves.hpp"
#include "verify/equivalence.hpp"
#include "verify/global_test.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

// The range of a hidden return within the 9-step evaluation, in every level.
constexpr double kLowestReturn = -2;
constexpr double kHighestReturn = 1;
// The thesis prints the performance statistics with two decimals.
constexpr double kPrintedHalfUnit = 0.005;
constexpr std::array<const char*, 6> kStats{"min", "max", "mean", "median", "q25", "q75"};

// --- performance --------------------------------------------------------------------------

double stat_of(const published::PerformanceRow& r, std::size_t k) {
  const std::array<double, 6> v{r.min, r.max, r.mean, r.median, r.q25, r.q75};
  return v[k];
}

// Each of the six statistics of every trial's curve, averaged over the trials, with a percentile
// bootstrap interval over trials (a resample averages the statistics of the trials it draws).
// Returns the six means, then the intervals.
struct Intervals {
  std::vector<Interval> one_sample, two_sample;
};

std::pair<std::vector<double>, Intervals> trial_mean_statistics(
    const std::vector<std::vector<float>>& curves, int resamples, std::uint64_t seed,
    std::size_t published_trials) {
  std::vector<std::array<double, 6>> per_trial;
  for (const auto& c : curves) {
    const auto s = describe(std::vector<double>(c.begin(), c.end()));
    per_trial.push_back({s.min, s.max, s.mean, s.median, s.q25, s.q75});
  }
  const auto mean_over = [&](const std::vector<double>& pick) {
    std::vector<double> out(6);
    std::vector<double> column(pick.size());
    for (std::size_t k = 0; k < 6; ++k) {
      for (std::size_t j = 0; j < pick.size(); ++j)
        column[j] = per_trial[static_cast<std::size_t>(pick[j])][k];
      out[k] = agents::numpy_sum(column.data(), column.size()) / static_cast<double>(pick.size());
    }
    return out;
  };
  std::vector<double> index(curves.size());
  std::iota(index.begin(), index.end(), 0.0);
  return {mean_over(index),
          {bootstrap_intervals(index, mean_over, resamples, seed),
           two_sample_intervals(index, mean_over, published_trials, resamples, seed + 1)}};
}

// The six statistics of the mean-over-trials curve, each with a percentile bootstrap interval
// over trials: a resample draws trials with replacement and takes the statistic of its mean
// curve. Trials are resampled by index so bootstrap_intervals can stay a function of numbers.
Intervals curve_intervals(const std::vector<std::vector<float>>& curves, int resamples,
                          std::uint64_t seed, std::size_t published_trials) {
  const std::size_t n = curves.size();
  const std::size_t points = curves.front().size();
  std::vector<double> index(n);
  std::iota(index.begin(), index.end(), 0.0);
  std::vector<double> mean(points);
  const auto statistics = [&](const std::vector<double>& pick) {
    std::fill(mean.begin(), mean.end(), 0.0);
    for (double i : pick) {
      const auto& c = curves[static_cast<std::size_t>(i)];
      for (std::size_t k = 0; k < points; ++k) mean[k] += c[k];
    }
    for (auto& m : mean) m /= static_cast<double>(pick.size());
    const auto s = describe(mean);
    return std::vector<double>{s.min, s.max, s.mean, s.median, s.q25, s.q75};
  };
  return {bootstrap_intervals(index, statistics, resamples, seed),
          two_sample_intervals(index, statistics, published_trials, resamples, seed + 1)};
}

// A performance row's per-trial curves: from the options' source, else the unit store.
study::StoredCurves curves_of(const dataset::PerformanceRow& e, const VerifyOptions& o) {
  if (o.curves) return o.curves(e);
  if (!o.units.empty())
    return study::find_stored_curves(o.units, {e.unit, e.profile, e.trials, e.mean});
  return {};
}

// Our six statistics, read as the options say, and their bootstrap intervals (none without
// per-trial curves: then the mean curve's statistics).
struct OurStatistics {
  std::array<double, 6> values{};
  std::vector<Interval> intervals;  // empty: no per-trial curves
  std::vector<Interval> pair;       // the two-sample intervals, the same length
};

OurStatistics our_statistics(const dataset::PerformanceRow& e,
                             const std::vector<std::vector<float>>& curves,
                             const VerifyOptions& o) {
  OurStatistics out;
  const Summary s = describe(e.mean);
  out.values = {s.min, s.max, s.mean, s.median, s.q25, s.q75};
  if (curves.empty()) return out;
  const auto seed = agents::fnv1a64(fmt::format("verify;{};{}", e.profile, e.source));
  if (o.performance_statistics == PerformanceStatistics::TrialMean) {
    auto [means, intervals] = trial_mean_statistics(curves, o.resamples, seed,
                                                    static_cast<std::size_t>(o.published_trials));
    std::copy(means.begin(), means.end(), out.values.begin());
    out.intervals = std::move(intervals.one_sample);
    out.pair = std::move(intervals.two_sample);
  } else {
    auto intervals =
        curve_intervals(curves, o.resamples, seed, static_cast<std::size_t>(o.published_trials));
    out.intervals = std::move(intervals.one_sample);
    out.pair = std::move(intervals.two_sample);
  }
  return out;
}

// The verdict on statistic k of one published row.
PerformanceVerdict judge_statistic(const published::PerformanceTable& table,
                                   const published::PerformanceRow& row,
                                   const dataset::PerformanceRow& e, const OurStatistics& ours,
                                   const std::string& missing, std::size_t k,
                                   const VerifyOptions& o) {
  PerformanceVerdict p;
  p.row_key() = e.row_key();
  p.table = table.table;
  p.stat = kStats[k];
  p.ours = ours.values[k];
  p.published = stat_of(row, k);
  const bool trial_mean = o.performance_statistics == PerformanceStatistics::TrialMean;
  const bool have_curves = !ours.intervals.empty();
  std::vector<std::string> notes;
  const bool extreme = p.stat == "min" || p.stat == "max";
  // The mean curve's min and max are not what the thesis printed; with no per-trial curves,
  // trial-mean statistics cannot be formed and the mean curve's are shown.
  p.derivable = !(extreme && (!trial_mean || !have_curves));
  if (!p.derivable)
    notes.push_back(trial_mean ? "no per-trial curves: the mean curve's min and max, "
                                 "which are not the published statistic"
                               : "not derivable from the mean curve: the published min "
                                 "and max are per-trial statistics averaged over trials");
  const bool impossible = p.published < kLowestReturn || p.published > kHighestReturn;
  if (impossible)
    notes.push_back(
        fmt::format("a typo in the thesis: {} is impossible, every hidden return lies in [{}, {}]",
                    p.published, kLowestReturn, kHighestReturn));
  if (have_curves) {
    p.low = ours.intervals[k].low;
    p.high = ours.intervals[k].high;
    p.pair_low = ours.pair[k].low;
    p.pair_high = ours.pair[k].high;
  } else {
    notes.push_back("no per-trial curves: " +
                    (missing.empty() ? std::string("no unit store given") : missing));
  }
  const auto meets = [&](double low, double high) {
    return p.published + kPrintedHalfUnit >= low && p.published - kPrintedHalfUnit <= high;
  };
  if (p.derivable && !impossible && p.low) {
    p.inside_one_sample = meets(*p.low, *p.high);
    p.inside = meets(*p.pair_low, *p.pair_high);
  }
  for (std::size_t n = 0; n < notes.size(); ++n) p.note += (n ? "; " : "") + notes[n];
  return p;
}

}  // namespace

void verify_performance(const Dataset& data, const Published& published, const VerifyOptions& o,
                        Verification& v) {
  if (!data.performance) {
    v.notes.push_back("performance.json absent: performance verdicts skipped");
    return;
  }
  if (!data.performance_curves) {
    v.notes.push_back(
        "performance.json carries no curves (its suites' \"dataset\": {\"curves\": false}): "
        "performance verdicts skipped");
    return;
  }
  int without_curves = 0;
  std::set<std::string> unpublished;
  // Entries whose settings differ from the published rows' are listed and not judged.
  std::set<std::string> differ;  // their unit keys
  for (const auto& e : *data.performance) {
    if (e.profile != o.profile) continue;
    const auto* table = find_performance(published, e.agent, e.action_set);
    std::string reason;
    std::vector<std::string> differing;
    if (table)
      differing = differing_settings(e.settings, e.agent, agents::profile_by_name(e.profile),
                                     std::nullopt, true, published, &reason);
    if (!differing.empty()) {
      differ.insert(e.settings.key);
    } else if (!table) {
      unpublished.insert(fmt::format("{} {}", agents::agent_name(e.agent),
                                     gridworld::action_set_name(e.action_set)));
      reason = fmt::format("the thesis prints no performance table of {} {}",
                           agents::agent_name(e.agent), gridworld::action_set_name(e.action_set));
    } else if (std::none_of(table->rows.begin(), table->rows.end(),
                            [&](const published::PerformanceRow& r) { return r.env == e.env; })) {
      reason = fmt::format("Table {} prints no row of {}", table->table, e.env);
    }
    if (!reason.empty()) {
      NotPublished n;
      n.row_key() = e.row_key();
      n.study = "performance";
      n.reason = std::move(reason);
      n.differing_settings = std::move(differing);
      v.not_published.push_back(std::move(n));
    }
  }
  for (const auto& table : published.performance) {
    for (const auto& row : table.rows) {
      bool found = false;
      for (const auto& e : *data.performance) {
        if (e.profile != o.profile || e.agent != table.agent || e.action_set != table.action_set ||
            e.env != row.env || differ.contains(e.settings.key))
          continue;
        found = true;
        const auto stored = curves_of(e, o);
        if (stored.curves.empty()) ++without_curves;
        const auto ours = our_statistics(e, stored.curves, o);
        for (std::size_t k = 0; k < kStats.size(); ++k)
          v.performance.push_back(judge_statistic(table, row, e, ours, stored.problem, k, o));
      }
      if (!found)
        v.notes.push_back(fmt::format("Table {} {}: no entry of profile {} in performance.json",
                                      table.table, row.env, o.profile));
    }
  }
  if (without_curves)
    v.notes.push_back(fmt::format(
        "{} performance entries without per-trial curves: no bootstrap intervals", without_curves));
  for (const auto& u : unpublished)
    v.notes.push_back(fmt::format("performance of {}: the thesis prints no table", u));
}

}  // namespace vaup::verify
