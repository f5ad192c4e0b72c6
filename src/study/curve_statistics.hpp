#pragma once

#include <vector>

namespace vaup::study {

// The statistics of the thesis's performance tables (A.136-A.144), with numpy's semantics:
// quantiles by np.percentile's default linear interpolation.
struct CurveStatistics {
  double min = 0, max = 0, mean = 0, median = 0, q25 = 0, q75 = 0;
};

double percentile(std::vector<double> values, double q);  // q in [0, 100]
CurveStatistics describe(const std::vector<double>& values);

}  // namespace vaup::study
