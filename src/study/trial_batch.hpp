#pragma once

#include <cstdint>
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
};

// The model a spec trains on (its level, action set and step limit).
mdp::TabularModel compile_for(const agents::TrainSpec& spec);

// Trains `trials` independent trials of the spec on up to `jobs` threads (0: all cores). Trial t
// uses the stream trial_seed(master_seed, spec.identity(), t), so the results are the same for
// any job count and any order.
BatchResult run_trials(const mdp::TabularModel& model, const agents::TrainSpec& spec, int trials,
                       std::uint64_t master_seed, int jobs);

}  // namespace vaup::study
