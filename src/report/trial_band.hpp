#pragma once

#include <filesystem>
#include <vector>

#include "published/raw_results.hpp"
#include "report/figures/figure_data.hpp"
#include "report/report_dataset.hpp"

// The band of the performance figures: where the trials lie at each evaluation, mean ± one
// population standard deviation (np.std's default, as the dataset's `std`). The dataset keeps
// our runs' mean and std, not their trials, so the one statistic both sides can be drawn with is
// this one; the thesis code's raw trials give the same for its runs.
namespace vaup::report {

// Our run's curve: its mean with mean ± std.
figures::Curve trial_band(const dataset::PerformanceRow& run);
// The thesis code's trials of one block: their mean with mean ± population std at each
// evaluation. Throws std::invalid_argument for a block without trials.
figures::Curve trial_band(const published::RawPerformance& raw);

// The raw-results documents of experiments/published/raw/ beside the published tables in
// `published_dir` (raw/thesis-2022.json, raw/paper-2023.json), those that are there; a file
// that is there and does not read throws ReportInputError naming it and the reason.
std::vector<published::RawResults> load_raw_beside(const std::filesystem::path& published_dir);

}  // namespace vaup::report
