#include "study/scheduler.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <tuple>

#include "study/forked_pool.hpp"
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
  std::set<const Unit*> pending_set;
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
    pending_set.insert(&u);
  }

  // The jobs: a unit each, but a forked-pool worker's tasks run in turn on one stream, so a
  // chain with any task pending is recomputed whole (its finished tasks come out the same).
  struct Job {
    std::vector<const Unit*> units;
    const PoolChain* chain = nullptr;
  };
  const auto chains = forked_pool_chains(units);
  std::set<const Unit*> chained;
  std::vector<Job> jobs;
  for (const auto& c : chains) {
    bool any = false;
    for (const Unit* u : c.tasks) any |= pending_set.count(u) > 0;
    for (const Unit* u : c.tasks) chained.insert(u);
    if (!any) continue;
    for (const Unit* u : c.tasks)
      if (!pending_set.count(u)) {
        pending.push_back(u);  // recomputed with its chain
        --summary.cached;
      }
    jobs.push_back(Job{c.tasks, &c});
  }
  for (const Unit* u : pending)
    if (!chained.count(u)) jobs.push_back(Job{{u}, nullptr});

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
      tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t i) {
        const Job& job = jobs[i];
        std::optional<agents::ReferenceStreams> streams;
        if (job.chain) {
          // The parent's numpy state for the worker's first task; a fresh Python random.
          streams.emplace(job.units.front()->seed);
          streams->reseed_python(
              worker_python_seed(job.units.front()->seed, job.chain->pool, job.chain->worker));
        }
        for (const Unit* unit : job.units) {
          const Unit& u = *unit;
          const auto& model = *models.at({u.spec.env, u.spec.action_set, u.spec.step_limit});
          BatchResult batch;
          if (u.rng == agents::RngKind::Reference) {
            if (!job.chain) streams.emplace(u.reference_seed());
            batch = run_reference_trials(model, u.spec, u.trials, *streams, hooks);
          } else {
            batch = run_trials(model, u.spec, u.trials, u.seed, -1, u.seed_identity(), hooks);
          }
          store.save(u, UnitResult::from_batch(batch, utc_now()));
          computed.fetch_add(1);
          progress.unit_done();
        }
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
