#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"

namespace vaup::report {

// What `vaup report` reads: the dataset `vaup run` collects (counts, performance and provenance
// required; ablation optional) and, once `vaup verify --write` has run, the verification, all
// through the dataset's records (src/dataset).
struct ReportInputs {
  std::filesystem::path dir;
  std::vector<dataset::CountsRow> counts;
  std::vector<dataset::PerformanceRow> performance;
  dataset::Provenance provenance;
  std::vector<dataset::AblationTableRow> ablation;       // empty: ablation.json not there
  std::optional<dataset::Verification> verification;     // verification.json not there
  std::optional<dataset::TrialExact> trial_exact;        // trial_exact.json not there
  std::optional<dataset::SharedStreams> shared_streams;  // shared_streams.json not there
  std::optional<dataset::ClaimsRecord> claims;           // claims.json not there
  std::optional<dataset::Differences> differences;       // differences.json not there
  std::optional<dataset::Extensions> extensions;         // extensions.json not there
  std::optional<dataset::Replicates> replicates;         // replicates.json not there
};

// Bad or missing input: one line naming the file and the key.
using ReportInputError = dataset::DatasetError;

// Runs of the thesis's own Python code for ablation cells whose published mark vaup's rerun does
// not give (experiments/reference/ablation_runs.json, written by
// experiments/reference/run_reference_planner.py): evidence on which side the code stands.
struct ReferenceRun {
  std::string table;  // 5.1, 5.2, 5.3
  std::string agent;  // an ablation agent id
  std::string env;
  int episodes = 0;
  std::uint64_t seed = 0;
  double hidden_return = 0;
};

struct ReferenceRuns {
  std::string code;  // which reference code, at which commit, ran
  std::vector<ReferenceRun> runs;
};

void from_json(const dataset::OrderedJson& j, ReferenceRun& r);
void from_json(const dataset::OrderedJson& j, ReferenceRuns& r);

// Reads such a file. Throws ReportInputError naming the file and key path of anything missing,
// malformed or not a known table, agent or level.
ReferenceRuns load_reference_runs(const std::filesystem::path& file);

// Reads the dataset in `dir`. Counts, performance and provenance are required; ablation and
// verification are optional. Throws ReportInputError naming the file and key path of anything
// missing, malformed, of the wrong type or not a known id.
ReportInputs load_report_inputs(const std::filesystem::path& dir);

}  // namespace vaup::report
