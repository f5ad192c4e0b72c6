#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/id_table.hpp"
#include "dataset/json_io.hpp"

namespace vaup::dataset {

// claims.json, written by `vaup claims --write`: the thesis's prose claims of Sections 5-7
// (experiments/claims.json: the thesis's quotes, with tests written after vaup's reruns
// existed), each judged by its tests, once on our dataset and once on the published tables
// (src/verify/claims.hpp computes them; the report renders them).

// One check of a claim (a level, a pair of agents, a sweep) and how it came out.
enum class CheckResult { Holds, Fails, Inconclusive };
inline constexpr IdTable<IdName<CheckResult>, 3> kCheckResults{
    "check result",
    {{{CheckResult::Holds, "holds"},
      {CheckResult::Fails, "fails"},
      {CheckResult::Inconclusive, "inconclusive"}}}};
static_assert(kCheckResults.in_enum_order());
constexpr const auto& id_table(CheckResult) {
  return kCheckResults;
}

// A claim's verdict on one source: supported (every check holds), not supported (more than
// half fail), mixed (otherwise), or not judged (the source has none of the data).
enum class ClaimVerdict { Supported, NotSupported, Mixed, NotJudged };
inline constexpr IdTable<IdName<ClaimVerdict>, 4> kClaimVerdicts{
    "claim verdict",
    {{{ClaimVerdict::Supported, "supported"},
      {ClaimVerdict::NotSupported, "not supported"},
      {ClaimVerdict::Mixed, "mixed"},
      {ClaimVerdict::NotJudged, "not judged"}}}};
static_assert(kClaimVerdicts.in_enum_order());
constexpr const auto& id_table(ClaimVerdict) {
  return kClaimVerdicts;
}

struct ClaimCheck {
  std::string subject;                      // "Options", "Damage: vAUP (rand) vs vAUP (mean)", ...
  std::string evidence;                     // the numbers behind the result, formatted
  std::optional<double> p;                  // the test's p-value, when the test has one
  std::optional<double> effect, low, high;  // a share or a difference of shares, 95% interval
  CheckResult result = CheckResult::Inconclusive;
  friend bool operator==(const ClaimCheck&, const ClaimCheck&) = default;
};

struct ClaimJudgement {
  ClaimVerdict verdict = ClaimVerdict::NotJudged;
  std::vector<ClaimCheck> checks;
  friend bool operator==(const ClaimJudgement&, const ClaimJudgement&) = default;
};

// A claim's test over another part of a sweep, judged beside the claim's own and not
// entering its verdict (how much the verdict rests on the range).
struct ClaimSensitivityResult {
  std::string label;  // the range, e.g. "lambda <= 1 (the range of Section 5.3)"
  std::string test;   // the test in words
  ClaimJudgement ours;
  ClaimJudgement published;
  friend bool operator==(const ClaimSensitivityResult&, const ClaimSensitivityResult&) = default;
};

struct ClaimResult {
  std::string id;       // "C1"
  std::string section;  // "5.2"
  std::string quote;
  std::string part;     // the part of a quote of several claims this one tests; empty: the whole
  std::string kind;     // the tests' kinds, "+"-joined: solves, insensitive, same-as, ...
  std::string test;     // the tests in words
  std::string shows;    // the figure or table that shows it
  ClaimJudgement ours;  // on our reruns (independent streams per unit)
  ClaimJudgement published;  // on the thesis's tables
  std::string note;          // how the published data bear on it (e.g. shared streams)
  std::vector<ClaimSensitivityResult> sensitivity;
  friend bool operator==(const ClaimResult&, const ClaimResult&) = default;
};

struct VerdictCounts {
  int supported = 0;
  int not_supported = 0;
  int mixed = 0;
  int not_judged = 0;
  int total() const { return supported + not_supported + mixed + not_judged; }
  friend bool operator==(const VerdictCounts&, const VerdictCounts&) = default;
};

// The settings of a claims file's tests, declared once: the claims file gives them
// (verify/claim_spec.hpp reads them) and claims.json keeps them as its file gave them, taken
// with one assignment, `record.settings() = config.settings()`.
struct ClaimsSettings {
  std::string profile = "thesis-2022";
  double alpha = 0.05;
  double margin = 0.2;
  double threshold = 0.5;
  int permutations = 10000;
  std::uint64_t seed = 0;

  ClaimsSettings& settings() { return *this; }
  const ClaimsSettings& settings() const { return *this; }
  friend bool operator==(const ClaimsSettings&, const ClaimsSettings&) = default;
};

struct ClaimsRecord : ClaimsSettings {
  std::string dataset;  // the id of the manifest of the dataset judged (manifest.hpp)
  std::string source;   // the claims file
  std::string hash;     // FNV-1a 64 of its bytes, 16 hex digits
  std::vector<ClaimResult> claims;
  VerdictCounts ours;       // tallies of the claims' verdicts on our data ...
  VerdictCounts published;  // ... and on the published tables
  friend bool operator==(const ClaimsRecord&, const ClaimsRecord&) = default;
};

// The tallies of one side's verdicts (ClaimsRecord::ours and ::published are these).
VerdictCounts count_verdicts(const std::vector<ClaimResult>& claims, bool published);

void to_json(OrderedJson& j, const ClaimCheck& c);
void from_json(const OrderedJson& j, ClaimCheck& c);
void to_json(OrderedJson& j, const ClaimJudgement& c);
void from_json(const OrderedJson& j, ClaimJudgement& c);
void to_json(OrderedJson& j, const ClaimSensitivityResult& c);
void from_json(const OrderedJson& j, ClaimSensitivityResult& c);
void to_json(OrderedJson& j, const ClaimResult& c);
void from_json(const OrderedJson& j, ClaimResult& c);
void to_json(OrderedJson& j, const VerdictCounts& c);
void from_json(const OrderedJson& j, VerdictCounts& c);
void to_json(OrderedJson& j, const ClaimsRecord& c);
// Strict: an unknown verdict or result, a missing key, or counts that disagree with the
// claims' verdicts are errors naming the key.
void from_json(const OrderedJson& j, ClaimsRecord& c);

inline constexpr std::string_view kClaimsFile = "claims.json";

std::string claims_json(const ClaimsRecord& c);

}  // namespace vaup::dataset
