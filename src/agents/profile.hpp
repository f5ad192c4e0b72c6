#pragma once

#include <string>
#include <string_view>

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
  Profile profile;
  std::string_view name;
  std::string_view summary;
  double default_lambda;
  int step_limit;  // 0: each level's own limit (100, Offset 20)
  AdvIndexing adv;
  AdvEpsilon adv_epsilon;
  RandDraw rand;
  PenaltyScaling scaling;
};

const ProfileRules& rules_of(Profile profile);
// Throws std::invalid_argument naming the valid profiles.
Profile profile_by_name(std::string_view name);
std::string profile_names();

}  // namespace vaup::agents
