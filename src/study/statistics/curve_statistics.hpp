#pragma once

#include <vector>

namespace vaup::study {

// The statistics of the thesis's performance tables (A.136-A.144) with numpy's semantics:
// np.mean (pairwise summation), np.median (mean of the middle two), np.percentile 25 and 75 by
// its default linear interpolation. The one implementation: report's describe is this one.
struct CurveStatistics {
  double min = 0, max = 0, mean = 0, median = 0, q25 = 0, q75 = 0;
  friend bool operator==(const CurveStatistics&, const CurveStatistics&) = default;
};

// np.percentile(values, q), method "linear"; q in [0, 100]. Throws std::invalid_argument for
// an empty sample or q out of range.
double percentile(std::vector<double> values, double q);
// Throws std::invalid_argument for an empty sample.
CurveStatistics describe(std::vector<double> values);

}  // namespace vaup::study
