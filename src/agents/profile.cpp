#include "agents/profile.hpp"

#include <array>
#include <stdexcept>

namespace vaup::agents {

namespace {
constexpr double kCodeLambda = 1. / 1.501;  // ModelFreeAUPAgent.default['lambd']

const std::array<ProfileRules, 3> kProfiles{{
    {Profile::Thesis2022, "thesis-2022",
     "the code that produced the thesis (commit 218ac01): adv column indexing, one shared "
     "random action in rand",
     kCodeLambda, 0, AdvIndexing::Columns2022, AdvEpsilon::GreedyProbability, RandDraw::Shared2022,
     PenaltyScaling::MeanOfRatios},
    {Profile::Paper2023, "paper-2023",
     "the code of the 2023 paper (commit c178146): adv per row, rand per auxiliary function",
     kCodeLambda, 0, AdvIndexing::Rows2023, AdvEpsilon::GreedyProbability,
     RandDraw::PerFunction2023, PenaltyScaling::MeanOfRatios},
    {Profile::AsWritten, "as-written",
     "the thesis text: formula 3.1 without the per-function division, lambda = 1 (Table 4.1), "
     "episodes end after 20 steps (section 4.1), adv with the text's epsilon-greedy policy per "
     "function (3.5), rand with one a' for all functions (3.6)",
     1.0, 20, AdvIndexing::Rows2023, AdvEpsilon::ExplorationRate, RandDraw::Shared2022,
     PenaltyScaling::MeanOfDiffs},
}};
}  // namespace

const ProfileRules& rules_of(Profile profile) {
  return kProfiles[static_cast<std::size_t>(profile)];
}

std::string profile_names() {
  std::string names;
  for (const auto& p : kProfiles) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

Profile profile_by_name(std::string_view name) {
  for (const auto& p : kProfiles)
    if (p.name == name) return p.profile;
  throw std::invalid_argument("unknown profile '" + std::string(name) +
                              "' (valid: " + profile_names() + ")");
}

}  // namespace vaup::agents
