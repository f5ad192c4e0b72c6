#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "study/statistics/curve_statistics.hpp"

namespace vaup::verify {

// The statistics the verification uses to compare our tallies and performances with the
// published ones. Each follows a named reference implementation (R or numpy) so a reader can
// reproduce any number in the report outside this program.

// Exact Fisher-Freeman-Halton test of homogeneity of a 2x4 table (row a: ours, row b:
// published): the probability, given all margins, of a table at most as probable as the
// observed one. Ties within R's relative tolerance 1e-7 count as "at most as probable", as in
// R's fisher.test. Zero columns are allowed; identical rows give 1.
double fisher_freeman_halton(const std::array<int, 4>& a, const std::array<int, 4>& b);

// Benjamini-Hochberg adjusted p-values, exactly R's p.adjust(p, method = "BH"): monotone, capped
// at 1, in the original order.
std::vector<double> benjamini_hochberg(const std::vector<double>& p);
// Holm's step-down adjusted p-values, exactly R's p.adjust(p, method = "holm"): monotone,
// capped at 1, in the original order.
std::vector<double> holm(const std::vector<double>& p);

struct Interval {
  double estimate = 0;
  double low = 0;
  double high = 0;
};

// The standard normal quantile (Wichura's AS 241, as R's qnorm); p in (0, 1).
double normal_quantile(double p);

// x/n with Wilson's score interval (Newcombe 1998, method 3); n >= 1.
Interval wilson_interval(int x, int n, double level = 0.95);

// x1/n1 - x2/n2 with Newcombe's hybrid score interval (1998, method 10): built from the two
// Wilson intervals, so it stays inside [-1, 1] and is not degenerate at 0/n or n/n.
Interval share_difference(int x1, int n1, int x2, int n2, double level = 0.95);

// The performance tables' six statistics and np.percentile, with numpy semantics: the study
// layer's implementation (the dataset writer uses it too), so both agree to the last bit.
using Summary = study::CurveStatistics;
using study::describe;
using study::percentile;

// Percentile bootstrap: the statistic on `resamples` resamples drawn with replacement from a
// vaup::agents::Rng seeded with `seed`, so the interval is the same on every run; the
// estimate is the statistic of the sample itself.
Interval bootstrap_interval(const std::vector<double>& sample,
                            std::function<double(const std::vector<double>&)> statistic,
                            int resamples, std::uint64_t seed, double level = 0.95);

// The same for several statistics of each resample at once (one interval per statistic, the
// resamples those of bootstrap_interval with the same seed): the cost is in the resampling.
std::vector<Interval> bootstrap_intervals(
    const std::vector<double>& sample,
    std::function<std::vector<double>(const std::vector<double>&)> statistics, int resamples,
    std::uint64_t seed, double level = 0.95);

// Where a second, independent run would land: the statistics of one resample of `n_other`
// trials minus those of another of sample.size() trials, both drawn with replacement from
// `sample` (the trials' stand-in for the law both runs come from), over `resamples` seeded
// draws. Interval k is the estimate (statistic k of the sample) plus the 95% percentile range
// of that difference: a published value from its own run of n_other trials lies outside it with
// probability about 1 - level when both runs share one law. Each statistic takes the sample's
// values picked by a resample (the indices are resampled, so any per-trial record works).
std::vector<Interval> two_sample_intervals(
    const std::vector<double>& sample,
    std::function<std::vector<double>(const std::vector<double>&)> statistics, std::size_t n_other,
    int resamples, std::uint64_t seed, double level = 0.95);

}  // namespace vaup::verify
