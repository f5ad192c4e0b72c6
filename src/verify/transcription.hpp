#pragma once

#include "dataset/transcription.hpp"
#include "published/published_tables.hpp"
#include "published/raw_results.hpp"

namespace vaup::verify {

// The printed tables against the thesis code's raw results of the same runs: every count of
// Tables A.1-A.135 against the raw counts (the code's column order kRawCountColumns; a table
// equal with its rows reversed is equal and named), and every statistic of Tables A.136-A.144
// against that statistic of each raw trial averaged over the trials (study::describe, numpy's
// semantics), equal within half a unit of the printed second decimal. Every cell that is not is
// named. Throws std::runtime_error naming the table when the raw results hold no block for it or
// one of another shape. `file` is the raw-results file as the record names it.
dataset::Transcription check_transcription(const published::Published& printed,
                                           const published::RawResults& raw,
                                           const std::string& file);

// The six printed statistics of the raw trials of one block: each trial's statistic, averaged.
study::CurveStatistics raw_trial_mean_statistics(const published::RawPerformance& p);

}  // namespace vaup::verify
