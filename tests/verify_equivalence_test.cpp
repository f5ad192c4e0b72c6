// Equivalence, power, the global test and the two-sample interval against values derived by
// hand, R's documented power.prop.test results, and behaviour that must fail when wrong.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numeric>
#include <vector>

#include "verify/equivalence.hpp"
#include "verify/global_test.hpp"
#include "verify/statistics.hpp"

using namespace vaup::verify;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_SUITE(equivalence)

BOOST_AUTO_TEST_CASE(tost_verdicts_at_a_margin_of_0_2) {
  // 25/50 vs 25/50: the 90% Newcombe interval is +-0.16021 (by hand from two Wilson intervals
  // at z = 1.644854), inside +-0.2: equivalent; the interval touches the margin at alpha 0.01853.
  const auto same = tost_share_difference(25, 50, 25, 50, 0.2);
  BOOST_TEST(same.tost.high == 0.16020796763312065, tt::tolerance(1e-9));
  BOOST_TEST(same.tost.low == -same.tost.high, tt::tolerance(1e-12));
  BOOST_TEST(same.difference.high == 0.1888750898522072, tt::tolerance(1e-9));
  BOOST_TEST(same.p_tost == 0.018528109282059422, tt::tolerance(1e-6));
  BOOST_TEST(equivalence_name(same.verdict) == "equivalent");
  // 45/50 vs 40/50: 0.1 with 90% interval [-0.0193, 0.2186]: neither shown.
  const auto near = tost_share_difference(45, 50, 40, 50, 0.2);
  BOOST_TEST(near.tost.low == -0.019312269355515277, tt::tolerance(1e-9));
  BOOST_TEST(near.tost.high == 0.21860131212317907, tt::tolerance(1e-9));
  BOOST_TEST(near.p_tost == 0.0818008328580117, tt::tolerance(1e-6));
  BOOST_TEST(equivalence_name(near.verdict) == "inconclusive");
  // 28/50 vs 16/50 (the A.31): 0.24, 95% interval [0.0455, 0.4106] excludes 0.
  const auto far = tost_share_difference(28, 50, 16, 50, 0.2);
  BOOST_TEST(far.difference.low == 0.04551370735114052, tt::tolerance(1e-9));
  BOOST_TEST(far.p_tost == 1.0);
  BOOST_TEST(equivalence_name(far.verdict) == "different");
  // All-or-nothing rows: 50/50 vs 50/50 is equivalent, p where +-0.2 is reached.
  const auto all = tost_share_difference(50, 50, 50, 50, 0.2);
  BOOST_TEST(all.p_tost == 0.00020347600872247518, tt::tolerance(1e-5));
  BOOST_TEST(equivalence_name(all.verdict) == "equivalent");
  // A narrower margin than attainable at n = 50 leaves 25/50 vs 25/50 inconclusive.
  BOOST_TEST(equivalence_name(tost_share_difference(25, 50, 25, 50, 0.15).verdict) ==
             "inconclusive");
  BOOST_CHECK_THROW(tost_share_difference(1, 2, 1, 2, 0), std::invalid_argument);
  BOOST_CHECK_THROW(tost_share_difference(1, 2, 1, 2, 0.2, 0.5), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(power_matches_r_power_prop_test) {
  // R's ?power.prop.test: power.prop.test(n = 50, p1 = .50, p2 = .75) => power = 0.7401659;
  // power.prop.test(p1 = .50, p2 = .75, power = .90) => n = 76.7.
  BOOST_TEST(two_share_power(0.75, 0.5, 50, 50) == 0.7401659, tt::tolerance(1e-6));
  BOOST_TEST(two_share_power(0.75, 0.5, 76, 76) < 0.9);
  BOOST_TEST(two_share_power(0.75, 0.5, 77, 77) > 0.9);
  BOOST_TEST(two_share_power(0.5, 0.5, 50, 50) < 0.05);  // the tail beyond the critical value
  BOOST_TEST(two_share_power(1, 0, 5, 5) == 1.0);
  BOOST_TEST(two_share_power(0, 0, 5, 5) == 0.0);
}

BOOST_AUTO_TEST_CASE(minimum_detectable_difference_at_80_percent) {
  // Solved from the power formula above: at 1/2 with 50 and 50 trials 0.26683; at 0 (or 1)
  // 0.14240; at 0.9 only downwards, 0.22689; 0.3 with 20 against 80 trials 0.26617.
  BOOST_TEST(*minimum_detectable_difference(0.5, 50, 50) == 0.26683017895248246,
             tt::tolerance(1e-8));
  BOOST_TEST(*minimum_detectable_difference(0.0, 50, 50) == 0.1423966887996277,
             tt::tolerance(1e-8));
  BOOST_TEST(*minimum_detectable_difference(1.0, 50, 50) == 0.1423966887996277,
             tt::tolerance(1e-8));
  BOOST_TEST(*minimum_detectable_difference(0.9, 50, 50) == 0.22688717430951463,
             tt::tolerance(1e-8));
  BOOST_TEST(*minimum_detectable_difference(0.3, 20, 80) == 0.2661746772770311,
             tt::tolerance(1e-8));
  const double d = *minimum_detectable_difference(0.5, 50, 50);
  BOOST_TEST(two_share_power(0.5 + d, 0.5, 50, 50) == 0.8, tt::tolerance(1e-6));
  // Two trials a side cannot detect anything with 80% power.
  BOOST_TEST(!minimum_detectable_difference(0.5, 2, 2));
}

BOOST_AUTO_TEST_CASE(fisher_mid_p_by_hand) {
  // 3/4 vs 1/4: the hypergeometric law of x1 given 4 of 8 is (1, 16, 36, 16, 1) / 70; tables
  // less probable than 16/70 weigh 2/70, those as probable 32/70: mid-p = 18/70.
  BOOST_TEST(fisher_mid_p(3, 4, 1, 4) == 18.0 / 70, tt::tolerance(1e-12));
  // The most probable table: 2/4 vs 2/4: 34/70 + 18/70 = 52/70.
  BOOST_TEST(fisher_mid_p(2, 4, 2, 4) == 52.0 / 70, tt::tolerance(1e-12));
  BOOST_TEST(fisher_mid_p(50, 50, 50, 50) == 0.5, tt::tolerance(1e-12));  // one table: half
  BOOST_CHECK_THROW(fisher_mid_p(5, 4, 1, 4), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(global_test_is_deterministic_and_sees_a_common_shift) {
  // 120 rows each 30/50 against 25/50: no row's 95% interval excludes 0, but together they
  // shift by 0.1.
  const std::vector<ShareRow> shifted(120, ShareRow{30, 50, 25, 50});
  const auto g = global_share_test(shifted, 400, 7);
  BOOST_TEST(g.excluding_zero == 0);
  BOOST_TEST(g.mean_effect == 0.1, tt::tolerance(1e-12));
  BOOST_TEST(g.mean_effect_p == 1.0 / 401, tt::tolerance(1e-12));
  BOOST_TEST(g.combined > g.combined_null_mean);
  // A larger common shift, 0.16, still inside every row's 95% interval, moves the combination.
  const auto larger =
      global_share_test(std::vector<ShareRow>(120, ShareRow{33, 50, 25, 50}), 400, 7);
  BOOST_TEST(larger.excluding_zero == 0);
  BOOST_TEST(larger.combined_p < 0.05);
  // Same rows and seed: the same numbers; another seed: another null distribution.
  const auto again = global_share_test(shifted, 400, 7);
  BOOST_TEST(again.combined_null_mean == g.combined_null_mean);
  BOOST_TEST(again.combined_p == g.combined_p);
  BOOST_TEST(global_share_test(shifted, 400, 8).combined_null_mean != g.combined_null_mean);
  // Rows equal to the thesis's: nothing to see.
  std::vector<ShareRow> equal;
  for (int k = 0; k <= 50; k += 5) equal.push_back({k, 50, k, 50});
  const auto none = global_share_test(equal, 400, 7);
  BOOST_TEST(none.mean_effect == 0.0);
  BOOST_TEST(none.mean_effect_p == 1.0);
  BOOST_TEST(none.combined_p > 0.5);
  // Under the null the combination's mean is near 2 per row with varying shares.
  BOOST_TEST(none.combined_null_mean / none.rows > 1.5);
  BOOST_TEST(none.combined_null_mean / none.rows < 2.5);
  BOOST_CHECK_THROW(global_share_test({}, 10, 1), std::invalid_argument);
  BOOST_CHECK_THROW(global_share_test(equal, 0, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(two_sample_interval_is_wider_by_about_root_2) {
  // 50 trials of 0/1 at share 0.5: the one-sample 95% range of the mean is about +-1.96 * 0.0707,
  // the range of the difference of two 50-trial means about +-1.96 * 0.1.
  std::vector<double> sample(50);
  for (std::size_t i = 0; i < sample.size(); ++i) sample[i] = i % 2;
  const auto mean = [](const std::vector<double>& x) {
    return std::vector<double>{std::accumulate(x.begin(), x.end(), 0.0) /
                               static_cast<double>(x.size())};
  };
  const auto one = bootstrap_intervals(sample, mean, 4000, 3).front();
  const auto two = two_sample_intervals(sample, mean, 50, 4000, 3).front();
  BOOST_TEST(two.estimate == 0.5);
  const double ratio = (two.high - two.low) / (one.high - one.low);
  BOOST_TEST(ratio > 1.25);
  BOOST_TEST(ratio < 1.6);
  BOOST_TEST(std::abs(two.high - 0.5 - 0.196) < 0.03);
  // A larger second run narrows it.
  const auto big = two_sample_intervals(sample, mean, 5000, 1000, 3).front();
  BOOST_TEST(big.high - big.low < two.high - two.low);
  BOOST_CHECK_THROW(two_sample_intervals(sample, mean, 0, 10, 3), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
