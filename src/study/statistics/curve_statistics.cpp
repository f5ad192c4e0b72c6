#include "study/statistics/curve_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "agents/numpy_sum.hpp"

namespace vaup::study {

namespace {

// numpy's _lerp: from the nearer end, so t = 1 returns b exactly.
double lerp(double a, double b, double t) {
  const double diff = b - a;
  return t >= 0.5 ? b - diff * (1 - t) : a + diff * t;
}

// np.quantile(sorted, q) with method "linear"; q in [0, 1], sorted non-empty.
double sorted_quantile(const std::vector<double>& sorted, double q) {
  const auto n = sorted.size();
  const double virtual_index = static_cast<double>(n - 1) * q;
  if (virtual_index >= static_cast<double>(n - 1)) return sorted.back();
  if (virtual_index <= 0) return sorted.front();
  const double below = std::floor(virtual_index);
  const auto i = static_cast<std::size_t>(below);
  return lerp(sorted[i], sorted[i + 1], virtual_index - below);
}

}  // namespace

double percentile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("percentile of an empty sample");
  if (!(q >= 0 && q <= 100))
    throw std::invalid_argument("percentile " + std::to_string(q) + " outside [0, 100]");
  std::sort(values.begin(), values.end());
  return sorted_quantile(values, q / 100);
}

CurveStatistics describe(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("summary of an empty sample");
  CurveStatistics s;
  s.mean = agents::numpy_sum(values.data(), values.size()) / static_cast<double>(values.size());
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  s.q25 = sorted_quantile(values, 0.25);
  s.q75 = sorted_quantile(values, 0.75);
  return s;
}

}  // namespace vaup::study
