#include "verify/global_test.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/hypergeometric.hpp>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "agents/random.hpp"
#include "verify/statistics.hpp"

namespace vaup::verify {

namespace {

// The mid-p of every x1 for the margins (n1, n2, k), k = x1 + x2 best outcomes in all.
std::vector<double> mid_p_by_x1(int n1, int n2, int k) {
  const int lo = std::max(0, k - n2);
  const int hi = std::min(k, n1);
  const boost::math::hypergeometric_distribution<double> law(
      static_cast<unsigned>(k), static_cast<unsigned>(n1), static_cast<unsigned>(n1 + n2));
  std::vector<double> pmf(static_cast<std::size_t>(n1) + 1, 0.0);
  for (int x = lo; x <= hi; ++x)
    pmf[static_cast<std::size_t>(x)] = boost::math::pdf(law, static_cast<unsigned>(x));
  std::vector<double> out(pmf.size(), 1.0);
  for (int x = lo; x <= hi; ++x) {
    const double f = pmf[static_cast<std::size_t>(x)];
    double less = 0;
    double tied = 0;
    for (int y = lo; y <= hi; ++y) {
      const double g = pmf[static_cast<std::size_t>(y)];
      if (g < f * (1 - 1e-7))
        less += g;
      else if (g <= f * (1 + 1e-7))
        tied += g;
    }
    out[static_cast<std::size_t>(x)] = std::min(1.0, less + tied / 2);
  }
  return out;
}

class MidP {
 public:
  double operator()(int x1, int n1, int x2, int n2) {
    auto [it, fresh] = cache_.try_emplace({n1, n2, x1 + x2});
    if (fresh) it->second = mid_p_by_x1(n1, n2, x1 + x2);
    return it->second[static_cast<std::size_t>(x1)];
  }

 private:
  std::map<std::tuple<int, int, int>, std::vector<double>> cache_;
};

// Inverse-CDF draws from Binomial(n, p).
class BinomialDraw {
 public:
  BinomialDraw(int n, double p) {
    const boost::math::binomial_distribution<double> law(n, p);
    double sum = 0;
    for (int k = 0; k <= n; ++k) cdf_.push_back(sum += boost::math::pdf(law, k));
  }
  int operator()(agents::Rng& rng) const {
    const double u = rng.uniform() * cdf_.back();
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    return static_cast<int>(
        std::min<std::ptrdiff_t>(it - cdf_.begin(), static_cast<std::ptrdiff_t>(cdf_.size()) - 1));
  }

 private:
  std::vector<double> cdf_;
};

struct Statistics {
  double combined = 0, mean_effect = 0;
  int excluding_zero = 0;
};

Statistics statistics_of(const std::vector<ShareRow>& rows, MidP& mid_p) {
  Statistics s;
  for (const auto& r : rows) {
    s.combined += -2 * std::log(mid_p(r.x1, r.n1, r.x2, r.n2));
    s.mean_effect += static_cast<double>(r.x1) / r.n1 - static_cast<double>(r.x2) / r.n2;
    const auto d = share_difference(r.x1, r.n1, r.x2, r.n2);
    if (d.low > 0 || d.high < 0) ++s.excluding_zero;
  }
  s.mean_effect /= static_cast<double>(rows.size());
  return s;
}

}  // namespace

double fisher_mid_p(int x1, int n1, int x2, int n2) {
  if (n1 < 1 || n2 < 1 || x1 < 0 || x2 < 0 || x1 > n1 || x2 > n2)
    throw std::invalid_argument("mid-p: shares must be counts out of n >= 1");
  return mid_p_by_x1(n1, n2, x1 + x2)[static_cast<std::size_t>(x1)];
}

GlobalTest global_share_test(const std::vector<ShareRow>& rows, int resamples, std::uint64_t seed) {
  if (rows.empty()) throw std::invalid_argument("global test: no rows");
  if (resamples < 1) throw std::invalid_argument("global test: needs at least one resample");
  for (const auto& r : rows)
    if (r.n1 < 1 || r.n2 < 1 || r.x1 < 0 || r.x2 < 0 || r.x1 > r.n1 || r.x2 > r.n2)
      throw std::invalid_argument("global test: a row's shares are not counts out of n >= 1");
  MidP mid_p;
  const Statistics observed = statistics_of(rows, mid_p);
  std::vector<BinomialDraw> first, second;
  for (const auto& r : rows) {
    const double pooled = static_cast<double>(r.x1 + r.x2) / (r.n1 + r.n2);
    first.emplace_back(r.n1, pooled);
    second.emplace_back(r.n2, pooled);
  }
  agents::Rng rng(seed);
  GlobalTest g;
  g.rows = static_cast<int>(rows.size());
  g.resamples = resamples;
  g.seed = seed;
  g.combined = observed.combined;
  g.mean_effect = observed.mean_effect;
  g.excluding_zero = observed.excluding_zero;
  int combined_at_least = 0, effect_at_least = 0, excluding_at_least = 0;
  std::vector<ShareRow> draw = rows;
  for (int b = 0; b < resamples; ++b) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      draw[i].x1 = first[i](rng);
      draw[i].x2 = second[i](rng);
    }
    const Statistics s = statistics_of(draw, mid_p);
    g.combined_null_mean += s.combined;
    g.excluding_zero_expected += s.excluding_zero;
    combined_at_least += s.combined >= observed.combined * (1 - 1e-12);
    effect_at_least += std::abs(s.mean_effect) >= std::abs(observed.mean_effect) * (1 - 1e-12);
    excluding_at_least += s.excluding_zero >= observed.excluding_zero;
  }
  const double r1 = resamples + 1.0;
  g.combined_null_mean /= resamples;
  g.excluding_zero_expected /= resamples;
  g.combined_p = (1 + combined_at_least) / r1;
  g.mean_effect_p = (1 + effect_at_least) / r1;
  g.excluding_zero_p = (1 + excluding_at_least) / r1;
  return g;
}

}  // namespace vaup::verify
