#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/paths.hpp"
#include "cli/option_given.hpp"
#include "cli/shard_run.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "dataset/collect.hpp"
#include "study/ablation/ablation_seeds.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/code_fingerprint.hpp"
#include "study/config_error.hpp"
#include "study/force_marker.hpp"
#include "study/limits.hpp"
#include "study/scheduler.hpp"
#include "study/staleness.hpp"
#include "study/store_lock.hpp"

namespace vaup::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) {
  g_stop.store(true);
}

struct RunArgs {
  std::vector<std::string> configs;  // empty: the shipped experiments/thesis.json
  std::string only;
  std::string section;
  std::string results;  // empty: <data>/units
  std::string data{paths::kData};
  int jobs = 0;
  bool force = false;
  bool quiet = false;
  std::string shard;  // "K/N": run only shard K of N (implies no dataset)
  bool no_dataset = false;
  bool wait_lock = false;
};

// The store's lock for this run (store_lock.hpp): shared for a shard, else exclusive; a busy
// store is exit 2 unless --wait-lock.
std::unique_ptr<study::StoreLock> lock_store(const study::ResultStore& store, const RunArgs& a) {
  try {
    return std::make_unique<study::StoreLock>(
        store.root(),
        a.shard.empty() ? study::StoreLock::Mode::Exclusive : study::StoreLock::Mode::Shared,
        a.wait_lock, a.quiet);
  } catch (const study::StoreBusy& e) {
    throw CommandExit(2, e.what());
  }
}

// Ablation tables run one after another, each on all cores; a stop request is honoured between
// tables (one takes seconds). With --force, `force` says which tables this forced run redid.
int run_ablation_tables(const std::vector<study::ablation::AblationUnit>& tables,
                        const study::ResultStore& store, const RunArgs& args,
                        const study::ForceMarker* force) {
  int run = 0;
  std::vector<const study::ablation::AblationUnit*> todo;
  for (const auto& t : tables) {
    std::string problem;
    const bool keep = !args.force || (force && force->redone(store.root() / t.relative_path()));
    if (keep && study::ablation::load_ablation(store, t, problem)) continue;
    // Seeds computed by the shards of an array: the missing ones, then the table from them.
    if (!args.force && study::ablation::complete_from_pieces(store, t, args.jobs)) {
      ++run;
      continue;
    }
    if (!problem.empty()) fmt::print(stderr, "vaup: recomputed {}\n", problem);
    todo.push_back(&t);
  }
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const auto& t = *todo[k];
    if (g_stop.load())
      throw CommandExit(130, fmt::format("interrupted before {} ({} of {} ablation tables done); "
                                         "run the same command again to resume",
                                         t.label(), k, todo.size()));
    if (!args.quiet) fmt::print(stderr, "{} ({}/{}) ...\n", t.label(), k + 1, todo.size());
    study::ablation::AblationOptions options;
    options.rng = t.rng;
    options.episodes = t.episodes;
    const auto table =
        study::ablation::run_ablation(t.table, t.seed, t.seeds, args.jobs, t.profile, options);
    study::ablation::save_ablation(store, t, table);
    if (!args.quiet)
      fmt::print(stderr, "{} ({}/{}) done in {:.1f} s\n", t.label(), k + 1, todo.size(),
                 table.seconds);
    ++run;
  }
  if (g_stop.load()) throw CommandExit(130, "interrupted; run the same command again to resume");
  return run;
}

// What a forced run redoes, for its marker (force_marker.hpp): the same selection resumes it.
std::string selection_of(const RunArgs& a) {
  std::string out;
  for (const auto& c : a.configs) out += "config=" + c + ";";
  return out + "only=" + a.only + ";section=" + a.section;
}

void add_suite_options(CLI::App* cmd, RunArgs& a) {
  cmd->add_option("-c,--config", a.configs,
                  "Suite config(s) " + paths::shipped_default(paths::kThesisConfig));
  cmd->add_option("--data", a.data, "The dataset directory (default report/data)");
  cmd->add_option("--results", a.results, "Unit result store (default <data>/units)");
}

}  // namespace

