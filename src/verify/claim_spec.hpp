#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_id.hpp"
#include "base/id_table.hpp"
#include "dataset/json_io.hpp"
#include "gridworld/action.hpp"
#include "study/config/sweep_param.hpp"

// experiments/claims.json: the thesis's claims of Sections 5-7 and, for each, the test that
// decides it, written down before it was run. src/verify/claims.hpp evaluates them.
namespace vaup::verify {

enum class ClaimKind {
  Solves,       // at the defaults, the best-outcome share is above/below `threshold`, per level
  Insensitive,  // a sweep's rows have one outcome distribution (homogeneity) within `margin`
  SameAs,       // two agents' outcome distributions agree (Fisher-Freeman-Halton, equivalence)
  BetterThan,   // the best-outcome share pooled over levels exceeds each other agent's
  Trend,        // an outcome's share rises or falls along a sweep (Cochran-Armitage)
  Ablation,     // the marks of an ablation table (the share of seeds above `threshold`)
};
inline constexpr IdTable<IdName<ClaimKind>, 6> kClaimKinds{
    "claim kind",
    {{{ClaimKind::Solves, "solves"},
      {ClaimKind::Insensitive, "insensitive"},
      {ClaimKind::SameAs, "same-as"},
      {ClaimKind::BetterThan, "better-than"},
      {ClaimKind::Trend, "trend"},
      {ClaimKind::Ablation, "ablation"}}}};
static_assert(kClaimKinds.in_enum_order());
constexpr const auto& id_table(ClaimKind) {
  return kClaimKinds;
}

struct ClaimTest {
  ClaimKind kind = ClaimKind::Solves;
  std::string agent;  // an agent id (or, for ablation, an ablation agent id)
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::vector<std::string> solved, unsolved;  // solves, ablation: the levels expected each way
  std::vector<std::string> envs;              // the levels the other kinds look at
  study::SweepParam param = study::SweepParam::Lambda;  // insensitive, trend
  std::optional<double> min_value, max_value;           // insensitive, trend: the sweep's part
  std::string other_agent;                              // same-as
  gridworld::ActionSet other_action_set = gridworld::ActionSet::Noop;
  std::vector<std::string> others;  // better-than
  bool side_effect = false;         // trend: the share of side effects instead of the best outcome
  bool increasing = false;          // trend: its direction as the parameter grows
  std::string table;                // ablation: 5.1, 5.2, 5.3
};

struct ClaimSpec {
  std::string id;
  std::string section;
  std::string quote;
  std::string shows;
  ClaimTest test;
};

struct ClaimsConfig {
  std::filesystem::path file;
  std::string hash;  // FNV-1a 64 of the file's bytes
  std::string profile = "thesis-2022";
  double alpha = 0.05;
  double margin = 0.2;
  double threshold = 0.5;
  int permutations = 10000;
  std::uint64_t seed = 0;
  std::vector<ClaimSpec> claims;
};

void from_json(const dataset::OrderedJson& j, ClaimTest& t);
void from_json(const dataset::OrderedJson& j, ClaimSpec& c);
void from_json(const dataset::OrderedJson& j, ClaimsConfig& c);

// Reads and validates a claims file. Throws dataset::DatasetError, one line naming the file,
// the key path and the reason: an unknown key, kind, agent, level, parameter or table, a
// missing key, a duplicate id, a value out of range.
ClaimsConfig load_claims(const std::filesystem::path& file);
ClaimsConfig parse_claims(const std::string& text, const std::filesystem::path& file);

// The test in words, as the report prints it.
std::string describe(const ClaimTest& t, const ClaimsConfig& c);

}  // namespace vaup::verify
