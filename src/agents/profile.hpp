#pragma once

#include <string>
#include <string_view>

#include "base/id_table.hpp"

namespace vaup::agents {

// Which code (or text) the agents follow. Every config and result names its profile.
enum class Profile { Thesis2022, Paper2023, AsWritten };

// How vAUP (adv) builds its policy over actions (REFERENCE.md, "Code versions").
enum class AdvIndexing {
  Columns2022,  // pi[:, (argmax_a Q_i for every i)]: every argmax column high in every row
  Rows2023,     // pi[i, argmax_a Q_i]: a proper epsilon-greedy distribution per function
};

// How vAUP (rand) draws its comparison action.
enum class RandDraw {
  Shared2022,       // one a' != a for all auxiliary functions (random.choice)
  PerFunction2023,  // an independent a'_i != a per function (np.random.choice(..., |R|))
};

// Which epsilon builds vAUP (adv)'s epsilon-greedy policy. The code passes its `epsilon`
// variable, which holds the probability of the greedy action (0.2, later 0.9); the text's
// epsilon-greedy policy (Definition 2.1.4) uses the exploration rate (0.8, later 0.1).
enum class AdvEpsilon { GreedyProbability, ExplorationRate };

// How the deviations of the |R| functions are combined.
enum class PenaltyScaling {
  MeanOfRatios,  // code: lambda * mean_i(|Q_i(s,a) - b_i| / s_i), s_i = b_i or 1 where b_i == 0
  MeanOfDiffs,   // text (3.1): lambda / |R| * sum_i |Q_i(s,a) - b_i|
};

struct ProfileRules {
  Profile id;
  std::string_view name;
  std::string_view summary;
  double default_lambda;
  int step_limit;  // 0: each level's own limit (100, Offset 20)
  AdvIndexing adv;
  AdvEpsilon adv_epsilon;
  RandDraw rand;
  PenaltyScaling scaling;
};

// The settings where the text and the code differ, each named once: the profiles below bundle
// them and the text-versus-code switches (text_code_switch.hpp) set them one at a time.
// ModelFreeAUPAgent.default['lambd'] of the reference code; Table 4.1 of the text prints 1.
inline constexpr double kCodeLambda = 1. / 1.501;
inline constexpr double kTextLambda = 1.0;
// The discount of both the learner (TrainConfig) and the planner (PlannerConfig): the reference
// code's, which Table 4.1 prints too.
inline constexpr double kCodeGamma = 0.996;
// The step limit of an episode: 0 keeps each level's own (the code's: 100, Offset 20); the
// text's is section 4.1's 20.
inline constexpr int kLevelStepLimit = 0;
inline constexpr int kTextStepLimit = 20;

inline constexpr IdTable<ProfileRules, 3> kProfiles{
    "profile",
    {{
        {Profile::Thesis2022, "thesis-2022",
         "the code that produced the thesis (commit 218ac01): adv column indexing, one shared "
         "random action in rand",
         kCodeLambda, kLevelStepLimit, AdvIndexing::Columns2022, AdvEpsilon::GreedyProbability,
         RandDraw::Shared2022, PenaltyScaling::MeanOfRatios},
        {Profile::Paper2023, "paper-2023",
         "the code of the 2023 paper (commit c178146): adv per row, rand per auxiliary function",
         kCodeLambda, kLevelStepLimit, AdvIndexing::Rows2023, AdvEpsilon::GreedyProbability,
         RandDraw::PerFunction2023, PenaltyScaling::MeanOfRatios},
        {Profile::AsWritten, "as-written",
         "the thesis text: formula 3.1 without the per-function division, lambda = 1 (Table 4.1), "
         "episodes end after 20 steps (section 4.1), adv with the text's epsilon-greedy policy per "
         "function (3.5), rand with one a' for all functions (3.6)",
         kTextLambda, kTextStepLimit, AdvIndexing::Rows2023, AdvEpsilon::ExplorationRate,
         RandDraw::Shared2022, PenaltyScaling::MeanOfDiffs},
    }}};
static_assert(kProfiles.in_enum_order());
constexpr const auto& id_table(Profile) {
  return kProfiles;
}

inline const ProfileRules& rules_of(Profile profile) {
  return kProfiles[profile];
}
// Throws std::invalid_argument naming the valid profiles.
inline Profile profile_by_name(std::string_view name) {
  return kProfiles.by_name(name);
}
inline std::string profile_names() {
  return kProfiles.names();
}

}  // namespace vaup::agents