void add_run_commands(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "Run a suite's units (cached, parallel, resumable)");
  add_suite_options(run, *args);
  run->add_option("--only", args->only, "counts, performance or ablation")
      ->check(CLI::IsMember({"counts", "performance", "ablation"}));
  run->add_option("--section", args->section, "Only this section, e.g. 5.2");
  run->add_option("-j,--jobs", args->jobs, "Threads (default: all cores)")
      ->transform(count_in(0, study::limits::kJobs));
  run->add_flag("-f,--force", args->force, "Recompute finished units");
  run->add_flag("-q,--quiet", args->quiet, "No progress lines");
  run->add_option("--shard", args->shard,
                  "K/N: only shard K (0-based) of N, cost-balanced; writes units, no dataset");
  run->add_flag("--no-dataset", args->no_dataset, "Run units only; do not write the dataset");
  run->add_flag("--wait-lock", args->wait_lock,
                "When another vaup run holds the store, wait for it instead of exiting 2");
  run->callback([args] {
    const auto configs = paths::inputs(args->configs, paths::kThesisConfig);
    const auto suites = load_suite_files(configs);
    auto [units, tables] = select_work(suites, args->only, args->section);
    const study::ResultStore store(paths::store(args->results, args->data));
    // The lock first: while --wait-lock waits, Ctrl-C ends the process at once (nothing is in
    // flight yet); the handlers, which let units in flight finish, come after.
    const auto lock = lock_store(store, *args);
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    if (!args->shard.empty())
      return run_shard(args->shard, units, tables, store,
                       {args->jobs, args->force, args->quiet, &g_stop});
    // A forced run marks its start in the store, so that run again after an interrupt it redoes
    // only what it had not redone yet.
    std::optional<study::ForceMarker> force;
    if (args->force) {
      try {
        force.emplace(store, selection_of(*args));
      } catch (const std::exception& e) {
        throw CommandExit(1, e.what());
      }
      if (force->resumed() && !args->quiet)
        fmt::print(stderr, "vaup: resuming the forced run started {}: what it recomputed is kept\n",
                   force->since());
    }
    const auto summary = study::run_units(units, store,
                                          {.jobs = args->jobs,
                                           .force = args->force,
                                           .quiet = args->quiet,
                                           .stop = &g_stop,
                                           .force_since = force ? force->since() : ""});
    for (const auto& p : summary.problems) fmt::print(stderr, "vaup: recomputed {}\n", p);
    for (const auto& k : summary.stale_kinds) fmt::print(stderr, "vaup: stale: {}\n", k);
    if (summary.interrupted)
      throw CommandExit(
          130, fmt::format("interrupted: {} of {} units done ({} stored now); run the "
                           "same command again to resume",
                           summary.cached + summary.restamped + summary.computed, summary.units,
                           summary.computed));
    if (!args->quiet) {
      fmt::print("{} units: {} cached, {} computed ({} trials) in {:.1f} s\n", summary.units,
                 summary.cached, summary.computed, summary.trials, summary.seconds);
      if (summary.sampled > 0 || summary.stale > 0)
        fmt::print(
            "code fingerprint {}: {} units of another sampled (first trial), {} re-stamped, {} "
            "stale and recomputed\n",
            study::code_fingerprint(), summary.sampled, summary.restamped, summary.stale);
    }
    const int tables_run = run_ablation_tables(tables, store, *args, force ? &*force : nullptr);
    if (force) force->complete();
    const bool computed_now = summary.computed > 0 || tables_run > 0;
    if (args->no_dataset) return;
    // The dataset covers whole suites, so it is written only when every unit is there.
    // and of this code: a unit of other code not sampled yet (outside --section or --only) may
    // hold results this code would not give, and the dataset would carry its fingerprint.
    int missing = 0, unchecked = 0;
    for (const auto& s : suites) {
      for (const auto& u : study::plan_units(s)) {
        const auto loaded = store.load(u);
        if (!loaded.result)
          ++missing;
        else if (loaded.result->code_fingerprint != study::code_fingerprint())
          ++unchecked;
      }
      for (const auto& t : study::ablation::plan_ablation_units(s)) {
        std::string problem;
        missing += study::ablation::load_ablation(store, t, problem).has_value() ? 0 : 1;
      }
    }
    if (missing > 0 || unchecked > 0) {
      if (!args->quiet) {
        if (missing > 0)
          fmt::print(
              "dataset not written: the suite has {} units still to run (see `vaup "
              "status`)\n",
              missing);
        else
          fmt::print(
              "dataset not written: {} units of the suite are of other code and not yet "
              "checked; run `vaup run` on the whole suite (without --section or --only)\n",
              unchecked);
      }
      return;
    }
    std::vector<std::string> labels;
    for (const auto& c : configs) labels.push_back(c.label);
    const auto d = dataset::write_dataset(suites, labels, store, args->data, computed_now);
    if (!args->quiet)
      fmt::print("dataset: {} tally rows, {} performance curves, {} ablation tables in {}\n",
                 d.counts_rows, d.performance_rows, d.ablation_tables, args->data);
  });

  auto sargs = std::make_shared<RunArgs>();
  auto* status = app.add_subcommand("status", "Which units are done, missing or stale");
  add_suite_options(status, *sargs);
  status->callback([sargs] {
    const auto suites = load_suite_files(paths::inputs(sargs->configs, paths::kThesisConfig));
    const study::ResultStore store(paths::store(sargs->results, sargs->data));
    std::vector<study::Unit> all;
    std::map<std::string, std::array<int, 3>> rows;  // done, missing, unusable
    const auto fingerprint = study::code_fingerprint();
    const auto record = study::load_stale_record(store);
    // Stored units of another code fingerprint, by kind and why: to be sampled or recomputed.
    std::map<std::string, std::map<study::Freshness, int>> stale;
    for (const auto& s : suites) {
      for (auto& u : study::plan_units(s)) {
        auto loaded = store.load(u);
        auto& r = rows[fmt::format("{} {} {}", u.section, study::study_name(u.study),
                                   gridworld::action_set_name(u.spec.action_set))];
        if (loaded.result) {
          ++r[0];
          const auto f = study::freshness_of(u, *loaded.result, fingerprint, record);
          if (f != study::Freshness::Current) ++stale[study::stale_kind(u)][f];
        } else if (loaded.problem.empty())
          ++r[1];
        else {
          ++r[2];
          fmt::print("unusable: {}\n", loaded.problem);
        }
        all.push_back(std::move(u));
      }
    }
    fmt::print("{:<32} {:>6} {:>8} {:>9}\n", "section study action-set", "done", "missing",
               "unusable");
    std::array<int, 3> total{};
    for (const auto& [k, r] : rows) {
      fmt::print("{:<32} {:>6} {:>8} {:>9}\n", k, r[0], r[1], r[2]);
      for (int i = 0; i < 3; ++i)
        total[static_cast<std::size_t>(i)] += r[static_cast<std::size_t>(i)];
    }
    fmt::print("{:<32} {:>6} {:>8} {:>9}\n", "all", total[0], total[1], total[2]);
    for (const auto& [kind, by] : stale)
      for (const auto& [f, n] : by) {
        std::string why;
        if (f == study::Freshness::FoundStale)
          why = "stale: a sample found a mismatch (" + record.kinds.at(kind) +
                "); `vaup run` recomputes them";
        else if (f == study::Freshness::Unstamped)
          why = "no code fingerprint (written before fingerprints); not yet sampled";
        else
          why = fmt::format("code fingerprint differs from this binary's {}; not yet sampled",
                            fingerprint);
        fmt::print("{} done unit(s) of {}: {}\n", n, kind, why);
      }
    std::set<std::filesystem::path> known;
    for (const auto& u : all) known.insert(u.relative_path());
    for (const auto& s : suites)
      for (const auto& t : study::ablation::plan_ablation_units(s)) {
        known.insert(t.relative_path());
        for (const auto& p : study::ablation::seed_pieces(t)) known.insert(p.relative_path());
        std::string problem;
        const bool done = study::ablation::load_ablation(store, t, problem).has_value();
        fmt::print("{:<32} {:>6} {:>8} {:>9}\n", t.section + " ablation " + t.table, done ? 1 : 0,
                   done || !problem.empty() ? 0 : 1, problem.empty() ? 0 : 1);
        if (const int seeds = done ? 0 : study::ablation::stored_pieces(store, t); seeds > 0)
          fmt::print("{:<32} {} of {} seeds done by shards\n", "", seeds, t.seeds);
        if (!problem.empty()) fmt::print("unusable: {}\n", problem);
      }
    auto strays = store.strays(known);
    // `vaup slurm submit` keeps its scripts and logs in the store's slurm/ directory.
    std::erase_if(strays, [&](const std::filesystem::path& p) {
      return *std::filesystem::relative(p, store.root()).begin() == "slurm";
    });
    if (!strays.empty())
      fmt::print(
          "{} stale file(s) in {} from other configs or engine versions (not used), e.g. {}\n",
          strays.size(), store.root().string(), strays.front().string());
  });
}

}  // namespace vaup::cli
