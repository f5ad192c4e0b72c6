#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_id.hpp"
#include "base/id_table.hpp"
#include "dataset/claims.hpp"
#include "dataset/json_io.hpp"
#include "gridworld/action.hpp"
#include "study/config/sweep_param.hpp"

// experiments/claims.json: the thesis's claims of Sections 5-7 (each quote the thesis's words)
// and, for each, the tests that decide it. The tests were written after vaup's reruns existed,
// together with the program that evaluates them: they are not preregistered, and the report
// says so. src/verify/claims.hpp evaluates them.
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

// A test judged beside a claim's own, not entering its verdict: the same claim over another
// part of a sweep, so a reader sees how much the verdict rests on the range.
struct ClaimSensitivity {
  std::string label;  // what the other range is, e.g. "lambda <= 1 (the range of Section 5.3)"
  ClaimTest test;
};

struct ClaimSpec {
  std::string id;
  std::string section;
  std::string quote;
  // Which part of a quote that makes several claims this one tests (e.g. "vAUP (mean)" of
  // "vAUP mean and oth ..."); empty when the quote makes one.
  std::string part;
  std::string shows;
  // "test": one object, or an array when the quote claims several things (two parameters, a
  // level and a contrast); every test's checks enter the one verdict.
  std::vector<ClaimTest> tests;
  std::vector<ClaimSensitivity> sensitivity;
};

// The settings (profile, alpha, margin, threshold, permutations, seed) are the record's too.
struct ClaimsConfig : dataset::ClaimsSettings {
  std::filesystem::path file;
  std::string hash;  // FNV-1a 64 of the file's bytes
  std::vector<ClaimSpec> claims;
};

void from_json(const dataset::OrderedJson& j, ClaimTest& t);
void from_json(const dataset::OrderedJson& j, ClaimSensitivity& s);
void from_json(const dataset::OrderedJson& j, ClaimSpec& c);
void from_json(const dataset::OrderedJson& j, ClaimsConfig& c);

// Reads and validates a claims file. Throws dataset::DatasetError, one line naming the file,
// the key path and the reason: an unknown key, kind, agent, level, parameter or table, a
// missing key, a duplicate id, a value out of range.
ClaimsConfig load_claims(const std::filesystem::path& file);
ClaimsConfig parse_claims(const std::string& text, const std::filesystem::path& file);

// The test in words, as the report prints it.
std::string describe(const ClaimTest& t, const ClaimsConfig& c);
// A claim's tests in words, joined; a claim of several tests names each by its label.
std::string describe(const std::vector<ClaimTest>& tests, const ClaimsConfig& c);
// The short name of a test within a claim of several: the parameter of a sweep's test, else
// the kind (its checks' subjects start with it).
std::string test_label(const ClaimTest& t);

}  // namespace vaup::verify
