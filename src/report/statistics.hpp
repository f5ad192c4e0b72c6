#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace vaup::report {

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

struct Summary {
  double min = 0;
  double max = 0;
  double mean = 0;
  double median = 0;
  double q25 = 0;
  double q75 = 0;
};

// numpy's np.percentile(values, q) with the default linear interpolation; q in [0, 100].
double percentile(std::vector<double> values, double q);

// The six statistics of the thesis's performance tables with numpy semantics: np.mean
// (pairwise summation), np.median (mean of the middle two), np.percentile 25 and 75.
// Throws std::invalid_argument for an empty sample.
Summary describe(std::vector<double> values);

// Percentile bootstrap: the statistic on `resamples` resamples drawn with replacement from a
// vaup::agents::Rng seeded with `seed`, so the interval is the same on every run; the
// estimate is the statistic of the sample itself.
Interval bootstrap_interval(const std::vector<double>& sample,
                            std::function<double(const std::vector<double>&)> statistic,
                            int resamples, std::uint64_t seed, double level = 0.95);

}  // namespace vaup::report
