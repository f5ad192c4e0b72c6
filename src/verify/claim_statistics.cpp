#include "verify/claim_statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "agents/random.hpp"

namespace vaup::verify {

namespace {

// X^2 of a table given as rows of counts over the kept columns, with its margins.
double pearson(const std::vector<std::vector<int>>& table, const std::vector<double>& row_sum,
               const std::vector<double>& col_sum, double total) {
  double x2 = 0;
  for (std::size_t i = 0; i < table.size(); ++i)
    for (std::size_t k = 0; k < col_sum.size(); ++k) {
      const double e = row_sum[i] * col_sum[k] / total;
      const double d = table[i][k] - e;
      x2 += d * d / e;
    }
  return x2;
}

}  // namespace

double chi_square_upper(double x, int df) {
  if (df <= 0) throw std::invalid_argument("chi-square: df must be positive");
  if (x <= 0) return 1;
  return boost::math::cdf(boost::math::complement(boost::math::chi_squared(df), x));
}

Homogeneity homogeneity_test(const std::vector<std::array<int, 4>>& rows, int permutations,
                             std::uint64_t seed) {
  Homogeneity h;
  std::vector<int> kept;
  for (int k = 0; k < 4; ++k) {
    long sum = 0;
    for (const auto& r : rows) sum += r[k];
    if (sum > 0) kept.push_back(k);
  }
  std::vector<std::vector<int>> table;
  std::vector<double> row_sum;
  for (const auto& r : rows) {
    std::vector<int> t;
    double n = 0;
    for (int k : kept) {
      t.push_back(r[k]);
      n += r[k];
    }
    if (n == 0) continue;  // a row without trials carries no information
    table.push_back(std::move(t));
    row_sum.push_back(n);
  }
  if (table.size() < 2 || kept.size() < 2) return h;
  std::vector<double> col_sum(kept.size(), 0);
  double total = 0;
  for (const auto& t : table)
    for (std::size_t k = 0; k < kept.size(); ++k) {
      col_sum[k] += t[k];
      total += t[k];
    }
  h.df = static_cast<int>((table.size() - 1) * (kept.size() - 1));
  h.statistic = pearson(table, row_sum, col_sum, total);
  h.p_asymptotic = chi_square_upper(h.statistic, h.df);

  // The pooled outcomes, dealt back in row order after each shuffle.
  std::vector<int> pool;
  for (std::size_t k = 0; k < kept.size(); ++k)
    pool.insert(pool.end(), static_cast<std::size_t>(col_sum[k]), static_cast<int>(k));
  agents::Rng rng(seed);
  int at_least = 0;
  // Equal statistics within R's relative tolerance count as "at least as large".
  const double bar = h.statistic * (1 - 1e-7);
  auto perm = table;
  for (int b = 0; b < permutations; ++b) {
    for (std::size_t i = pool.size() - 1; i > 0; --i)
      std::swap(pool[i], pool[rng.below(static_cast<std::uint32_t>(i + 1))]);
    std::size_t at = 0;
    for (std::size_t i = 0; i < perm.size(); ++i) {
      std::fill(perm[i].begin(), perm[i].end(), 0);
      for (int n = 0; n < static_cast<int>(row_sum[i]); ++n) ++perm[i][pool[at++]];
    }
    if (pearson(perm, row_sum, col_sum, total) >= bar) ++at_least;
  }
  h.permutations = permutations;
  h.p_permutation = permutations > 0 ? (1.0 + at_least) / (1.0 + permutations) : h.p_asymptotic;
  return h;
}

Trend cochran_armitage(const std::vector<int>& events, const std::vector<int>& trials,
                       const std::vector<double>& scores) {
  if (events.size() != trials.size() || events.size() != scores.size())
    throw std::invalid_argument("cochran_armitage: events, trials and scores differ in length");
  double n = 0, x = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    n += trials[i];
    x += events[i];
  }
  Trend t;
  if (n == 0 || x == 0 || x == n) return t;
  const double p = x / n;
  double stat = 0, st = 0, stt = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    stat += scores[i] * (events[i] - trials[i] * p);
    st += trials[i] * scores[i];
    stt += trials[i] * scores[i] * scores[i];
  }
  const double var = p * (1 - p) * (stt - st * st / n);
  if (!(var > 0)) return t;
  t.z = stat / std::sqrt(var);
  t.p = 2 * boost::math::cdf(boost::math::complement(boost::math::normal(), std::fabs(t.z)));
  return t;
}

}  // namespace vaup::verify
