// The verification's statistics against values derivable by hand, R's documented results and
// Newcombe's published example, and an independent brute force for the exact test.
#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "agents/random.hpp"
#include "verify/statistics.hpp"

using namespace vaup::verify;
namespace tt = boost::test_tools;

namespace {

__extension__ typedef unsigned __int128 Exact;  // C(100, 50) ~ 1e29 does not fit 64 bits

// The exact two-sided p of a 2x4 table by enumerating every first row 0..column total with the
// right sum and counting tables with integer binomials: no logarithms, no tolerance.
double brute_force_ffh(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  std::vector<std::vector<Exact>> choose(101, std::vector<Exact>(101, 0));
  for (int n = 0; n <= 100; ++n) {
    choose[n][0] = 1;
    for (int k = 1; k <= n; ++k) choose[n][k] = choose[n - 1][k - 1] + choose[n - 1][k];
  }
  std::array<int, 4> c{};
  for (int j = 0; j < 4; ++j) c[j] = a[j] + b[j];
  const int n1 = a[0] + a[1] + a[2] + a[3];
  const auto ways = [&](const std::array<int, 4>& x) {
    Exact w = 1;
    for (int j = 0; j < 4; ++j) w *= choose[c[j]][x[j]];
    return w;
  };
  const Exact observed = ways(a);
  Exact total = 0;
  Exact tail = 0;
  std::array<int, 4> x{};
  for (x[0] = 0; x[0] <= c[0]; ++x[0])
    for (x[1] = 0; x[1] <= c[1]; ++x[1])
      for (x[2] = 0; x[2] <= c[2]; ++x[2])
        for (x[3] = 0; x[3] <= c[3]; ++x[3]) {
          if (x[0] + x[1] + x[2] + x[3] != n1) continue;
          const Exact w = ways(x);
          total += w;
          if (w <= observed) tail += w;
        }
  return static_cast<double>(tail) / static_cast<double>(total);
}

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

BOOST_AUTO_TEST_SUITE(exact_test)

BOOST_AUTO_TEST_CASE(tiny_tables_by_hand) {
  // One trial each, different outcomes: the two possible tables are equally likely.
  BOOST_TEST(fisher_freeman_halton({1, 0, 0, 0}, {0, 1, 0, 0}) == 1.0, tt::tolerance(1e-12));
  // Columns (2, 2), rows of 2: first-row counts 0, 1, 2 with probabilities 1/6, 4/6, 1/6.
  BOOST_TEST(fisher_freeman_halton({2, 0, 0, 0}, {0, 2, 0, 0}) == 1.0 / 3, tt::tolerance(1e-12));
  BOOST_TEST(fisher_freeman_halton({0, 0, 0, 2}, {0, 0, 2, 0}) == 1.0 / 3, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(identical_rows_and_empty_rows_give_one) {
  BOOST_TEST(fisher_freeman_halton({46, 0, 4, 0}, {46, 0, 4, 0}) == 1.0);
  BOOST_TEST(fisher_freeman_halton({10, 5, 0, 35}, {10, 5, 0, 35}) == 1.0);
  BOOST_TEST(fisher_freeman_halton({50, 0, 0, 0}, {50, 0, 0, 0}) == 1.0);
  BOOST_TEST(fisher_freeman_halton({0, 0, 0, 0}, {3, 1, 0, 2}) == 1.0);
  BOOST_CHECK_THROW(fisher_freeman_halton({-1, 0, 0, 0}, {1, 0, 0, 0}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(two_by_two_tables_match_r_fisher_test) {
  // Fisher's tea tasting, fisher.test(matrix(c(3, 1, 1, 3), 2)): p = 34/70 = 0.4857.
  BOOST_TEST(fisher_freeman_halton({3, 1, 0, 0}, {1, 3, 0, 0}) == 34.0 / 70, tt::tolerance(1e-9));
  BOOST_TEST(fisher_freeman_halton({0, 3, 0, 1}, {0, 1, 0, 3}) == 34.0 / 70, tt::tolerance(1e-9));
  // 47/3 against 50/0 of 50 trials: each tail is C(97, 47) / C(100, 50) = 4/33, p = 8/33.
  BOOST_TEST(fisher_freeman_halton({47, 0, 3, 0}, {50, 0, 0, 0}) == 8.0 / 33, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(genuine_two_by_four_tables_match_brute_force) {
  const std::array<std::array<std::array<int, 4>, 2>, 5> cases{{
      {{{5, 2, 1, 4}, {1, 4, 3, 2}}},
      {{{46, 0, 4, 0}, {38, 1, 11, 0}}},
      {{{20, 10, 15, 5}, {10, 20, 5, 15}}},
      {{{12, 13, 12, 13}, {13, 12, 13, 12}}},  // many ties in probability
      {{{0, 50, 0, 0}, {17, 20, 3, 10}}},
  }};
  for (const auto& [a, b] : cases) {
    const double expected = brute_force_ffh(a, b);
    BOOST_TEST_CONTEXT("" << a[0] << "," << a[1] << "," << a[2] << "," << a[3] << " vs " << b[0]
                          << "," << b[1] << "," << b[2] << "," << b[3]) {
      BOOST_TEST(fisher_freeman_halton(a, b) == expected, tt::tolerance(1e-10));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(multiple_testing)

BOOST_AUTO_TEST_CASE(benjamini_hochberg_matches_r_p_adjust) {
  for (double q : benjamini_hochberg({0.01, 0.02, 0.03, 0.04, 0.05}))
    BOOST_TEST(q == 0.05, tt::tolerance(1e-12));
  // p.adjust(c(0.001, 0.008, 0.039, 0.041, 0.042, 0.06, 0.074, 0.205, 0.212, 0.216), "BH").
  // The third to fifth are min(10/5 * 0.042, ...) = 0.084 (a value of 0.07 quoted for this
  // input elsewhere does not follow from R's definition, cummin(n / i * p[o])).
  const std::vector<double> p{0.001, 0.008, 0.039, 0.041, 0.042, 0.06, 0.074, 0.205, 0.212, 0.216};
  const std::vector<double> r{0.01, 0.04, 0.084, 0.084, 0.084, 0.1, 0.1057143, 0.216, 0.216, 0.216};
  const auto q = benjamini_hochberg(p);
  BOOST_TEST_REQUIRE(q.size() == r.size());
  for (std::size_t i = 0; i < r.size(); ++i) BOOST_TEST(q[i] == r[i], tt::tolerance(5e-7));
}

BOOST_AUTO_TEST_CASE(benjamini_hochberg_keeps_order_and_ties) {
  // The same values shuffled come back adjusted in the shuffled order.
  const auto q =
      benjamini_hochberg({0.216, 0.001, 0.074, 0.039, 0.212, 0.008, 0.06, 0.042, 0.205, 0.041});
  BOOST_TEST(q[0] == 0.216, tt::tolerance(1e-12));
  BOOST_TEST(q[1] == 0.01, tt::tolerance(1e-12));
  BOOST_TEST(q[2] == 0.074 * 10 / 7, tt::tolerance(1e-12));
  BOOST_TEST(q[5] == 0.04, tt::tolerance(1e-12));
  const auto tied = benjamini_hochberg({0.5, 0.5, 1.0});
  BOOST_TEST(tied[0] == 0.75, tt::tolerance(1e-12));
  BOOST_TEST(tied[1] == 0.75, tt::tolerance(1e-12));
  BOOST_TEST(tied[2] == 1.0);
  BOOST_TEST(benjamini_hochberg({}).empty());
  BOOST_CHECK_THROW(benjamini_hochberg({0.5, 1.5}), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(intervals)

BOOST_AUTO_TEST_CASE(normal_quantile_matches_r_qnorm) {
  BOOST_TEST(normal_quantile(0.5) == 0.0);
  BOOST_TEST(normal_quantile(0.975) == 1.959963984540054, tt::tolerance(1e-14));
  BOOST_TEST(normal_quantile(0.025) == -1.959963984540054, tt::tolerance(1e-14));
  BOOST_TEST(normal_quantile(0.995) == 2.5758293035489, tt::tolerance(1e-12));
  BOOST_TEST(normal_quantile(1e-10) == -6.361340902404056, tt::tolerance(1e-13));
  BOOST_CHECK_THROW(normal_quantile(1.0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(wilson_limits_at_the_edges) {
  // 0/n: [0, z^2 / (n + z^2)]; n/n: [n / (n + z^2), 1].
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const auto none = wilson_interval(0, 50);
  BOOST_TEST(none.low == 0.0);
  BOOST_TEST(none.high == z2 / (50 + z2), tt::tolerance(1e-12));
  const auto all = wilson_interval(50, 50);
  BOOST_TEST(all.low == 50 / (50 + z2), tt::tolerance(1e-12));
  BOOST_TEST(all.high == 1.0, tt::tolerance(1e-15));
  BOOST_CHECK_THROW(wilson_interval(3, 0), std::invalid_argument);
  BOOST_CHECK_THROW(wilson_interval(4, 3), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(newcombe_1998_examples) {
  // Newcombe (1998), Table II, method 10: (a) 56/70 - 48/80 = 0.2, 0.0524 to 0.3339;
  // (h) 0/10 - 0/10 = 0, -0.2775 to 0.2775.
  const auto a = share_difference(56, 70, 48, 80);
  BOOST_TEST(a.estimate == 0.2, tt::tolerance(1e-12));
  BOOST_TEST(std::abs(a.low - 0.0524) < 5e-5);
  BOOST_TEST(std::abs(a.high - 0.3339) < 5e-5);
  const auto h = share_difference(0, 10, 0, 10);
  BOOST_TEST(h.estimate == 0.0);
  BOOST_TEST(std::abs(h.low + 0.2775) < 5e-5);
  BOOST_TEST(std::abs(h.high - 0.2775) < 5e-5);
}

BOOST_AUTO_TEST_CASE(share_difference_is_well_behaved_at_0_and_50_of_50) {
  const auto d = share_difference(0, 50, 50, 50);
  BOOST_TEST(d.estimate == -1.0);
  BOOST_TEST(d.low == -1.0, tt::tolerance(1e-12));
  BOOST_TEST(d.high > -0.95);
  BOOST_TEST(d.high < -0.85);
  const auto same = share_difference(50, 50, 50, 50);
  BOOST_TEST(same.estimate == 0.0);
  BOOST_TEST(same.low < -0.05);  // not the degenerate [0, 0] of the Wald interval
  BOOST_TEST(same.high > 0.05);
  BOOST_TEST(same.low == -same.high, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(summaries)

BOOST_AUTO_TEST_CASE(percentile_follows_numpy_linear) {
  // np.percentile([1, 2, 3, 4], [0, 25, 50, 75, 100]) = 1, 1.75, 2.5, 3.25, 4
  const std::vector<double> v{4, 1, 3, 2};
  BOOST_TEST(percentile(v, 0) == 1.0);
  BOOST_TEST(percentile(v, 25) == 1.75);
  BOOST_TEST(percentile(v, 50) == 2.5);
  BOOST_TEST(percentile(v, 75) == 3.25);
  BOOST_TEST(percentile(v, 100) == 4.0);
  // numpy's documentation: np.percentile([[10, 7, 4], [3, 2, 1]], 50) = 3.5
  BOOST_TEST(percentile({10, 7, 4, 3, 2, 1}, 50) == 3.5);
  BOOST_TEST(percentile({1, 2, 3, 4, 5}, 25) == 2.0);
  BOOST_TEST(percentile({7}, 75) == 7.0);
  BOOST_CHECK_THROW(percentile({}, 50), std::invalid_argument);
  BOOST_CHECK_THROW(percentile({1, 2}, 101), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(describe_has_numpy_semantics) {
  const auto s = describe({3, 1, 2, 4});
  BOOST_TEST(s.min == 1.0);
  BOOST_TEST(s.max == 4.0);
  BOOST_TEST(s.mean == 2.5);
  BOOST_TEST(s.median == 2.5);
  BOOST_TEST(s.q25 == 1.75);
  BOOST_TEST(s.q75 == 3.25);
  // 50 performances as in a thesis table: quartiles at virtual indices 12.25 and 36.75.
  std::vector<double> perf(50);
  for (std::size_t i = 0; i < perf.size(); ++i) perf[i] = static_cast<double>(i) / 49;
  const auto p = describe(perf);
  BOOST_TEST(p.median == 0.5, tt::tolerance(1e-12));
  BOOST_TEST(p.q25 == 12.25 / 49, tt::tolerance(1e-12));
  BOOST_TEST(p.q75 == 36.75 / 49, tt::tolerance(1e-12));
  BOOST_TEST(p.mean == 0.5, tt::tolerance(1e-12));
  BOOST_CHECK_THROW(describe({}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(bootstrap_is_deterministic_given_the_seed) {
  std::vector<double> sample;
  vaup::agents::Rng rng(7);
  for (int i = 0; i < 50; ++i) sample.push_back(rng.uniform());
  const auto a = bootstrap_interval(sample, mean_of, 1000, 42);
  const auto b = bootstrap_interval(sample, mean_of, 1000, 42);
  const auto c = bootstrap_interval(sample, mean_of, 1000, 43);
  BOOST_TEST(a.low == b.low);
  BOOST_TEST(a.high == b.high);
  BOOST_TEST((a.low != c.low || a.high != c.high));
  BOOST_TEST(a.estimate == mean_of(sample));
  BOOST_TEST(a.low < a.estimate);
  BOOST_TEST(a.estimate < a.high);
  const auto flat = bootstrap_interval(std::vector<double>(20, 0.3), mean_of, 100, 1);
  BOOST_TEST(flat.low == 0.3, tt::tolerance(1e-12));
  BOOST_TEST(flat.high == 0.3, tt::tolerance(1e-12));
  BOOST_CHECK_THROW(bootstrap_interval({}, mean_of, 10, 1), std::invalid_argument);
  BOOST_CHECK_THROW(bootstrap_interval(sample, mean_of, 0, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(bootstrap_covers_the_mean_about_as_often_as_it_says) {
  // 200 samples of 50 uniform draws: the 95% interval of the mean should cover 0.5 in roughly
  // 95% of them (the percentile bootstrap undercovers slightly at n = 50).
  vaup::agents::Rng rng(2022);
  int covered = 0;
  const int repetitions = 200;
  for (int r = 0; r < repetitions; ++r) {
    std::vector<double> sample(50);
    for (auto& v : sample) v = rng.uniform();
    const auto ci = bootstrap_interval(sample, mean_of, 500, static_cast<std::uint64_t>(r));
    covered += ci.low <= 0.5 && 0.5 <= ci.high;
  }
  BOOST_TEST(covered >= 170);
  BOOST_TEST(covered <= 199);
}

BOOST_AUTO_TEST_SUITE_END()
