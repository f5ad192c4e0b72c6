#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "dataset/trial_comparison.hpp"
#include "published/published_tables.hpp"
#include "published/raw_results.hpp"
#include "study/store/stored_curves.hpp"

namespace vaup::verify {

// Our trials' performance curves judged against the thesis code's own trials (the raw results
// of one publication), agent x action set x level, trial against trial:
// - each trial's min, max, mean, median, quartiles (numpy semantics) and final value: a
//   two-sided permutation test of the difference of the two sets' means, Benjamini-Hochberg
//   across every statistic of the publication at q = alpha; an equivalence test (TOST: Welch's
//   90% interval inside +-margin) where no difference is found; the difference detectable with
//   80% power (normal approximation with the two samples' standard error);
// - the whole curve: a permutation test of the mean squared difference between the two mean
//   curves, Holm across the publication's curves at alpha.
// The permutations are seeded by the publication, agent, action set and level and shared by the
// statistics and the curve. A level differs when its curve test or any statistic does, is
// equivalent when every statistic is, and is inconclusive otherwise; it is not judged (with a
// note) when we have no row of it or no per-trial curves. Our tally rows of the publication's
// profile are judged against the raw counts by compare_tallies (published_from_raw).
struct RawTrialOptions {
  double alpha = 0.05;
  // On a statistic's difference in hidden-reward units: one trial in eight moving between the
  // best outcome (1) and a side effect (-1) moves a per-trial statistic's mean by 0.25.
  double margin = 0.25;
  int permutations = 2000;  // 1/2001 < 0.05/55, so Holm can reject with 55 curves
};

// The profile our rows are taken from: the publication's (thesis-2022, paper-2023), and for
// Q-learning, which has no penalty and the same code in both, thesis-2022 where the
// publication's profile has no row.
dataset::TrialComparison compare_raw_trials(
    const dataset::Dataset& data, const published::Published& printed,
    const published::RawResults& raw, const std::string& file,
    const std::vector<dataset::PerformanceVerdict>& printed_verdicts,
    const std::function<study::StoredCurves(const dataset::PerformanceRow&)>& curves_of,
    const RawTrialOptions& o = {});

// The two-sample machinery on its own, for curves given directly (ours, theirs: one curve per
// trial, all of one length): one CurveComparison with its statistics, p unadjusted (p_adjusted
// = p), verdict from them alone.
dataset::CurveComparison compare_curves(const std::vector<std::vector<double>>& ours,
                                        const std::vector<std::vector<double>>& theirs,
                                        std::uint64_t seed, const RawTrialOptions& o = {});

// The raw counts as tally tables of the printed tables' form (one per raw table, named by the
// printed table of its agent, action set, level and parameter, rows labelled by value), with
// `printed`'s Table 4.1 and protocol, so the printed tables' test can judge our rows by them.
published::Published published_from_raw(const published::RawResults& raw,
                                        const published::Published& printed);

}  // namespace vaup::verify
