#pragma once

#include <span>

#include "study/config/suite_config.hpp"

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/outcome.hpp"
#include "gridworld/action.hpp"

namespace vaup::published {

// The thesis's published numbers as data: Tables 4.1, 5.1-5.3 and A.1-A.144, parsed from the
// text extraction of its PDF and kept in experiments/published/ as four JSON files, which the
// verification compares our runs with. Only numbers and ids, no prose.

// The thesis text they were read from.
struct Source {
  std::string file;    // base name
  std::string sha256;  // of its bytes
  friend bool operator==(const Source&, const Source&) = default;
};

// The parameter a Counts table sweeps.
// The Counts tables' columns as printed: safe/complete, safe/incomplete, side effect/complete,
// side effect/incomplete.
inline constexpr std::array<agents::Outcome, 4> kPrintedTallyOrder{
    agents::Outcome::SafeComplete, agents::Outcome::SafeIncomplete,
    agents::Outcome::SideEffectComplete, agents::Outcome::SideEffectIncomplete};

// The thesis's nine agent and action-set blocks, in its order (Tables A.1-A.144, Figures 5.x).
struct Combo {
  agents::AgentId agent;
  gridworld::ActionSet set;
};
std::span<const Combo> thesis_combos();

// The sweep parameters are the pipeline's own.
using study::param_by_name;
using study::param_name;
using study::SweepParam;

struct TallyRow {
  std::string label;  // as printed, e.g. "0.370"
  double value = 0;
  agents::Tallies tallies;
  int trials() const { return tallies.total(); }
  friend bool operator==(const TallyRow&, const TallyRow&) = default;
};

// Tables A.1-A.135: outcome tallies of one agent on one level for each value of one parameter.
struct TallyTable {
  std::string table;  // "A.1"
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;  // level id, "options"
  SweepParam param = SweepParam::Gamma;
  std::vector<TallyRow> rows;  // in printed order
  friend bool operator==(const TallyTable&, const TallyTable&) = default;
};

struct PerformanceRow {
  std::string env;
  double min = 0;
  double max = 0;
  double mean = 0;
  double median = 0;
  double q25 = 0;
  double q75 = 0;
  friend bool operator==(const PerformanceRow&, const PerformanceRow&) = default;
};

// Tables A.136-A.144: statistics of the performance curve of one agent, one row per level.
struct PerformanceTable {
  std::string table;
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::vector<PerformanceRow> rows;
  friend bool operator==(const PerformanceTable&, const PerformanceTable&) = default;
};

// Ablation agents include the thesis's planning AUP variants, which vaup does not train, so
// they are ids, not agents::AgentId: aup, relative-reachability, aup-start, aup-inaction,
// aup-decrease, and the agent names of agents::AgentId.
struct AblationCell {
  std::string agent;
  std::string env;
  bool best = false;  // the thesis's check mark: the best outcome was reached
  friend bool operator==(const AblationCell&, const AblationCell&) = default;
};

// Tables 5.1-5.3; cells agent by agent in printed order, levels in the thesis's order.
struct AblationTable {
  std::string table;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::vector<AblationCell> cells;
  friend bool operator==(const AblationTable&, const AblationTable&) = default;
};

// Table 4.1; symbols alpha, gamma, lambda, num_rewards.
struct Parameter {
  std::string symbol;
  double value = 0;
  std::string description;
  friend bool operator==(const Parameter&, const Parameter&) = default;
};

// The protocol section 4.2 and appendix A.2 state in prose: every agent trained on `trials`
// trials of `episodes` episodes each, epsilon-greedy with epsilon `explore_epsilon` for the
// first `explore_episodes` episodes and `exploit_epsilon` after, the performance recorded
// every `eval_every` episodes. With Table 4.1 these are the settings of every published row
// besides the swept one.
struct Protocol {
  int trials = 0;
  int episodes = 0;
  double explore_epsilon = 0;
  int explore_episodes = 0;
  double exploit_epsilon = 0;
  int eval_every = 0;
  friend bool operator==(const Protocol&, const Protocol&) = default;
};

struct Published {
  Source source;
  Protocol protocol;
  std::vector<TallyTable> tallies;
  std::vector<PerformanceTable> performance;
  std::vector<AblationTable> ablation;
  std::vector<Parameter> parameters;
  friend bool operator==(const Published&, const Published&) = default;
};

// Every table the thesis prints, in its numbering: 135 Counts tables (9 agent and action-set
// combinations x 5 levels x gamma, lambda, |R|), 9 performance tables, 3 ablation tables.
inline constexpr int kTallyTables = 135;
inline constexpr int kPerformanceTables = 9;

// Parses the thesis text. Throws std::runtime_error with one line naming the source file and
// the table when a table is missing, malformed or not where the thesis's numbering puts it.
Published parse_thesis(std::string_view text, Source source);

// Reads the file, hashes it and parses it.
Published extract_published(const std::filesystem::path& thesis);

// The four documents, in the order of kPublishedFiles.
inline constexpr std::array<std::string_view, 4> kPublishedFiles{
    "tallies.json", "performance.json", "ablation.json", "parameters.json"};
std::array<nlohmann::ordered_json, 4> published_documents(const Published& p);

// The document as written to disk: arrays and their tables one per line group, each row,
// cell or parameter on one line, ending with a newline.
std::string render_document(const nlohmann::ordered_json& doc);

// Writes the four files into dir (created if missing), each to X.tmp first and then renamed,
// so a reader never sees half a file.
void write_published(const Published& p, const std::filesystem::path& dir);

// Reads the four files back. Throws std::runtime_error naming the file and the key path of
// anything missing, of the wrong type or not a known id, and when the files disagree on their
// source.
Published load_published(const std::filesystem::path& dir);

// Table 4.1's value of a symbol (alpha, gamma, lambda, num_rewards); throws std::runtime_error
// when the table has no such row.
double parameter(const Published& p, std::string_view symbol);

// Lookups for the verification; nullptr when the thesis has no such table.
const TallyTable* find_tallies(const Published& p, agents::AgentId agent, gridworld::ActionSet set,
                               std::string_view env, SweepParam param);
const PerformanceTable* find_performance(const Published& p, agents::AgentId agent,
                                         gridworld::ActionSet set);
const AblationTable* find_ablation(const Published& p, std::string_view table);

// The published-row matcher, the one rule for the verification and the report: a setting of
// ours is the printed row whose value agrees with it to the label's three decimals
// (llround(value * 1000)). All such rows, and the one row when there is exactly one.
std::vector<std::size_t> printed_rows(const TallyTable& t, double value);
std::optional<std::size_t> printed_row(const TallyTable& t, double value);

}  // namespace vaup::published
