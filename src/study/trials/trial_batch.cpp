#include "study/trials/trial_batch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <optional>

#include "agents/random.hpp"
#include "gridworld/registry.hpp"

namespace vaup::study {

mdp::TabularModel compile_for(const agents::TrainSpec& spec) {
  return mdp::TabularModel::compile(gridworld::level_by_name(spec.env), spec.action_set,
                                    spec.step_limit);
}

// Tallies and the mean curve, aggregated in trial order, so sums do not depend on which thread
// ran what.
void summarise(BatchResult& out) {
  const int trials = static_cast<int>(out.trials.size());
  out.tallies = {};
  const std::size_t points = out.trials.empty() ? 0 : out.trials[0].performance.size();
  out.mean_curve.assign(points, 0.0);
  for (const auto& trial : out.trials) {
    out.tallies[agents::outcome_of(trial.final())] += 1;
    for (std::size_t k = 0; k < points; ++k) out.mean_curve[k] += trial.performance[k];
  }
  for (auto& v : out.mean_curve) v /= trials;
}

BatchResult run_trials(const mdp::TabularModel& model, const agents::TrainSpec& spec, int trials,
                       std::uint64_t master_seed, int jobs, const std::string& seed_identity,
                       const BatchHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();
  const std::string identity = seed_identity.empty() ? spec.identity() : seed_identity;
  BatchResult out;
  out.trials.resize(static_cast<std::size_t>(trials));

  tbb::enumerable_thread_specific<std::optional<agents::Trainer>> trainers;
  auto body = [&](const tbb::blocked_range<int>& range) {
    auto& trainer = trainers.local();
    if (!trainer) trainer.emplace(model, spec.config, spec.penalty);
    for (int t = range.begin(); t != range.end(); ++t) {
      if (hooks.stop && hooks.stop->load(std::memory_order_relaxed)) throw Interrupted();
      auto& trial = out.trials[static_cast<std::size_t>(t)];
      trial =
          trainer->run(agents::trial_seed(master_seed, identity, static_cast<std::uint64_t>(t)));
      if (hooks.test_perturbation) hooks.test_perturbation(trial);
      if (hooks.trials_done) hooks.trials_done->fetch_add(1, std::memory_order_relaxed);
    }
  };
  if (jobs < 0) {
    // Already inside the caller's arena (the scheduler's): share its threads.
    tbb::parallel_for(tbb::blocked_range<int>(0, trials, 1), body);
  } else {
    tbb::task_arena arena(jobs > 0 ? jobs : tbb::task_arena::automatic);
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<int>(0, trials, 1), body); });
  }

  // A cancelled parallel_for (a sibling unit was interrupted) returns quietly with trials
  // skipped: never aggregate, let alone store, a batch that is not whole.
  for (const auto& trial : out.trials)
    if (trial.performance.empty()) throw Interrupted();

  summarise(out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

BatchResult run_reference_trials(const mdp::TabularModel& model, const agents::TrainSpec& spec,
                                 int trials, agents::ReferenceStreams& streams,
                                 const BatchHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();
  BatchResult out;
  agents::Trainer trainer(model, spec.config, spec.penalty);
  for (int t = 0; t < trials; ++t) {
    if (hooks.stop && hooks.stop->load(std::memory_order_relaxed)) throw Interrupted();
    out.trials.push_back(trainer.run(streams));
    if (hooks.test_perturbation) hooks.test_perturbation(out.trials.back());
    if (hooks.trials_done) hooks.trials_done->fetch_add(1, std::memory_order_relaxed);
  }
  out.q_sorted_nonzero = trainer.q_sorted_nonzero();
  summarise(out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace vaup::study
