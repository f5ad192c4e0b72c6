#pragma once

#include <filesystem>
#include <string>

#include "verify/judge_tables.hpp"

namespace vaup::cli {

// `vaup verify --raw FILE`: the thesis code's raw results (experiments/published/raw/), against
// which the printed tables are checked (verify::check_transcription) and our trials judged
// trial against trial (verify::compare_raw_trials); the 2023 paper's raw results are read from
// kRawPaperFile beside it when there.
inline constexpr std::string_view kRawResults = "experiments/published/raw/thesis-2022.json";

// Reads the raw results (`given`, or the shipped kRawResults when empty), records the check in
// v.transcription and the trial comparisons (our per-trial curves from the store `units`) in
// v.raw_trials; a shipped default that is absent adds a note, a named file that cannot be read
// or parsed is a UsageError naming it.
void check_raw_results(const std::string& given, const published::Published& printed,
                       const dataset::Dataset& data, const std::filesystem::path& units,
                       verify::Verification& v);

// The checks as `vaup verify` prints them; nothing when there are none.
void print_transcription(const verify::Verification& v);

}  // namespace vaup::cli
