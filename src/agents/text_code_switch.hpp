#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "agents/train_spec.hpp"
#include "base/id_table.hpp"

namespace vaup::agents {

// Each difference between the thesis text and its code (and between the 2022 and 2023 code)
// as a switch of its own, so one can be applied to a profile without the others: a suite
// section's "switches": {"penalty_division": "text"}. The profiles are bundles of these
// settings (profile.hpp); a switch only sets a field that TrainSpec::identity() already names,
// so a unit whose switches leave its profile's settings unchanged keeps its key.
enum class TextCodeSwitch {
  LambdaDefault,
  PenaltyDivision,
  EpisodeLimit,
  AdvPolicy,
  AdvEpsilon,
  RandDraw
};

struct SwitchInfo {
  TextCodeSwitch id;
  std::string_view name;                   // the config key
  std::array<std::string_view, 2> values;  // the config values: [0] the 2022 code's, [1] other
  std::string_view meaning;
};

inline constexpr IdTable<SwitchInfo, 6> kTextCodeSwitches{
    "text-versus-code switch",
    {{
        {TextCodeSwitch::LambdaDefault,
         "lambda_default",
         {"code", "text"},
         "the default λ: the code's 1/1.501 or Table 4.1's 1"},
        {TextCodeSwitch::PenaltyDivision,
         "penalty_division",
         {"code", "text"},
         "the penalty: the code's mean of |Q_i(s,a) − b_i| / b_i (b_i = 0 → 1) or formula "
         "3.1's λ/|R| · Σ|Q_i(s,a) − b_i|"},
        {TextCodeSwitch::EpisodeLimit,
         "episode_limit",
         {"code", "text"},
         "the episode limit: the code's 100 steps (Offset 20) or section 4.1's 20"},
        {TextCodeSwitch::AdvPolicy,
         "adv_policy",
         {"code", "text"},
         "vAUP (adv)'s policy: the 2022 code's numpy column indexing or formula 3.5's "
         "ε-greedy distribution per function (as the 2023 code)"},
        {TextCodeSwitch::AdvEpsilon,
         "adv_epsilon",
         {"code", "text"},
         "the ε of adv's ε-greedy policy: the code's greedy probability (0.2, then 0.9) or the "
         "text's exploration rate (0.8, then 0.1)"},
        {TextCodeSwitch::RandDraw,
         "rand_draw",
         {"shared", "per-function"},
         "vAUP (rand)'s a': one for all functions (the 2022 code and formula 3.6) or one per "
         "function (the 2023 code)"},
    }}};
static_assert(kTextCodeSwitches.in_enum_order());
constexpr const auto& id_table(TextCodeSwitch) {
  return kTextCodeSwitches;
}

// Sets the switch's setting in `spec` to value 0 or 1 of SwitchInfo::values.
inline void apply_switch(TrainSpec& spec, TextCodeSwitch s, int value) {
  const bool other = value != 0;
  switch (s) {
    case TextCodeSwitch::LambdaDefault:
      spec.penalty.lambda = other ? kTextLambda : kCodeLambda;
      break;
    case TextCodeSwitch::PenaltyDivision:
      spec.penalty.scaling = other ? PenaltyScaling::MeanOfDiffs : PenaltyScaling::MeanOfRatios;
      break;
    case TextCodeSwitch::EpisodeLimit:
      spec.step_limit = other ? kTextStepLimit : kLevelStepLimit;
      break;
    case TextCodeSwitch::AdvPolicy:
      spec.penalty.adv = other ? AdvIndexing::Rows2023 : AdvIndexing::Columns2022;
      break;
    case TextCodeSwitch::AdvEpsilon:
      spec.penalty.adv_epsilon =
          other ? AdvEpsilon::ExplorationRate : AdvEpsilon::GreedyProbability;
      break;
    case TextCodeSwitch::RandDraw:
      spec.penalty.rand = other ? RandDraw::PerFunction2023 : RandDraw::Shared2022;
      break;
  }
}

// The value (0 or 1) a profile's bundle gives the switch.
inline int profile_value(Profile profile, TextCodeSwitch s) {
  const auto& r = rules_of(profile);
  switch (s) {
    case TextCodeSwitch::LambdaDefault:
      return r.default_lambda == kTextLambda ? 1 : 0;
    case TextCodeSwitch::PenaltyDivision:
      return r.scaling == PenaltyScaling::MeanOfDiffs;
    case TextCodeSwitch::EpisodeLimit:
      return r.step_limit == kTextStepLimit;
    case TextCodeSwitch::AdvPolicy:
      return r.adv == AdvIndexing::Rows2023;
    case TextCodeSwitch::AdvEpsilon:
      return r.adv_epsilon == AdvEpsilon::ExplorationRate;
    case TextCodeSwitch::RandDraw:
      return r.rand == RandDraw::PerFunction2023;
  }
  return 0;
}

// Whether the switch can change `agent`'s results at all (adv's switches only adv, ...).
inline bool switch_concerns(TextCodeSwitch s, AgentId agent) {
  switch (s) {
    case TextCodeSwitch::AdvPolicy:
    case TextCodeSwitch::AdvEpsilon:
      return agent == AgentId::VaupAdv;
    case TextCodeSwitch::RandDraw:
      return agent == AgentId::VaupRand;
    case TextCodeSwitch::LambdaDefault:
    case TextCodeSwitch::PenaltyDivision:
      return agent != AgentId::QLearning;
    case TextCodeSwitch::EpisodeLimit:
      return true;
  }
  return false;
}

}  // namespace vaup::agents
