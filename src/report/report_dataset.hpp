#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/outcome.hpp"
#include "gridworld/action.hpp"
#include "report/published_tables.hpp"
#include "report/statistics.hpp"

namespace vaup::report {

// What `vaup report` reads: the dataset `vaup run` collects (counts, performance, provenance),
// the ablation tables and, once `vaup verify --write` has run, the verification. Only the keys
// the report uses are read; rows are kept in file order. Agents stay ids (strings): the
// ablation tables name planners that are not agents::AgentId.

// Bad or missing input: one line naming the file and the key.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TallyResult {
  std::string profile;
  std::string section;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string agent;
  std::string env;
  SweepParam param = SweepParam::Gamma;
  int index = 0;  // position in the config's sweep (λ: 1000 first)
  double value = 0;
  int trials = 0;
  agents::Tallies tallies;
};

struct PerformanceRun {
  std::string profile;
  std::string section;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string agent;
  std::string env;
  std::string source;  // the unit the curve comes from
  int trials = 0;
  int every = 10;
  std::vector<double> mean;  // over trials, one point per `every` episodes
  std::vector<double> std;
  agents::Tallies tallies;  // of the same unit: the defaults' outcome
  Summary stats;            // of `mean`
};

struct ConfigRef {
  std::string file;
  std::string name;
  std::string hash;
  std::string profile;
  std::uint64_t seed = 0;
};

struct Provenance {
  std::vector<ConfigRef> configs;
  std::string engine;
  std::string git_commit;
  int units = 0;
  long trials = 0;
  double compute_seconds = 0;
  std::string last_finished;  // ISO 8601, UTC; empty when nothing ran
};

struct AblationRun {
  std::string agent;
  std::string env;
  bool best = false;
  double share = 0;
  double hidden_return = 0;
  std::string outcome;
  std::vector<int> actions;
  std::optional<bool> published;
  std::vector<std::string> last_board;  // rows of level-art characters
};

struct AblationRunTable {
  std::string table;  // "5.1"
  std::string section;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string profile;
  std::uint64_t seed = 0;
  int seeds = 0;
  int episodes = 0;
  std::vector<std::string> agents;
  std::vector<std::string> envs;
  std::vector<AblationRun> cells;

  const AblationRun* cell(std::string_view agent, std::string_view env) const;
};

// verification.json, written by `vaup verify --write`.
struct VerifiedRow {
  std::string table;  // "A.1"
  std::string agent;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  std::string param;
  std::string label;  // as printed
  double value = 0;
  agents::Tallies ours;
  agents::Tallies published;
  double p = 1;
  double p_adjusted = 1;
  bool differs = false;
};

struct AgreementSummary {
  std::string agent;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  int rows = 0;
  int agreeing = 0;
  std::vector<std::string> differing_tables;
};

struct PerformanceCheck {
  std::string table;  // "A.136"
  std::string agent;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  std::string stat;  // min, max, mean, median, q25, q75
  double ours = 0;
  std::optional<double> low;
  std::optional<double> high;
  std::optional<double> published;
  bool derivable = true;
  std::string note;
  std::optional<bool> inside;
};

struct ProfileAgreement {
  std::string profile;
  std::string agent;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  int rows = 0;
  int agreeing = 0;
};

struct VerificationDoc {
  std::string profile;
  double threshold = 0.05;
  double q = 0.05;
  nlohmann::ordered_json method;  // described as given: key by key
  std::vector<VerifiedRow> rows;
  std::vector<AgreementSummary> summary;
  int overall_rows = 0;
  int overall_agreeing = 0;
  std::vector<PerformanceCheck> performance;
  std::vector<ProfileAgreement> profiles;
};

struct ReportInputs {
  std::filesystem::path dir;
  std::vector<TallyResult> counts;
  std::vector<PerformanceRun> performance;
  Provenance provenance;
  std::vector<AblationRunTable> ablation;       // empty: ablation.json not there
  std::optional<VerificationDoc> verification;  // verification.json not there
};

// The dataset's file names.
inline constexpr std::string_view kCountsFile = "counts.json";
inline constexpr std::string_view kPerformanceFile = "performance.json";
inline constexpr std::string_view kProvenanceFile = "provenance.json";
inline constexpr std::string_view kAblationFile = "ablation.json";
inline constexpr std::string_view kVerificationFile = "verification.json";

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

inline constexpr std::string_view kReferenceRunsFile = "experiments/reference/ablation_runs.json";

// Reads such a file. Throws ReportInputError naming the file and key path of anything missing,
// malformed or not a known table, agent or level.
ReferenceRuns load_reference_runs(const std::filesystem::path& file);

// Reads the dataset in `dir`. Counts, performance and provenance are required; ablation and
// verification are optional. Throws ReportInputError naming the file and key path of anything
// missing, malformed, of the wrong type or not a known id.
ReportInputs load_report_inputs(const std::filesystem::path& dir);

}  // namespace vaup::report
