#include "study/schedule/scheduler.hpp"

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

#include "study/code_fingerprint.hpp"
#include "study/schedule/progress.hpp"
#include "study/store/staleness.hpp"
#include "study/trials/forked_pool.hpp"
#include "study/trials/trial_batch.hpp"

namespace vaup::study {

namespace {
std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", tm);
}
}  // namespace

namespace {

using ModelKey = std::tuple<std::string, gridworld::ActionSet, int>;
using Models = std::map<ModelKey, std::unique_ptr<mdp::TabularModel>>;

const mdp::TabularModel& model_of(Models& models, const Unit& u) {
  auto& m = models[{u.spec.env, u.spec.action_set, u.spec.step_limit}];
  if (!m) m = std::make_unique<mdp::TabularModel>(compile_for(u.spec));
  return *m;
}

// Whether a test alters the unit's trials (RunOptions::test_perturbation).
bool perturbed(const Unit& u, const RunOptions& options) {
  return options.test_perturbation && options.test_perturb_unit && options.test_perturb_unit(u);
}

BatchHooks hooks_for(const Unit& u, const RunOptions& options, std::atomic<long>* trials_done) {
  BatchHooks hooks{options.stop, trials_done, {}};
  if (perturbed(u, options)) hooks.test_perturbation = options.test_perturbation;
  return hooks;
}

struct Candidate {
  const Unit* unit;
  UnitResult stored;
  bool agrees = false;
  std::string why;
};

// Reruns the first trial of each candidate (on `arena`'s threads) and compares. Each sample
// draws the stream its trial 0 drew, so the verdicts do not depend on threads or order.
void sample(std::vector<Candidate>& candidates, const Models& models, const RunOptions& options,
            tbb::task_arena& arena) {
  Progress progress(static_cast<int>(candidates.size()), static_cast<long>(candidates.size()),
                    options.quiet || candidates.empty());
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t i) {
      auto& c = candidates[i];
      const Unit& u = *c.unit;
      const auto& model = *models.at({u.spec.env, u.spec.action_set, u.spec.step_limit});
      const auto hooks = hooks_for(u, options, &progress.trials());
      BatchResult first;
      if (u.rng == agents::RngKind::Reference) {
        agents::ReferenceStreams streams(u.reference_seed());
        first = run_reference_trials(model, u.spec, 1, streams, hooks);
      } else {
        first = run_trials(model, u.spec, 1, u.seed, -1, u.seed_identity(), hooks);
      }
      c.agrees = sample_agrees(u, c.stored, first.trials.at(0), c.why);
      progress.unit_done();
    });
  });
  progress.finish();
}

// The units to compute, in the order found, and a set of them for lookups.
struct Pending {
  std::vector<const Unit*> units;
  std::set<const Unit*> set;
  bool has(const Unit* u) const { return set.count(u) > 0; }
};

// What a run does with its stored units before it computes anything: the stale record it
// judges them by and the units to sample or compute.
struct Triage {
  std::string fingerprint;
  StaleRecord record;
  Pending pending;
  std::vector<Candidate> candidates;
};

void add_pending(Triage& t, const Unit& u, const ResultStore& store, const RunOptions& options) {
  t.pending.units.push_back(&u);
  if (options.shared_store) store.remove_temporaries_of(u);
  t.pending.set.insert(&u);
}

