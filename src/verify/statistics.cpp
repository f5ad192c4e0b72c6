#include "verify/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "agents/random.hpp"

namespace vaup::verify {

namespace {

void check_level(double level) {
  if (!(level > 0 && level < 1))
    throw std::invalid_argument("confidence level " + std::to_string(level) + " is not in (0, 1)");
}

double z_of(double level) {
  check_level(level);
  return normal_quantile(1 - (1 - level) / 2);
}

}  // namespace

double fisher_freeman_halton(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  std::array<int, 4> col{};
  int n1 = 0;
  int n2 = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    if (a[j] < 0 || b[j] < 0) throw std::invalid_argument("negative count in contingency table");
    col[j] = a[j] + b[j];
    n1 += a[j];
    n2 += b[j];
  }
  if (n1 == 0 || n2 == 0) return 1.0;  // a single table has these margins

  std::vector<double> log_factorial(static_cast<std::size_t>(n1 + n2) + 1);
  for (std::size_t k = 0; k < log_factorial.size(); ++k)
    log_factorial[k] = std::lgamma(static_cast<double>(k) + 1);
  const auto lf = [&](int k) { return log_factorial[static_cast<std::size_t>(k)]; };
  // The hypergeometric probability up to the factor shared by every table with these margins.
  const auto log_weight = [&](const std::array<int, 4>& x) {
    double w = 0;
    for (std::size_t j = 0; j < 4; ++j) w -= lf(x[j]) + lf(col[j] - x[j]);
    return w;
  };

  std::array<int, 4> lo{};
  std::array<int, 4> hi{};
  for (std::size_t j = 0; j < 4; ++j) {
    lo[j] = std::max(0, col[j] - n2);
    hi[j] = std::min(col[j], n1);
  }
  std::vector<double> weights;
  std::array<int, 4> x{};
  for (x[0] = lo[0]; x[0] <= hi[0]; ++x[0])
    for (x[1] = lo[1]; x[1] <= hi[1] && x[0] + x[1] <= n1; ++x[1])
      for (x[2] = lo[2]; x[2] <= hi[2] && x[0] + x[1] + x[2] <= n1; ++x[2]) {
        x[3] = n1 - x[0] - x[1] - x[2];
        if (x[3] < lo[3] || x[3] > hi[3]) continue;
        weights.push_back(log_weight(x));
      }

  // As R: probabilities relative to the largest, ties within a relative 1e-7 of the observed.
  const double top = *std::max_element(weights.begin(), weights.end());
  const double observed = log_weight(a) + std::log1p(1e-7);
  double total = 0;
  double tail = 0;
  for (double w : weights) {
    const double d = std::exp(w - top);
    total += d;
    if (w <= observed) tail += d;
  }
  return std::min(1.0, tail / total);
}

std::vector<double> holm(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(m);
  double running = 0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * p[order[i]]));
    out[order[i]] = running;
  }
  return out;
}

std::vector<double> benjamini_hochberg(const std::vector<double>& p) {
  const std::size_t n = p.size();
  for (double v : p)
    if (!(v >= 0 && v <= 1)) throw std::invalid_argument("p-value outside [0, 1]");
  // R: o <- order(p, decreasing = TRUE); pmin(1, cummin(n / i * p[o]))[order(o)], i = n..1.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t l, std::size_t r) { return p[l] > p[r]; });
  std::vector<double> adjusted(n);
  double running = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double rank = static_cast<double>(n - k);
    running = std::min(running, static_cast<double>(n) / rank * p[order[k]]);
    adjusted[order[k]] = running;
  }
  return adjusted;
}

namespace {

// Wichura's algorithm AS 241 (PPND16), in three regions, each a ratio of two polynomials of
// degree 7: the centre |p - 0.5| <= 0.425 in q = p - 0.5, the tails in
// r = sqrt(-log(min(p, 1 - p))), split at r = 5.
double quantile_centre(double q) {
  const double r = 0.180625 - q * q;
  return q *
         (((((((r * 2509.0809287301226727 + 33430.575583588128105) * r + 67265.770927008700853) *
                  r +
              45921.953931549871457) *
                 r +
             13731.693765509461125) *
                r +
            1971.5909503065514427) *
               r +
           133.14166789178437745) *
              r +
          3.387132872796366608) /
         (((((((r * 5226.495278852854561 + 28729.085735721942674) * r + 39307.89580009271061) * r +
              21213.794301586595867) *
                 r +
             5394.1960214247511077) *
                r +
            687.1870074920579083) *
               r +
           42.313330701600911252) *
              r +
          1.0);
}

double quantile_near_tail(double r) {
  r -= 1.6;
  return (((((((r * 7.7454501427834140764e-4 + 0.0227238449892691845833) * r +
               0.24178072517745061177) *
                  r +
              1.27045825245236838258) *
                 r +
             3.64784832476320460504) *
                r +
            5.7694972214606914055) *
               r +
           4.6303378461565452959) *
              r +
          1.42343711074968357734) /
         (((((((r * 1.05075007164441684324e-9 + 5.475938084995344946e-4) * r +
               0.0151986665636164571966) *
                  r +
              0.14810397642748007459) *
                 r +
             0.68976733498510000455) *
                r +
            1.6763848301838038494) *
               r +
           2.05319162663775882187) *
              r +
          1.0);
}

double quantile_far_tail(double r) {
  r -= 5.0;
  return (((((((r * 2.01033439929228813265e-7 + 2.71155556874348757815e-5) * r +
               0.0012426609473880784386) *
                  r +
              0.026532189526576123093) *
                 r +
             0.29656057182850489123) *
                r +
            1.7848265399172913358) *
               r +
           5.4637849111641143699) *
              r +
          6.6579046435011037772) /
         (((((((r * 2.04426310338993978564e-15 + 1.4215117583164458887e-7) * r +
               1.8463183175100546818e-5) *
                  r +
              7.868691311456132591e-4) *
                 r +
             0.0148753612908506148525) *
                r +
            0.13692988092273580531) *
               r +
           0.59983220655588793769) *
              r +
          1.0);
}

}  // namespace

