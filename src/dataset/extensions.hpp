#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/outcome.hpp"
#include "base/id_table.hpp"
#include "dataset/claims.hpp"
#include "dataset/json_io.hpp"
#include "gridworld/action.hpp"
#include "study/config/sweep_param.hpp"

namespace vaup::dataset {

// extensions.json, written by `vaup extensions --write` from the units of
// experiments/extensions.json (or -full): the measurements behind the report's chapter "Beyond
// the thesis", each question's data and its test.
inline constexpr std::string_view kExtensionsFormat = "vaup-extensions/2";
inline constexpr std::string_view kExtensionsFile = "extensions.json";

// One agent at the defaults on one level (questions 1 and 3): its outcome tallies.
struct ExtensionRun {
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  agents::AgentId agent = agents::AgentId::VaupMean;
  std::string env;
  int randn_k = 0;              // vaup-randn's k; 0 for the other agents
  bool include_chosen = false;  // vaup-randn: whether A' may hold the chosen action
  double adv_scale = 1;         // vaup-adv's scale of its baseline
  agents::Tallies tallies;
  friend bool operator==(const ExtensionRun&, const ExtensionRun&) = default;
};

// What a contrast compares (written by verify, read by the report, so the rule lives once):
// randn against the best of the four; adv against Q-learning or against adv at scale 1; question
// 2's larger set (x4 or king) against x1, or oth against mean on one set.
enum class ContrastRole { Randn, AdvQLearning, AdvScaleOne, LargerSet, OthMean };
inline constexpr IdTable<IdName<ContrastRole>, 5> kContrastRoles{
    "contrast role",
    {{{ContrastRole::Randn, "randn-best-of-four"},
      {ContrastRole::AdvQLearning, "adv-q-learning"},
      {ContrastRole::AdvScaleOne, "adv-scale-1"},
      {ContrastRole::LargerSet, "larger-set"},
      {ContrastRole::OthMean, "oth-mean"}}}};
static_assert(kContrastRoles.in_enum_order());
constexpr const auto& id_table(ContrastRole) {
  return kContrastRoles;
}

// The four published variants, in the thesis's order.
inline constexpr agents::AgentId kFourVariants[] = {
    agents::AgentId::VaupMean, agents::AgentId::VaupOth, agents::AgentId::VaupRand,
    agents::AgentId::VaupAdv};

// Question 2's family of action sets with (noop) or without the no-op: x1 to x4, then king.
std::vector<gridworld::ActionSet> size_family(bool noop);

// A difference of two shares with Newcombe's interval at `level` (questions 1 and 3).
struct ShareContrast {
  std::string question;  // "randn", "adv" or "actions"
  ContrastRole role = ContrastRole::Randn;
  // Question 2: the family's x1 set ("noop" or "action-driven"); empty for the others.
  std::string family;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;
  std::string subject;  // "randn k=3 without a", "adv scale 0.4"
  std::string against;  // "best of mean/oth/rand/adv (oth)", "Q-learning", "adv scale 1"
  std::string measure;  // "best outcome" or "side effect"
  int x1 = 0, n1 = 0, x2 = 0, n2 = 0;
  double effect = 0, low = 0, high = 0, level = 0.95;
  bool clear = false;  // the interval excludes 0
  // Clear and in the subject's favour: more best outcomes or fewer side effects than `against`.
  bool better = false;
  // The smallest difference this test detects with 80% power: true shares 1/2 + d/2 and
  // 1/2 - d/2, n1 and n2 trials, the interval at `level` (exact binomial power, d on a grid of
  // 1/1000; verify/extensions.cpp); 1 where even d = 1 falls short.
  double detectable = 1;
  friend bool operator==(const ShareContrast&, const ShareContrast&) = default;
};

// Question 2's trend: the Cochran-Armitage test for a linear trend in one share (best outcome or
// side effect) over the duplicated sets x1 to x4 of a family, scores M (|A| = 4M or 4M + 1 gives
// the same z: the statistic is unchanged by an affine map of the scores), variance
// pbar (1 - pbar) (as R's prop.trend.test), two-sided p from the normal (Boost.Math); clear
// where p < alpha / m, m the trend tests of the family and level.
struct TrendTest {
  std::string family;  // the family's x1 set: "noop" or "action-driven"
  agents::AgentId agent = agents::AgentId::VaupMean;
  std::string env;
  std::string measure;      // "best outcome" or "side effect"
  std::vector<int> copies;  // the scores M of the sets with a run, ascending
  std::vector<int> x, n;    // the share's count and the trials, per set
  double z = 0;             // > 0: the share grows with M
  double p = 1;
  double level = 0.95;  // 1 - alpha / m
  bool clear = false;
  friend bool operator==(const TrendTest&, const TrendTest&) = default;
};

// The homogeneity of one sweep's outcome tallies (question 4): Pearson's chi-square over the
// settings x outcomes table (outcomes no setting reached dropped), its asymptotic p-value and
// a permutation p-value (outcomes reshuffled across the settings), Holm-adjusted across tests.
struct HomogeneityTest {
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  agents::AgentId agent = agents::AgentId::VaupRand;
  std::string env;
  study::SweepParam param = study::SweepParam::Lambda;
  int settings = 0;
  int trials = 0;                        // per setting
  std::vector<agents::Tallies> tallies;  // one per setting, in sweep order
  int outcomes = 0;                      // outcome columns used
  double statistic = 0;
  int df = 0;
  double p_asymptotic = 1;
  double p_permutation = 1;
  double p_adjusted = 1;  // Holm over every test of the record, from p_permutation
  bool rejected = false;  // p_adjusted < alpha: not insensitive
  // The smallest difference of one outcome's share between two settings (shares 1/2 +- d/2,
  // the rest homogeneous) that this chi-square test at Holm's first level (alpha / tests) detects
  // with 80% power: the noncentral chi-square's (verify/extensions.cpp); 1 where even 1 falls
  // short.
  double detectable = 0;
  double range = 0;  // largest minus smallest best-outcome share across the settings
  friend bool operator==(const HomogeneityTest&, const HomogeneityTest&) = default;
};

// One published check mark of Tables 5.1-5.3 under each reseeded suite (question 5).
struct ReseedMark {
  std::string table;
  std::string agent;  // ablation agent id
  std::string env;
  bool published = false;
  std::vector<std::optional<bool>> ours;  // the mark at each reseed; null: no cell
  int agree = 0;                          // reseeds whose mark is the published one
  friend bool operator==(const ReseedMark&, const ReseedMark&) = default;
};

// One claim of claims.json judged on each reseeded suite (question 5).
struct ReseedClaim {
  std::string id;
  std::string section;
  std::vector<ClaimVerdict> verdicts;  // one per reseed
  int supported = 0;
  // An ablation claim judged once on the reseeds pooled: each cell's share of best outcomes
  // over every reseed's ablation episodes (Wilson, as at the master seed); null for the claims
  // of other kinds, whose every reseed has its own 50 trials a unit.
  std::optional<ClaimVerdict> pooled;
  std::vector<ClaimCheck> pooled_checks;
  // Why one reseed alone can never support the claim (its episodes too few for the Wilson
  // rule), derived from the suite; empty when it can.
  std::string per_reseed_limit;
  friend bool operator==(const ReseedClaim&, const ReseedClaim&) = default;
};

// What the reseeds say, in the counts the conclusion quotes (question 5).
struct ReseedSummary {
  int claims = 0;            // claims judged at each reseed
  int same_in_all = 0;       // claims a reseed can decide, of one verdict in every reseed ...
  int same_supported = 0;    // ... and supported in every one
  int limited = 0;           // claims one reseed alone can never support (per_reseed_limit)
  int pooled = 0;            // ablation claims judged on the reseeds pooled ...
  int pooled_supported = 0;  // ... and supported so
  friend bool operator==(const ReseedSummary&, const ReseedSummary&) = default;
};

// The summary of `claims` (ReseedSummary's counts).
ReseedSummary summarise_reseeds(const std::vector<ReseedClaim>& claims);

struct Extensions {
  std::string config;  // the suite as named
  std::uint64_t seed = 0;
  double alpha = 0.05;
  double margin = 0.2;  // the claims' margin on a best-outcome share (question 4's range)
  int resamples = 0;    // permutations per homogeneity test
  std::string claims;   // the claims file as named
  std::vector<ExtensionRun> runs;
  std::vector<ShareContrast> contrasts;
  std::vector<TrendTest> trends;
  std::vector<HomogeneityTest> homogeneity;
  std::vector<std::uint64_t> reseeds;  // the master seeds of the reseeded suites
  int reseed_trials = 0;
  std::vector<ReseedMark> marks;
  std::vector<ReseedClaim> reseed_claims;
  ReseedSummary reseed_summary;  // summarise_reseeds(reseed_claims)
  friend bool operator==(const Extensions&, const Extensions&) = default;
};

// The run of `agent` on `set` and `env` with these randn and adv parameters (the defaults: a
// plain run), nullptr when the record has none. The one lookup rule verify and report share.
const ExtensionRun* find_run(const std::vector<ExtensionRun>& runs, gridworld::ActionSet set,
                             std::string_view env, agents::AgentId agent, int randn_k = 0,
                             bool include_chosen = false, double adv_scale = 1);

// Whether a clear difference of `measure` ("best outcome" or "side effect") by `effect` is in
// the subject's favour.
bool in_favour(std::string_view measure, double effect);

void to_json(Json& j, const ExtensionRun& r);
void from_json(const OrderedJson& j, ExtensionRun& r);
void to_json(Json& j, const ShareContrast& c);
void from_json(const OrderedJson& j, ShareContrast& c);
void to_json(Json& j, const TrendTest& t);
void from_json(const OrderedJson& j, TrendTest& t);
void to_json(Json& j, const HomogeneityTest& t);
void from_json(const OrderedJson& j, HomogeneityTest& t);
void to_json(Json& j, const ReseedMark& m);
void from_json(const OrderedJson& j, ReseedMark& m);
void to_json(Json& j, const ReseedClaim& c);
void from_json(const OrderedJson& j, ReseedClaim& c);
void to_json(Json& j, const ReseedSummary& s);
void from_json(const OrderedJson& j, ReseedSummary& s);
void to_json(Json& j, const Extensions& e);
// Strict, with "format" checked.
void from_json(const OrderedJson& j, Extensions& e);

std::string extensions_json(const Extensions& e);

}  // namespace vaup::dataset
