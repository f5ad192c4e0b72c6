#include "study/statistics/shared_streams.hpp"

#include <cmath>
#include <limits>

namespace vaup::study {

namespace {
bool one_outcome(const agents::Tallies& t) {
  for (int n : t.counts)
    if (n == t.total()) return true;
  return false;
}
}  // namespace

bool RowPair::degenerate() const {
  return one_outcome(lambda_row) && one_outcome(rewards_row);
}

double identical_probability(int n, const std::array<double, 4>& p) {
  // sum over a + b + c + d = n of (n! / (a! b! c! d!) p_a^a p_b^b p_c^c p_d^d)^2, in logs.
  auto log_term = [&](int k, int count) -> double {
    if (count == 0) return 0.0;
    if (p[static_cast<std::size_t>(k)] == 0) return -std::numeric_limits<double>::infinity();
    return count * std::log(p[static_cast<std::size_t>(k)]) - std::lgamma(count + 1.0);
  };
  const double log_n = std::lgamma(n + 1.0);
  double sum = 0;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b)
      for (int c = 0; a + b + c <= n; ++c) {
        const int d = n - a - b - c;
        const double l = log_n + log_term(0, a) + log_term(1, b) + log_term(2, c) + log_term(3, d);
        if (l > -700) sum += std::exp(2 * l);
      }
  return sum;
}

SharedStreamTest test_shared_streams(const std::vector<RowPair>& pairs) {
  SharedStreamTest out;
  std::vector<double> q;
  for (const auto& pair : pairs) {
    if (pair.degenerate()) continue;
    out.cases.push_back(pair);
    out.identical += pair.identical() ? 1 : 0;
    const int n = pair.lambda_row.total();
    const double both = n + pair.rewards_row.total();
    std::array<double, 4> p{};
    for (std::size_t k = 0; k < 4; ++k)
      p[k] = (pair.lambda_row.counts[k] + pair.rewards_row.counts[k]) / both;
    q.push_back(identical_probability(n, p));
    out.expected += q.back();
  }
  // Poisson-binomial distribution of the number of identical pairs, by dynamic programming.
  std::vector<double> dist{1.0};
  for (double qi : q) {
    std::vector<double> next(dist.size() + 1, 0.0);
    for (std::size_t k = 0; k < dist.size(); ++k) {
      next[k] += dist[k] * (1 - qi);
      next[k + 1] += dist[k] * qi;
    }
    dist = std::move(next);
  }
  out.p_value = 0;
  for (std::size_t k = static_cast<std::size_t>(out.identical); k < dist.size(); ++k)
    out.p_value += dist[k];
  return out;
}

}  // namespace vaup::study
