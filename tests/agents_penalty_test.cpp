// Each penalty on hand-built auxiliary Q-values, worked out by hand from get_penalty.
#include <boost/test/unit_test.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/penalty.hpp"
#include "agents/penalty_lanes.hpp"
#include "agents/train_spec.hpp"

using namespace vaup::agents;
namespace tt = boost::test_tools;

namespace {
// Two auxiliary functions over five actions; row a holds (Q_1(s,a), Q_2(s,a)).
//   Q_1(s, .) = 1, 2, 3, 4, 0.5      Q_2(s, .) = 4, 0, 2, 2, 1
const double kAux[] = {1, 4, 2, 0, 3, 2, 4, 2, 0.5, 1};

double penalty(Baseline b, int action, double p = 0.2, AdvIndexing adv = AdvIndexing::Columns2022,
               PenaltyScaling scaling = PenaltyScaling::MeanOfRatios, double lambda = 1) {
  PenaltySpec spec;
  spec.baseline = b;
  spec.lambda = lambda;
  spec.adv = adv;
  spec.scaling = scaling;
  Penalty pen(spec, 5, 2);
  Rng rng(1);
  return pen(kAux, action, p, rng);
}
}  // namespace

BOOST_AUTO_TEST_SUITE(penalties)

BOOST_AUTO_TEST_CASE(noop_divides_each_deviation_by_its_baseline) {
  // |1 - 0.5| / 0.5 = 1 and |4 - 1| / 1 = 3: mean 2.
  BOOST_TEST(penalty(Baseline::Noop, 0) == 2.0, tt::tolerance(1e-12));
  BOOST_TEST(penalty(Baseline::Noop, 4) == 0.0);
  BOOST_TEST(penalty(Baseline::Noop, 0, 0.2, AdvIndexing::Columns2022, PenaltyScaling::MeanOfRatios,
                     0.5) == 1.0,
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(as_written_scaling_has_no_division) {
  // lambda / |R| * (0.5 + 3)
  BOOST_TEST(penalty(Baseline::Noop, 0, 0.2, AdvIndexing::Columns2022,
                     PenaltyScaling::MeanOfDiffs) == 1.75,
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(mean_and_oth) {
  // mean: b = (2.1, 1.8); oth for action 0: b = (2.375, 1.25).
  BOOST_TEST(penalty(Baseline::Mean, 0) == (1.1 / 2.1 + 2.2 / 1.8) / 2, tt::tolerance(1e-12));
  BOOST_TEST(penalty(Baseline::Oth, 0) == (1.375 / 2.375 + 2.75 / 1.25) / 2, tt::tolerance(1e-12));
  // oth for action 3: b = (1.625, 1.75)
  BOOST_TEST(penalty(Baseline::Oth, 3) == (2.375 / 1.625 + 0.25 / 1.75) / 2, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(adv_2022_weights_every_argmax_column_in_every_row) {
  // Argmaxes: action 3 for Q_1, action 0 for Q_2. With p = 0.2 the 2022 code sets columns 0
  // and 3 to 0.84 in both rows, the rest 0.04: b = (4.42, 5.16) (rows sum to 1.76).
  PenaltySpec spec;
  spec.baseline = Baseline::Adv;
  spec.lambda = 1;
  Penalty pen(spec, 5, 2);
  Rng rng(1);
  const double v = pen(kAux, 1, 0.2, rng);
  BOOST_TEST(pen.last_baselines()[0] == 4.42, tt::tolerance(1e-12));
  BOOST_TEST(pen.last_baselines()[1] == 5.16, tt::tolerance(1e-12));
  BOOST_TEST(v == (2.42 / 4.42 + 5.16 / 5.16) / 2, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(regularised_adv_scales_the_baseline_down_and_the_penalty_up) {
  // The same state as above: b = (4.42, 5.16) scaled by 0.5 is (2.21, 2.58); action 1 has
  // Q = (2, 0): (|2 - 2.21| / 2.21 + |0 - 2.58| / 2.58) / 2.
  PenaltySpec spec;
  spec.baseline = Baseline::Adv;
  spec.lambda = 1;
  spec.adv_scale = 0.5;
  Penalty pen(spec, 5, 2);
  Rng rng(1);
  const double v = pen(kAux, 1, 0.2, rng);
  BOOST_TEST(pen.last_baselines()[0] == 2.21, tt::tolerance(1e-12));
  BOOST_TEST(pen.last_baselines()[1] == 2.58, tt::tolerance(1e-12));
  BOOST_TEST(v == (0.21 / 2.21 + 1.0) / 2, tt::tolerance(1e-12));
  // At the chosen action's own argmax the unregularised penalty nearly vanishes (the thesis's
  // "diminishing penalties"); scaling the baseline down raises it.
  PenaltySpec plain = spec;
  plain.adv_scale = 1;
  Penalty unscaled(plain, 5, 2);
  for (const int action : {0, 3}) {
    Rng r1(1), r2(1);
    BOOST_TEST(pen(kAux, action, 0.9, r1) > unscaled(kAux, action, 0.9, r2));
  }
  // 1 is the plain adv bit for bit (no multiplication at all), and the unit identity names
  // the scale only when it is not 1.
  PenaltySpec one = spec;
  one.adv_scale = 1;
  Penalty a(one, 5, 2), b(plain, 5, 2);
  Rng r1(1), r2(1);
  BOOST_TEST(a(kAux, 2, 0.2, r1) == b(kAux, 2, 0.2, r2));
  TrainSpec t;
  const auto base = t.identity();
  BOOST_TEST(base.find("advscale") == std::string::npos);
  t.penalty.adv_scale = 0.25;
  BOOST_TEST(t.identity() == base + ";advscale=0.25");
}

BOOST_AUTO_TEST_CASE(adv_2023_is_epsilon_greedy_per_function) {
  PenaltySpec spec;
  spec.baseline = Baseline::Adv;
  spec.adv = AdvIndexing::Rows2023;
  Penalty pen(spec, 5, 2);
  Rng rng(1);
  pen(kAux, 1, 0.2, rng);
  BOOST_TEST(pen.last_baselines()[0] == 3.62, tt::tolerance(1e-12));
  BOOST_TEST(pen.last_baselines()[1] == 3.56, tt::tolerance(1e-12));
  // The text's epsilon is the exploration rate: with p = 0.2, epsilon = 0.8, the argmax gets
  // 0.36 and the rest 0.16: b_1 = 0.16 * 6.5 + 0.36 * 4 = 2.48.
  spec.adv_epsilon = AdvEpsilon::ExplorationRate;
  Penalty text(spec, 5, 2);
  text(kAux, 1, 0.2, rng);
  BOOST_TEST(text.last_baselines()[0] == 2.48, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(zero_baseline_falls_back_to_scale_one) {
  // b = 0, so the scale is 1 and the terms are |Q_i(s,a)|: (1 + 4) / 2.
  BOOST_TEST(penalty(Baseline::Zero, 0) == 2.5, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(q_learning_has_no_penalty) {
  BOOST_TEST(penalty(Baseline::None, 0) == 0.0);
}

BOOST_AUTO_TEST_CASE(rand_2022_shares_one_other_action) {
  PenaltySpec spec;
  spec.baseline = Baseline::Rand;
  spec.rand = RandDraw::Shared2022;
  Penalty pen(spec, 5, 2);
  Rng rng(3);
  std::set<int> seen;
  for (int k = 0; k < 200; ++k) {
    pen(kAux, 2, 0.2, rng);
    const double* b = pen.last_baselines();
    int row = -1;
    for (int a = 0; a < 5; ++a)
      if (b[0] == kAux[a * 2] && b[1] == kAux[a * 2 + 1]) row = a;
    BOOST_TEST_REQUIRE(row >= 0);  // both functions read the same action
    BOOST_TEST_REQUIRE(row != 2);  // never the chosen one
    seen.insert(row);
  }
  BOOST_TEST(seen.size() == 4u);
}

BOOST_AUTO_TEST_CASE(rand_2023_draws_per_function) {
  // With Q-values that identify their action, b_i tells which action function i compared to.
  const double aux[] = {0, 10, 1, 11, 2, 12, 3, 13, 4, 14};
  PenaltySpec spec;
  spec.baseline = Baseline::Rand;
  spec.rand = RandDraw::PerFunction2023;
  Penalty pen(spec, 5, 2);
  Rng rng(3);
  int different = 0;
  for (int k = 0; k < 200; ++k) {
    pen(aux, 0, 0.2, rng);
    const int a1 = static_cast<int>(pen.last_baselines()[0]);
    const int a2 = static_cast<int>(pen.last_baselines()[1]) - 10;
    BOOST_TEST_REQUIRE(a1 != 0);
    BOOST_TEST_REQUIRE(a2 != 0);
    different += a1 != a2;
  }
  BOOST_TEST(different > 100);  // independent draws differ 3/4 of the time
}

BOOST_AUTO_TEST_CASE(randn_averages_a_random_subset) {
  const double aux[] = {0, 10, 1, 11, 2, 12, 3, 13, 4, 14};
  PenaltySpec spec;
  spec.baseline = Baseline::RandN;
  spec.randn_k = 2;
  Penalty pen(spec, 5, 2);
  Rng rng(5);
  std::set<double> means;
  for (int k = 0; k < 300; ++k) {
    pen(aux, 4, 0.2, rng);
    const double m = pen.last_baselines()[0];
    BOOST_TEST_REQUIRE(pen.last_baselines()[1] == m + 10);  // one subset for all functions
    means.insert(m);
  }
  // Pairs of {0,1,2,3}: means 0.5, 1, 1.5 (twice), 2, 2.5; action 4 never joins.
  BOOST_TEST(means == (std::set<double>{0.5, 1, 1.5, 2, 2.5}), tt::per_element());
  spec.randn_include_chosen = true;
  spec.randn_k = 5;
  Penalty all(spec, 5, 2);
  all(aux, 4, 0.2, rng);
  BOOST_TEST(all.last_baselines()[0] == 2.0);
}

BOOST_AUTO_TEST_CASE(vectorised_baselines_match_the_plain_loops_bit_for_bit) {
  // The baselines run two functions per vector lane; on values with many ties (numpy's argmax
  // takes the first), odd |R| (a single tail lane) and both action sets they must give the
  // very bits of the obvious per-function loops below (2 and 3 actions too, and every count
  // of the larger action sets: king 8, 9; duplicated:2..4 8, 9, 12, 13, 16, 17, whose oth
  // means over 7, 11, 15 rows take with_row_count's other counts).
  Rng values(11);
  const double pool[] = {0, 0.25, 0.5, 1, 1, 2, 3.75};
  for (const int nA : {2, 3, 4, 5, 8, 9, 12, 13, 16, 17})
    for (const int nR : {1, 2, 3, 5, 30, 31}) {
      std::vector<double> aux(static_cast<std::size_t>(nA * nR));
      for (int trial = 0; trial < 50; ++trial) {
        for (auto& q : aux) q = pool[values.below(7)];
        const int action = static_cast<int>(values.below(static_cast<std::uint32_t>(nA)));
        const double p = trial % 2 ? 0.2 : 0.9;
        auto at = [&](int a, int i) { return aux[static_cast<std::size_t>(a * nR + i)]; };
        for (const auto base : {Baseline::Mean, Baseline::Oth, Baseline::Adv})
          for (const auto indexing : {AdvIndexing::Columns2022, AdvIndexing::Rows2023}) {
            PenaltySpec spec;
            spec.baseline = base;
            spec.adv = indexing;
            Penalty pen(spec, nA, nR);
            Rng rng(1);
            pen(aux.data(), action, p, rng);
            std::vector<int> argmax(static_cast<std::size_t>(nR), 0);
            std::vector<bool> high_column(static_cast<std::size_t>(nA), false);
            for (int i = 0; i < nR; ++i) {
              for (int a = 1; a < nA; ++a)
                if (at(a, i) > at(argmax[static_cast<std::size_t>(i)], i))
                  argmax[static_cast<std::size_t>(i)] = a;
              high_column[static_cast<std::size_t>(argmax[static_cast<std::size_t>(i)])] = true;
            }
            const double low = p / nA, high = 1 - p + p / nA;
            for (int i = 0; i < nR; ++i) {
              double b = 0;
              if (base == Baseline::Adv) {
                for (int a = 0; a < nA; ++a) {
                  const bool is_high = indexing == AdvIndexing::Columns2022
                                           ? high_column[static_cast<std::size_t>(a)]
                                           : a == argmax[static_cast<std::size_t>(i)];
                  b += at(a, i) * (is_high ? high : low);
                }
              } else {
                int n = 0;
                bool first = true;
                for (int a = 0; a < nA; ++a) {
                  if (base == Baseline::Oth && a == action) continue;
                  b = first ? at(a, i) : b + at(a, i);
                  first = false;
                  ++n;
                }
                b /= n;
              }
              BOOST_TEST_REQUIRE(pen.last_baselines()[i] == b);
            }
          }
      }
    }
}

BOOST_AUTO_TEST_CASE(bad_specs_are_refused) {
  PenaltySpec noop;
  noop.baseline = Baseline::Noop;
  BOOST_CHECK_THROW(Penalty(noop, 4, 30), std::invalid_argument);
  PenaltySpec randn;
  randn.baseline = Baseline::RandN;
  randn.randn_k = 5;
  BOOST_CHECK_THROW(Penalty(randn, 5, 30), std::invalid_argument);
  PenaltySpec adv;
  adv.baseline = Baseline::Adv;
  BOOST_CHECK_THROW(Penalty(adv, 6, 30), std::invalid_argument);  // no action set has 6
  BOOST_CHECK_THROW(Penalty(adv, 18, 30), std::invalid_argument);
  for (const double scale : {-0.5, 1.5}) {
    PenaltySpec scaled = adv;
    scaled.adv_scale = scale;
    BOOST_CHECK_THROW(Penalty(scaled, 5, 30), std::invalid_argument);
  }
  // action-driven/king has 8 ids, id 4 among them, but no NOTHING.
  const vaup::gridworld::ActionSet king(false, vaup::gridworld::Moves::King);
  BOOST_CHECK_THROW(Penalty(noop, king, 30), std::invalid_argument);
  BOOST_CHECK_NO_THROW(
      Penalty(noop, vaup::gridworld::ActionSet(true, vaup::gridworld::Moves::King), 30));
}

BOOST_AUTO_TEST_CASE(randn_means_match_the_plain_loop_for_every_subset_size) {
  // randn's mean over k rows, k = 1..|A| of the largest set: every with_row_count case.
  Rng values(5);
  const int nA = 17, nR = 31;
  std::vector<double> aux(static_cast<std::size_t>(nA * nR));
  for (auto& q : aux) q = values.uniform();
  for (int k = 1; k <= nA; ++k) {
    PenaltySpec spec;
    spec.baseline = Baseline::RandN;
    spec.randn_k = k;
    spec.randn_include_chosen = true;
    Penalty pen(spec, nA, nR);
    Rng rng(3), replay(3);
    pen(aux.data(), 0, 0.2, rng);
    // The same partial Fisher-Yates draw, then the plain mean in subset order.
    std::vector<int> rows(static_cast<std::size_t>(nA));
    for (int a = 0; a < nA; ++a) rows[static_cast<std::size_t>(a)] = a;
    for (int j = 0; j < k; ++j)
      std::swap(rows[static_cast<std::size_t>(j)],
                rows[static_cast<std::size_t>(
                    j + static_cast<int>(replay.below(static_cast<std::uint32_t>(nA - j))))]);
    for (int i = 0; i < nR; ++i) {
      double b = 0;
      for (int j = 0; j < k; ++j)
        b = j == 0 ? aux[static_cast<std::size_t>(rows[0] * nR + i)]
                   : b + aux[static_cast<std::size_t>(rows[static_cast<std::size_t>(j)] * nR + i)];
      BOOST_TEST_REQUIRE(pen.last_baselines()[i] == b / k);
    }
  }
}

namespace {
// The state one next() before `s`, xoshiro256**'s step undone.
std::array<std::uint64_t, 4> step_back(std::array<std::uint64_t, 4> s) {
  auto rotr = [](std::uint64_t x, int k) { return (x >> k) | (x << (64 - k)); };
  const std::uint64_t s3 = rotr(s[3], 45);  // s3 ^ s1 before the rotation
  const std::uint64_t s0 = s[0] ^ s3;
  std::uint64_t y = s[2] ^ s[1];  // s1 ^ (s1 << 17), whose inverse is y ^ y<<17 ^ y<<34 ^ y<<51
  y ^= y << 17;
  y ^= y << 34;
  const std::uint64_t s1 = y;
  const std::uint64_t s2 = s[1] ^ s1 ^ s0;
  return {s0, s1, s2, s3 ^ s1};
}

// A state whose next() is x (the other three words arbitrary).
std::array<std::uint64_t, 4> drawing_next(std::uint64_t x) {
  auto inverse = [](std::uint64_t odd) {  // mod 2^64, by Newton's iteration
    std::uint64_t v = odd;
    for (int k = 0; k < 6; ++k) v *= 2 - odd * v;
    return v;
  };
  const std::uint64_t y = x * inverse(9);
  const std::uint64_t raw = ((y >> 7) | (y << 57)) * inverse(5);
  return {0x0123456789abcdefULL, raw, 0xfedcba9876543210ULL, 0x0f1e2d3c4b5a6978ULL};
}

// rand (2023)'s baselines from the AVX2 loops' lane code (W = 4, here in generic vector code)
// against the one-by-one draws (W = 2, the portable loops' path), from the same stream: the
// same b_i bits, and the streams left in the same state.
void check_lane_draws(int nA, int nR, int action, Rng start, const std::string& what) {
  std::vector<double> aux(static_cast<std::size_t>(nA * padded_count(nR)));
  for (std::size_t k = 0; k < aux.size(); ++k) aux[k] = static_cast<double>(k) + 0.25;
  PenaltySpec spec;
  spec.baseline = Baseline::Rand;
  spec.rand = RandDraw::PerFunction2023;
  Penalty lanes(spec, nA, nR), plain(spec, nA, nR);
  Rng rng_lanes = start, rng_plain = start;
  VaupStreams s_lanes(rng_lanes), s_plain(rng_plain);
  double p_lanes = 0, p_plain = 0;
  if (nA == 5) {
    p_lanes = lanes.evaluate_w<4, 5, true>(aux.data(), action, 0.2, s_lanes);
    p_plain = plain.evaluate_w<2, 5, true>(aux.data(), action, 0.2, s_plain);
  } else {
    p_lanes = lanes.evaluate_w<4, 4, true>(aux.data(), action, 0.2, s_lanes);
    p_plain = plain.evaluate_w<2, 4, true>(aux.data(), action, 0.2, s_plain);
  }
  BOOST_TEST(std::memcmp(lanes.last_baselines(), plain.last_baselines(),
                         static_cast<std::size_t>(nR) * sizeof(double)) == 0,
             what);
  BOOST_TEST(std::memcmp(&p_lanes, &p_plain, sizeof p_lanes) == 0, what);
  BOOST_TEST(rng_lanes.next() == rng_plain.next(), what);
}

// Whether the lane draws themselves took the step (true), or found a rejected word and put the
// stream back for the one-by-one draws (false), which the checks above cannot tell apart.
bool lanes_took_the_step(int nA, int nR, int action, Rng start) {
  std::vector<double> aux(static_cast<std::size_t>(nA * padded_count(nR)), 0.5);
  std::vector<double> b(static_cast<std::size_t>(padded_count(nR)));
  Rng rng = start;
  const bool took = nA == 5 ? penalty_lanes::rand_rows_per_function<4, true, 5>(
                                  aux.data(), nR, padded_count(nR), action, rng, b.data())
                            : penalty_lanes::rand_rows_per_function<4, true, 4>(
                                  aux.data(), nR, padded_count(nR), action, rng, b.data());
  if (!took) BOOST_TEST(rng.next() == start.next());  // the stream as it was
  return took;
}
}  // namespace

BOOST_AUTO_TEST_CASE(rand_2023_lane_draws_are_the_one_by_one_draws) {
  Rng seeds(2026);
  int checked = 0;
  for (int nA : {4, 5})
    for (int nR : {1, 2, 3, 4, 5, 7, 8, 9, 30})
      for (int action = 0; action < nA; ++action)
        for (int k = 0; k < 20; ++k) {
          const Rng start(seeds.next());
          const std::string what = "nA " + std::to_string(nA) + " |R| " + std::to_string(nR);
          check_lane_draws(nA, nR, action, start, what);
          BOOST_TEST(lanes_took_the_step(nA, nR, action, start), what);
          ++checked;
        }
  BOOST_TEST(checked == 9 * 20 * (4 + 5));
}

BOOST_AUTO_TEST_CASE(rand_2023_lane_draws_redraw_a_rejected_word_as_below_does) {
  // below(3) rejects a word whose top 32 bits are 0 (a chance of 2^-32): a stream built to
  // draw one as function 0's, 4's, 5's or 29's word at |R| = 30, and as function 0's or the
  // last (a one-lane tail group) at |R| = 5.
  for (std::uint64_t x : {0x0000000012345678ULL, 0ULL, 0x00000000ffffffffULL}) {
    Rng probe(drawing_next(x));
    BOOST_TEST_REQUIRE(probe.next() == x);
    for (int before : {0, 4, 5, 29}) {
      auto state = drawing_next(x);
      for (int k = 0; k < before; ++k) state = step_back(state);
      Rng check(state);
      for (int k = 0; k < before; ++k) check.next();
      BOOST_TEST_REQUIRE(check.next() == x);  // step_back undid exactly `before` steps
      const std::string what = "rejected at " + std::to_string(before);
      for (int action = 0; action < 4; ++action) {
        check_lane_draws(4, 30, action, Rng(state), what);
        BOOST_TEST(!lanes_took_the_step(4, 30, action, Rng(state)), what);
        if (before < 5) {
          check_lane_draws(4, 5, action, Rng(state), "|R| 5, " + what);
          BOOST_TEST(!lanes_took_the_step(4, 5, action, Rng(state)), "|R| 5, " + what);
        }
      }
    }
  }
  // NA = 5 draws below(4), which never rejects: word 0 is draw 0.
  const Rng none(drawing_next(0));
  check_lane_draws(5, 30, 2, none, "below(4), word 0");
  BOOST_TEST(lanes_took_the_step(5, 30, 2, none));
  BOOST_CHECK_THROW(Rng(std::array<std::uint64_t, 4>{}), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
