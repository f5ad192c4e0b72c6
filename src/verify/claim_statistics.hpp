#pragma once

#include <array>
#include <cstdint>
#include <vector>

// The statistics that judge the thesis's claims (src/verify/claims.hpp), beside those of the
// table-by-table verification (statistics.hpp). Each is a textbook statistic a reader can
// recompute outside this program: R's chisq.test and prop.trend.test give the same numbers.
namespace vaup::verify {

// Pearson's chi-square test of homogeneity of an r x 4 table of outcome tallies (one row per
// setting of a sweep): are the rows draws from one outcome distribution? Columns that are zero
// in every row are dropped first, so df = (rows - 1)(non-zero columns - 1).
struct Homogeneity {
  double statistic = 0;     // X^2 = sum (O - E)^2 / E
  int df = 0;               // 0 when one row or one non-zero column: nothing can differ
  double p_asymptotic = 1;  // P(chi^2_df >= X^2) (Boost.Math)
  // Permutation p-value given the margins: the trials' outcomes pooled and dealt back to the
  // rows `permutations` times at random (seeded), p = (1 + #{X^2* >= X^2}) / (1 + B), as
  // R's chisq.test(simulate.p.value = TRUE) computes it; small expected counts do not bias it.
  double p_permutation = 1;
  int permutations = 0;
};
Homogeneity homogeneity_test(const std::vector<std::array<int, 4>>& rows, int permutations,
                             std::uint64_t seed);

// The upper tail of the chi-square distribution with df degrees of freedom (Boost.Math).
double chi_square_upper(double x, int df);

// The Cochran-Armitage test for a trend in proportions: `events[i]` of `trials[i]` at score
// `scores[i]`; z > 0 when the proportion rises with the score. Two-sided normal p-value, as
// R's prop.trend.test (whose chi-square is z^2). z = 0, p = 1 when the pooled proportion is 0
// or 1 or the scores do not vary.
struct Trend {
  double z = 0;
  double p = 1;
};
Trend cochran_armitage(const std::vector<int>& events, const std::vector<int>& trials,
                       const std::vector<double>& scores);

}  // namespace vaup::verify
