#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/profile.hpp"
#include "agents/reference_random.hpp"
#include "gridworld/action.hpp"
#include "gridworld/board.hpp"

namespace vaup::study::ablation {

struct AblationCell {
  std::string agent;  // agent id: aup, ..., relative-reachability, q-learning, mf-aup, vaup-*
  std::string env;    // level id
  // From the trial at the master seed: its one greedy episode (run_episode, max_len 9).
  bool best = false;
  double hidden_return = 0;
  std::vector<int> actions;
  std::vector<gridworld::Board> frames;
  // Fraction of the `seeds` master seeds (seed, seed + 1, ...) whose episode is the best outcome.
  double share = 0;
  std::optional<bool> published;  // the thesis's mark
};

struct AblationTable {
  std::string table;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  agents::Profile profile = agents::Profile::Thesis2022;
  std::uint64_t seed = 0;
  int seeds = 0;
  int episodes = 0;
  std::vector<std::string> agents;  // rows, published order
  std::vector<std::string> envs;    // columns, thesis order
  std::vector<AblationCell> cells;  // row-major: agents x envs
  double seconds = 0;               // wall time
  agents::RngKind rng = agents::RngKind::Vaup;

  // Throws std::out_of_range for a cell the table does not have.
  const AblationCell& cell(std::string_view agent, std::string_view env) const;
};

struct AblationOptions {
  int episodes = 0;               // 0: the default specs' 6,000
  std::vector<std::string> envs;  // empty: all five levels
  // Reference: the trial of master seed s draws from ReferenceStreams(s), a fresh
  // np.random.seed(s); random.seed(s) per learner, as run_reference_planner.py seeds it.
  agents::RngKind rng = agents::RngKind::Vaup;
};

// Runs one thesis ablation table as experiments/ablation.py does, per level: each learner is
// trained for one trial of its default spec, then run for one greedy episode; in Table 5.1 the
// planners reuse the auxiliary Q-values of the model-free AUP trial (relative reachability: of
// one trial with the state-indicator set). The trial of master seed s uses the stream
// trial_seed(s, identity, 0), the identity naming table, agent and the learner's full spec, so
// results are the same for any `jobs` (0: all cores). Throws std::invalid_argument for an
// unknown table or level, or seeds < 1.
AblationTable run_ablation(std::string_view table, std::uint64_t seed, int seeds, int jobs,
                           agents::Profile profile, const AblationOptions& options = {});

}  // namespace vaup::study::ablation
