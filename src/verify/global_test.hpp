#pragma once

#include <cstdint>
#include <vector>

#include "dataset/verification.hpp"

namespace vaup::verify {

// One row's share of the best outcome: ours x1 of n1 trials, the thesis's x2 of n2.
struct ShareRow {
  int x1 = 0, n1 = 0, x2 = 0, n2 = 0;
};

// The two-sided mid-p of Fisher's exact test of x1/n1 = x2/n2 (the hypergeometric law of x1
// given both margins): the probability of the tables less probable than the observed one plus
// half that of the tables as probable (within a relative 1e-7, as R's fisher.test). Under the
// null its mean is 1/2 even for discrete tables, where an exact p-value is conservative.
double fisher_mid_p(int x1, int n1, int x2, int n2);

// Whether ours and the thesis's shares differ systematically across all rows, which no
// row-by-row test can see when each row's difference is small: three statistics, each against
// its distribution under the null that every row's two samples share one share (estimated by
// the row's pooled share), from a parametric bootstrap drawing both samples of every row
// independently (binomial, by inversion of the CDF with a vaup::agents::Rng seeded by `seed`,
// so the same rows and seed give the same answer on every machine).
// The record verification.json keeps (dataset::GlobalTestRecord): rows, resamples, seed;
// Fisher's combination -2 sum log(mid-p) (large when many rows differ a little or few a lot)
// with its null mean and p; the mean over rows of ours - published share (a shift common to the
// rows, two-sided) and its p; the rows whose Newcombe 95% interval excludes 0, against the
// number expected by chance, and its p.
using GlobalTest = dataset::GlobalTestRecord;

// p-values are (1 + #{null statistic >= observed}) / (1 + resamples). Throws
// std::invalid_argument for no rows, a row without trials or resamples < 1.
GlobalTest global_share_test(const std::vector<ShareRow>& rows, int resamples, std::uint64_t seed);

}  // namespace vaup::verify
