#include "report/trial_band.hpp"

#include <cmath>
#include <stdexcept>
#include <system_error>

namespace vaup::report {

figures::Curve trial_band(const dataset::PerformanceRow& run) {
  figures::Curve c{run.mean, {}, {}};
  for (std::size_t i = 0; i < run.mean.size(); ++i) {
    c.low.push_back(run.mean[i] - run.std[i]);
    c.high.push_back(run.mean[i] + run.std[i]);
  }
  return c;
}

figures::Curve trial_band(const published::RawPerformance& raw) {
  if (raw.trials.empty()) throw std::invalid_argument("a raw performance block without trials");
  const std::size_t points = raw.trials.front().size();
  const auto n = static_cast<double>(raw.trials.size());
  figures::Curve c;
  for (std::size_t k = 0; k < points; ++k) {
    // Two passes, as np.std: the mean, then the mean squared deviation from it.
    double sum = 0;
    for (const auto& t : raw.trials) sum += t[k];
    const double mean = sum / n;
    double squares = 0;
    for (const auto& t : raw.trials) squares += (t[k] - mean) * (t[k] - mean);
    const double sd = std::sqrt(squares / n);
    c.mean.push_back(mean);
    c.low.push_back(mean - sd);
    c.high.push_back(mean + sd);
  }
  return c;
}

std::vector<published::RawResults> load_raw_beside(const std::filesystem::path& published_dir) {
  std::vector<published::RawResults> out;
  for (const auto name : {published::kRawThesisFile, published::kRawPaperFile}) {
    const auto path = published_dir / "raw" / name;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    try {
      out.push_back(published::load_raw_results(path));
    } catch (const std::runtime_error& e) {
      throw ReportInputError(e.what());
    }
  }
  return out;
}

}  // namespace vaup::report