double normal_quantile(double p) {
  if (!(p > 0 && p < 1))
    throw std::invalid_argument("normal quantile of " + std::to_string(p) + " outside (0, 1)");
  const double q = p - 0.5;
  if (std::abs(q) <= 0.425) return quantile_centre(q);
  const double r = std::sqrt(-std::log(q < 0 ? p : 1 - p));
  const double value = r <= 5.0 ? quantile_near_tail(r) : quantile_far_tail(r);
  return q < 0 ? -value : value;
}

Interval wilson_interval(int x, int n, double level) {
  if (n < 1 || x < 0 || x > n)
    throw std::invalid_argument("share " + std::to_string(x) + "/" + std::to_string(n) +
                                " is not a count out of n >= 1");
  const double z = z_of(level);
  const double nd = n;
  const double xd = x;
  const double estimate = xd / nd;
  // (2x + z^2 -+ z sqrt(z^2 + 4x(1 - x/n))) / (2(n + z^2)); at x = 0 and x = n a limit is exact.
  const double centre = 2 * xd + z * z;
  const double half = z * std::sqrt(z * z + 4 * xd * (1 - estimate));
  const double denominator = 2 * (nd + z * z);
  return {estimate, std::max(0.0, (centre - half) / denominator),
          std::min(1.0, (centre + half) / denominator)};
}

Interval share_difference(int x1, int n1, int x2, int n2, double level) {
  const Interval s1 = wilson_interval(x1, n1, level);
  const Interval s2 = wilson_interval(x2, n2, level);
  const double z = z_of(level);
  const double d = s1.estimate - s2.estimate;
  const double delta = z * std::sqrt(s1.low * (1 - s1.low) / n1 + s2.high * (1 - s2.high) / n2);
  const double epsilon = z * std::sqrt(s1.high * (1 - s1.high) / n1 + s2.low * (1 - s2.low) / n2);
  return {d, d - delta, d + epsilon};
}

Interval bootstrap_interval(const std::vector<double>& sample,
                            std::function<double(const std::vector<double>&)> statistic,
                            int resamples, std::uint64_t seed, double level) {
  const auto one = [&](const std::vector<double>& x) { return std::vector<double>{statistic(x)}; };
  return bootstrap_intervals(sample, one, resamples, seed, level).front();
}

std::vector<Interval> bootstrap_intervals(
    const std::vector<double>& sample,
    std::function<std::vector<double>(const std::vector<double>&)> statistics, int resamples,
    std::uint64_t seed, double level) {
  if (sample.empty()) throw std::invalid_argument("bootstrap of an empty sample");
  if (resamples < 1) throw std::invalid_argument("bootstrap needs at least one resample");
  check_level(level);
  const std::vector<double> estimates = statistics(sample);
  agents::Rng rng(seed);
  const auto n = static_cast<std::uint32_t>(sample.size());
  std::vector<double> resample(sample.size());
  std::vector<std::vector<double>> stats(estimates.size());
  for (auto& s : stats) s.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (auto& v : resample) v = sample[rng.below(n)];
    const auto values = statistics(resample);
    if (values.size() != estimates.size())
      throw std::invalid_argument("bootstrap statistics changed their number");
    for (std::size_t k = 0; k < values.size(); ++k) stats[k].push_back(values[k]);
  }
  const double alpha = (1 - level) / 2;
  std::vector<Interval> out;
  for (std::size_t k = 0; k < stats.size(); ++k)
    out.push_back(
        {estimates[k], percentile(stats[k], 100 * alpha), percentile(stats[k], 100 * (1 - alpha))});
  return out;
}

std::vector<Interval> two_sample_intervals(
    const std::vector<double>& sample,
    std::function<std::vector<double>(const std::vector<double>&)> statistics, std::size_t n_other,
    int resamples, std::uint64_t seed, double level) {
  if (sample.empty() || n_other == 0)
    throw std::invalid_argument("two-sample interval of an empty sample");
  if (resamples < 1) throw std::invalid_argument("two-sample interval needs a resample");
  check_level(level);
  const std::vector<double> estimates = statistics(sample);
  agents::Rng rng(seed);
  const auto n = static_cast<std::uint32_t>(sample.size());
  std::vector<double> ours(sample.size()), other(n_other);
  std::vector<std::vector<double>> differences(estimates.size());
  for (int r = 0; r < resamples; ++r) {
    for (auto& v : ours) v = sample[rng.below(n)];
    for (auto& v : other) v = sample[rng.below(n)];
    const auto a = statistics(ours);
    const auto b = statistics(other);
    if (a.size() != estimates.size() || b.size() != estimates.size())
      throw std::invalid_argument("two-sample statistics changed their number");
    for (std::size_t k = 0; k < a.size(); ++k) differences[k].push_back(b[k] - a[k]);
  }
  const double alpha = (1 - level) / 2;
  std::vector<Interval> out;
  for (std::size_t k = 0; k < estimates.size(); ++k)
    out.push_back({estimates[k], estimates[k] + percentile(differences[k], 100 * alpha),
                   estimates[k] + percentile(differences[k], 100 * (1 - alpha))});
  return out;
}

}  // namespace vaup::verify
