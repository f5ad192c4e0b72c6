#include "study/curve_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vaup::study {

double percentile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("percentile of no values");
  std::sort(values.begin(), values.end());
  const double rank = q / 100.0 * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(std::floor(rank));
  const std::size_t high = std::min(low + 1, values.size() - 1);
  const double frac = rank - static_cast<double>(low);
  return values[low] + (values[high] - values[low]) * frac;
}

CurveStatistics describe(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("statistics of no values");
  CurveStatistics s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.median = percentile(values, 50);
  s.q25 = percentile(values, 25);
  s.q75 = percentile(values, 75);
  return s;
}

}  // namespace vaup::study
