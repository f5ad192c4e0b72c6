#include "study/scheduler.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <ctime>
#include <map>
#include <memory>
#include <tuple>

#include "study/progress.hpp"
#include "study/trial_batch.hpp"

namespace vaup::study {

namespace {
std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", tm);
}
}  // namespace

RunSummary run_units(const std::vector<Unit>& units, const ResultStore& store,
                     const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RunSummary summary;
  summary.units = static_cast<int>(units.size());
  if (!options.shared_store) store.remove_temporaries();

  std::vector<const Unit*> pending;
  for (const auto& u : units) {
    if (!options.force) {
      auto loaded = store.load(u);
      if (loaded.result) {
        ++summary.cached;
        continue;
      }
      if (!loaded.problem.empty()) summary.problems.push_back(loaded.problem);
    }
    pending.push_back(&u);
    if (options.shared_store) store.remove_temporaries_of(u);
  }

  // One compiled model per (level, action set, step limit), shared read-only by all threads.
  using ModelKey = std::tuple<std::string, gridworld::ActionSet, int>;
  std::map<ModelKey, std::unique_ptr<mdp::TabularModel>> models;
  long trials_total = 0;
  for (const Unit* u : pending) {
    auto& m = models[{u->spec.env, u->spec.action_set, u->spec.step_limit}];
    if (!m) m = std::make_unique<mdp::TabularModel>(compile_for(u->spec));
    trials_total += u->trials;
  }

  Progress progress(static_cast<int>(pending.size()), trials_total,
                    options.quiet || pending.empty());
  BatchHooks hooks{options.stop, &progress.trials()};
  std::atomic<int> computed{0};
  try {
    tbb::task_arena arena(options.jobs > 0 ? options.jobs : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, pending.size(), [&](std::size_t i) {
        const Unit& u = *pending[i];
        const auto& model = *models.at({u.spec.env, u.spec.action_set, u.spec.step_limit});
        const auto batch =
            run_trials(model, u.spec, u.trials, u.seed, -1, u.seed_identity(), hooks);
        store.save(u, UnitResult::from_batch(batch, utc_now()));
        computed.fetch_add(1);
        progress.unit_done();
      });
    });
  } catch (const Interrupted&) {
    summary.interrupted = true;
  }
  progress.finish();
  summary.computed = computed.load();
  summary.trials = progress.trials().load();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace vaup::study
