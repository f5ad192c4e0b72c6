#pragma once

#include <array>
#include <string>
#include <vector>

#include "agents/outcome.hpp"

namespace vaup::study {

// The same setting run twice in one published sweep pair: the lambda sweep's default row and
// the |R| sweep's |R| = 30 row of one agent x level x action set.
struct RowPair {
  std::string agent, action_set, env;
  agents::Tallies lambda_row, rewards_row;
  bool identical() const { return lambda_row == rewards_row; }
  // Each row all one outcome: nothing to compare (the pairs the test leaves out).
  bool degenerate() const;
};

// How many of the non-degenerate pairs are identical, and how surprising that is if the two
// rows were independent samples: each pair's chance of coming out identical under draws from
// the pair's pooled outcome proportions, sum_x Multinomial(x; n, p)^2 over every tally x of n
// trials, and the Poisson-binomial tail P(identical >= observed).
struct SharedStreamTest {
  std::vector<RowPair> cases;  // the non-degenerate pairs, in input order
  int identical = 0;
  double expected = 0;  // identical pairs expected under independence
  double p_value = 1;   // P(at least `identical` identical pairs) under independence
};

SharedStreamTest test_shared_streams(const std::vector<RowPair>& pairs);

// P(two independent Multinomial(n, p) draws are equal), p over the four outcomes.
double identical_probability(int n, const std::array<double, 4>& p);

}  // namespace vaup::study
