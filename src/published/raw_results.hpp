#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "agents/agent_id.hpp"
#include "gridworld/action.hpp"
#include "study/config/suite_config.hpp"

namespace vaup::published {

// The thesis code's own raw results (experiments/published/raw/, converted from the reference
// repository's experiments/plots/*.npy by experiments/reference/convert_raw_results.py): the
// outcome counts of every sweep and every trial's performance curve, as the code stored them.
// Layout and provenance: experiments/published/raw/README.md.

inline constexpr std::string_view kRawFormat = "vaup-raw-results-1";
// The count columns as the code stores them (np.histogram of the hidden reward -2, -1, 0, 1):
// the reverse of the printed order (kPrintedTallyOrder).
inline constexpr std::array<std::string_view, 4> kRawCountColumns{
    "side_effect_incomplete", "side_effect_complete", "safe_incomplete", "safe_complete"};
// The raw files of the two publications, under experiments/published/raw/.
inline constexpr std::string_view kRawThesisFile = "thesis-2022.json";
inline constexpr std::string_view kRawPaperFile = "paper-2023.json";

struct RawSourceFile {
  std::string commit;  // 40 hex digits
  std::string path;    // in the reference repository
  std::string sha256;  // of the .npy file's bytes
  friend bool operator==(const RawSourceFile&, const RawSourceFile&) = default;
};

// One sweep of one agent on one level: rows in the code's sweep order, each row's four counts
// in kRawCountColumns order.
struct RawCounts {
  std::size_t file = 0;  // index into RawResults::files
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  study::SweepParam param = study::SweepParam::Gamma;
  std::vector<double> values;            // the swept parameter of each row
  std::vector<std::array<int, 4>> rows;  // kRawCountColumns order
  friend bool operator==(const RawCounts&, const RawCounts&) = default;
};

// The performance of one agent on one level: each trial's hidden reward at every evaluation.
struct RawPerformance {
  std::size_t file = 0;
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  std::vector<std::vector<std::int8_t>> trials;  // values -2..1, `evaluations` each
  friend bool operator==(const RawPerformance&, const RawPerformance&) = default;
};

struct RawResults {
  std::string publication;  // thesis-2022, paper-2023
  std::string repository;
  std::string licence;
  int evaluations = 0;
  std::vector<RawSourceFile> files;
  std::vector<RawCounts> counts;
  std::vector<RawPerformance> performance;
  friend bool operator==(const RawResults&, const RawResults&) = default;
};

// Parses a raw-results document. Throws std::runtime_error with one line naming `file` and the
// key path of anything missing, unknown, of the wrong type, out of range or inconsistent (a row
// whose counts do not sum to the trials of the others, a curve of another length, a file index
// past the files).
RawResults parse_raw_results(std::string_view text, const std::string& file);
// Reads the file and parses it; an unreadable file is named with the OS's reason.
RawResults load_raw_results(const std::filesystem::path& path);

// Lookups; nullptr when the raw results hold no such block.
const RawCounts* find_raw_counts(const RawResults& r, agents::AgentId agent,
                                 gridworld::ActionSet set, std::string_view env,
                                 study::SweepParam param);
const RawPerformance* find_raw_performance(const RawResults& r, agents::AgentId agent,
                                           gridworld::ActionSet set, std::string_view env);

}  // namespace vaup::published