// Loads each unit's stored result and sorts the unit: current (counted as cached), a candidate
// to sample, copied from a current twin, or pending.
void triage(const std::vector<Unit>& units, const ResultStore& store, const RunOptions& options,
            Triage& t, RunSummary& summary) {
  for (const auto& u : units) {
    auto loaded = options.force && !options.force_redone ? ResultStore::Loaded{} : store.load(u);
    // A forced run recomputes what finished before it started; what it redid already is kept.
    const bool redone = options.force && loaded.result && options.force_redone(u, *loaded.result);
    if (!options.force || redone) {
      if (loaded.result) {
        const auto f = freshness_of(u, *loaded.result, t.fingerprint, t.record);
        if (f == Freshness::Current) {
          ++summary.cached;
          continue;
        }
        const bool can_sample = !options.shared_store && !(u.rng == agents::RngKind::Reference &&
                                                           u.streams == StreamMode::ForkedPool);
        if (f != Freshness::FoundStale && can_sample) {
          t.candidates.push_back({&u, std::move(*loaded.result), false, {}});
          continue;
        }
        ++summary.stale;
      } else if (!loaded.problem.empty()) {
        summary.problems.push_back(loaded.problem);
      } else if (!options.force && !perturbed(u, options)) {
        // Missing here, but computed by this code under another section: copied, not rerun.
        if (const auto twin = store.load_twin(u, [&](const UnitResult& r) {
              return freshness_of(u, r, t.fingerprint, t.record) == Freshness::Current;
            })) {
          store.save_copy(u, *twin);
          ++summary.copied;
          continue;
        }
      }
    }
    add_pending(t, u, store, options);
  }
}

// Samples the candidates and settles each kind: a kind is stale when any of its samples differs
// (the first such unit, in plan order, is named); its sampled units become pending, the others'
// are re-stamped. Throws Interrupted when the run is stopped while sampling.
void settle_candidates(Triage& t, const Models& models, const ResultStore& store,
                       const RunOptions& options, tbb::task_arena& arena, RunSummary& summary) {
  if (t.candidates.empty()) return;
  sample(t.candidates, models, options, arena);
  summary.sampled = static_cast<int>(t.candidates.size());
  bool found = false;
  for (const auto& c : t.candidates)
    if (!c.agrees && !t.record.kinds.count(stale_kind(*c.unit))) {
      t.record.kinds[stale_kind(*c.unit)] = c.why;
      found = true;
    }
  if (found) save_stale_record(store, t.record);  // a stopped run need not sample them again
  for (const auto& c : t.candidates) {
    if (t.record.kinds.count(stale_kind(*c.unit))) {
      ++summary.stale;
      add_pending(t, *c.unit, store, options);
    } else {
      store.restamp(*c.unit, t.fingerprint);
      ++summary.restamped;
    }
  }
}

// A job: a unit, or a forked-pool worker's chain of units on one stream, and the twins stored
// from its trials.
struct Job {
  std::vector<const Unit*> units;
  const PoolChain* chain = nullptr;
  std::vector<const Unit*> twins{};
};

struct Jobs {
  std::vector<Job> jobs;
  long trials = 0;  // of the computed units (twins are copied)
};

// The jobs: a unit each, but a forked-pool worker's tasks run in turn on one stream, so a chain
// with any task pending is recomputed whole (its finished tasks come out the same; they join
// `pending` and leave the cached count). A pending unit's twins pending too (the same key in
// other sections) are stored from its trials, not computed again.
Jobs plan_jobs(const std::vector<PoolChain>& chains, Pending& pending, Models& models,
               const RunOptions& options, RunSummary& summary) {
  Jobs out;
  std::set<const Unit*> chained;
  for (const auto& c : chains) {
    bool any = false;
    for (const Unit* u : c.tasks) any |= pending.has(u);
    for (const Unit* u : c.tasks) chained.insert(u);
    if (!any) continue;
    for (const Unit* u : c.tasks)
      if (!pending.has(u)) {
        pending.units.push_back(u);  // recomputed with its chain
        model_of(models, *u);
        --summary.cached;
      }
    out.jobs.push_back(Job{c.tasks, &c});
  }
  // Twins are told apart by what a test perturbs too, so a perturbed unit never lends its
  // trials to one that is not.
  std::map<std::pair<std::string, bool>, std::size_t> job_of_key;
  for (const Unit* u : pending.units) {
    if (chained.count(u) || !u->has_twins()) {
      if (!chained.count(u)) out.jobs.push_back(Job{{u}, nullptr});
      out.trials += u->trials;
      continue;
    }
    const auto [it, first] =
        job_of_key.try_emplace({u->key(), perturbed(*u, options)}, out.jobs.size());
    if (first) {
      out.jobs.push_back(Job{{u}, nullptr});
      out.trials += u->trials;
    } else {
      out.jobs[it->second].twins.push_back(u);
    }
  }
  return out;
}

