#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/outcome.hpp"
#include "agents/train_spec.hpp"
#include "agents/trainer.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::study {

struct BatchResult {
  std::vector<agents::TrialResult> trials;  // by trial index
  agents::Tallies tallies;                  // of each trial's last evaluation
  std::vector<double> mean_curve;           // mean over trials of each evaluation
  double seconds = 0;                       // wall time of the training
  // --rng reference only: the last trial's main Q-table, every non-zero entry, ascending.
  std::vector<double> q_sorted_nonzero;
};

// The training steps of all the batch's trials (for the time a step; not a result: no unit
// stores it).
inline std::uint64_t training_steps(const BatchResult& batch) {
  std::uint64_t steps = 0;
  for (const auto& trial : batch.trials) steps += trial.steps;
  return steps;
}

// The model a spec trains on (its level, action set and step limit).
mdp::TabularModel compile_for(const agents::TrainSpec& spec);

// Ways to watch and stop a batch from outside (all optional).
struct BatchHooks {
  const std::atomic<bool>* stop = nullptr;   // checked before each trial; throws Interrupted
  std::atomic<long>* trials_done = nullptr;  // incremented after each trial
  // Test-only (no command sets it): changes each trial's result as it is made, as a change to
  // the code would, so a test can show that such a change makes stored units stale.
  std::function<void(agents::TrialResult&)> test_perturbation;
};

// Fills `batch`'s tallies and mean curve from its trials, in trial order (what run_trials and
// run_reference_trials do last), so stored aggregates can be recomputed from stored trials.
void summarise(BatchResult& batch);

// Thrown when BatchHooks::stop is set; the batch's results are incomplete and discarded.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

// Trains `trials` independent trials of the spec on up to `jobs` threads (0: all cores; -1: the
// calling arena's threads). Trial t
// uses the stream trial_seed(master_seed, seed_identity, t), with seed_identity defaulting to
// spec.identity(), so the results are the same for any job count and any order.
BatchResult run_trials(const mdp::TabularModel& model, const agents::TrainSpec& spec, int trials,
                       std::uint64_t master_seed, int jobs, const std::string& seed_identity = {},
                       const BatchHooks& hooks = {});

// --rng reference: the trials one after another on the calling thread, all drawing from
// `streams` (left where the last trial leaves them), as ModelFreeAUPAgent.train runs them after
// np.random.seed(S); random.seed(S) when streams = ReferenceStreams(S).
BatchResult run_reference_trials(const mdp::TabularModel& model, const agents::TrainSpec& spec,
                                 int trials, agents::ReferenceStreams& streams,
                                 const BatchHooks& hooks = {});

}  // namespace vaup::study