// Computes one job's units in turn and stores each, and its twins from its trials.
void compute_job(const Job& job, const Models& models, const ResultStore& store,
                 const RunOptions& options, const std::string& fingerprint, Progress& progress,
                 std::atomic<int>& computed, std::atomic<int>& copied) {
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
    const auto hooks = hooks_for(u, options, &progress.trials());
    BatchResult batch;
    if (u.rng == agents::RngKind::Reference) {
      if (!job.chain) streams.emplace(u.reference_seed());
      batch = run_reference_trials(model, u.spec, u.trials, *streams, hooks);
    } else {
      batch = run_trials(model, u.spec, u.trials, u.seed, -1, u.seed_identity(), hooks);
    }
    auto result = UnitResult::from_batch(batch, utc_now());
    result.code_fingerprint = fingerprint;
    store.save(u, result);
    computed.fetch_add(1);
    progress.unit_done();
    for (const Unit* twin : job.twins) {
      auto copy = result;
      copy.copied_from = u.relative_path().generic_string();
      store.save(*twin, copy);
      copied.fetch_add(1);
      progress.unit_done();
    }
  }
}

// Computes the jobs on `arena`'s threads; an interrupted run keeps what it stored.
void compute_jobs(const Jobs& jobs, int pending, const Models& models, const ResultStore& store,
                  const RunOptions& options, const std::string& fingerprint, tbb::task_arena& arena,
                  RunSummary& summary) {
  Progress progress(pending, jobs.trials, options.quiet || pending == 0);
  std::atomic<int> computed{0}, copied{0};
  try {
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, jobs.jobs.size(), [&](std::size_t i) {
        compute_job(jobs.jobs[i], models, store, options, fingerprint, progress, computed, copied);
      });
    });
  } catch (const Interrupted&) {
    summary.interrupted = true;
  }
  progress.finish();
  summary.computed = computed.load();
  summary.copied += copied.load();
  summary.trials = progress.trials().load();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RunSummary run_units(const std::vector<Unit>& units, const ResultStore& store,
                     const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RunSummary summary;
  summary.units = static_cast<int>(units.size());
  Triage t;
  t.fingerprint =
      options.code_fingerprint.empty() ? std::string(code_fingerprint()) : options.code_fingerprint;
  if (!options.shared_store) store.remove_temporaries();
  t.record = load_stale_record(store);
  if (t.record.code_fingerprint != t.fingerprint) t.record = {t.fingerprint, {}};
  triage(units, store, options, t, summary);

  // One compiled model per (level, action set, step limit), shared read-only by all threads.
  Models models;
  for (const auto& c : t.candidates) model_of(models, *c.unit);
  for (const Unit* u : t.pending.units) model_of(models, *u);

  tbb::task_arena arena(options.jobs > 0 ? options.jobs : tbb::task_arena::automatic);
  try {
    settle_candidates(t, models, store, options, arena, summary);
  } catch (const Interrupted&) {
    summary.interrupted = true;
    summary.seconds = seconds_since(start);
    return summary;
  }
  for (const auto& [kind, why] : t.record.kinds) summary.stale_kinds.push_back(kind + ": " + why);

  const auto chains = forked_pool_chains(units);
  const Jobs jobs = plan_jobs(chains, t.pending, models, options, summary);
  compute_jobs(jobs, static_cast<int>(t.pending.units.size()), models, store, options,
               t.fingerprint, arena, summary);
  summary.seconds = seconds_since(start);
  return summary;
}

}  // namespace vaup::study
