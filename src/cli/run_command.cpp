#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "base/owned_file.hpp"
#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/option_given.hpp"
#include "cli/paths.hpp"
#include "cli/shard_run.hpp"
#include "cli/store_survey.hpp"
#include "cli/suite_options.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "dataset/collect.hpp"
#include "dataset/manifest.hpp"
#include "study/ablation/ablation_seeds.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/code_fingerprint.hpp"
#include "study/config/config_error.hpp"
#include "study/config/limits.hpp"
#include "study/schedule/scheduler.hpp"
#include "study/schedule/shard.hpp"
#include "study/store/force_marker.hpp"
#include "study/store/staleness.hpp"
#include "study/store/store_lock.hpp"

namespace vaup::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) {
  g_stop.store(true);
}

struct RunArgs {
  SuiteOptions suite;  // --config, --data, --results, --set
  std::string only;
  std::string section;
  int jobs = 0;
  bool force = false;
  bool quiet = false;
  std::string shard;  // "K/N": run only shard K of N (implies no dataset)
  bool no_dataset = false;
  bool wait_lock = false;
  bool dry_run = false;
  bool json = false;
  bool yes = false;  // without --config: run the shipped thesis suite without asking
};

nlohmann::json survey_summary(const Survey& survey) {
  int units = 0, tables = 0;
  for (const auto& i : survey.items) (i.kind == "unit" ? units : tables) += 1;
  nlohmann::json j{{"units", units},
                   {"ablation_tables", tables},
                   {"cached", survey.count(ItemState::Current)},
                   {"to_run", survey.to_run()}};
  for (auto s : {ItemState::Missing, ItemState::Corrupt, ItemState::Stale, ItemState::Unchecked,
                 ItemState::Forced, ItemState::Copied})
    j[std::string(state_name(s))] = survey.count(s);
  return j;
}

// "30 units and 1 ablation table: 4 cached, 27 to run (20 missing, 2 corrupt, ...)".
std::string survey_line(const Survey& survey) {
  const auto j = survey_summary(survey);
  std::string why;
  for (auto s : {ItemState::Missing, ItemState::Corrupt, ItemState::Stale, ItemState::Unchecked,
                 ItemState::Forced, ItemState::Copied})
    if (const int n = survey.count(s); n > 0)
      why += fmt::format("{}{} {}", why.empty() ? "" : ", ", n, state_name(s));
  return fmt::format("{} units and {} ablation table(s): {} cached, {} to run{}",
                     j.at("units").get<int>(), j.at("ablation_tables").get<int>(),
                     j.at("cached").get<int>(), j.at("to_run").get<int>(),
                     why.empty() ? "" : " (" + why + ")");
}

// CPU-seconds a trial-step takes, for the estimate bare `vaup run` shows: the thesis suite's
// 631 CPU-s over its 9.17e11 expected trial-steps (docs/performance.md), rounded up.
constexpr double kCpuSecondsPerTrialStep = 0.7e-9;

// `vaup run` without --config would start the whole shipped thesis suite: say what it would
// compute and about how long it takes, and ask for a config or --yes first (exit 2). Nothing to
// compute: nothing to ask.
void ask_before_the_default_suite(const RunArgs& a, const Selection& work) {
  const study::ResultStore store(a.suite.store());
  const auto survey = survey_store(work.units, work.tables, store);
  if (survey.to_run() == 0) return;
  double cost = 0;
  for (std::size_t i = 0; i < work.units.size(); ++i)
    if (survey.items[i].state != ItemState::Current) cost += study::expected_cost(work.units[i]);
  const unsigned cores = a.jobs > 0 ? static_cast<unsigned>(a.jobs)
                                    : std::max(1u, std::thread::hardware_concurrency());
  const double cpu_minutes = cost * kCpuSecondsPerTrialStep / 60;
  fmt::print(
      "vaup run without --config runs the shipped {} into {}:\n  {}\n  about {:.0f} CPU-minutes, "
      "{:.0f} minutes on {} core(s) (estimated from the units' trial-steps)\n",
      paths::kThesisConfig, a.suite.data, survey_line(survey), cpu_minutes, cpu_minutes / cores,
      cores);
  throw UsageError(
      "name the suite: --config experiments/verify-small.json verifies a slice of the thesis in "
      "about two minutes, --config experiments/quick.json runs every code path in seconds; or "
      "give --yes to run the whole thesis suite");
}

// What the run writes, checked before anything is computed (a UsageError naming the option and
// the OS's reason): the store, unless the run has nothing to compute there (then it writes
// nothing in it, so a complete read-only store serves), and the dataset's directory when the run
// may write one. The dry run makes the same checks, so it refuses what the run would.
void check_outputs(const RunArgs& a, const study::ResultStore& store, const Selection& work) {
  check_store_paths(work.units, work.tables, store);
  try {
    paths::check_writable_dir(store.root(), a.suite.store_option());
  } catch (const UsageError&) {
    // Read only when the store cannot be written: the survey reads every unit file.
    if (a.force || !a.shard.empty() || survey_store(work.units, work.tables, store).to_run() > 0)
      throw;
  }
  if (!a.no_dataset && a.shard.empty()) {
    paths::check_writable_dir(a.suite.data, "--data " + a.suite.data);
    // A file of the user's where the dataset goes stops the run before anything is computed.
    try {
      dataset::check_dataset_dir(a.suite.data);
    } catch (const base::ForeignFile& e) {
      throw UsageError(fmt::format("--data {}: {}", a.suite.data, e.what()));
    }
  }
}

// The part of the suites a --section and --only run selects, as the dataset lines say it:
// "section 5.2 only", "counts only", "section 5.2, counts only".
std::string part_text(const RunArgs& a) {
  std::string s = a.section.empty() ? "" : "section " + a.section;
  if (!a.only.empty()) s += (s.empty() ? "" : ", ") + a.only;
  return s + " only";
}

// `vaup run --dry-run`: what the run would compute and why, from the store as it is now; no
// lock (a run under way may change it), nothing computed, nothing written.
void dry_run(const std::vector<study::SuiteConfig>& suites, const study::SuitePlans& plans,
             const Selection& work, const RunArgs& a) {
  const study::ResultStore store(a.suite.store());
  check_outputs(a, store, work);
  // An interrupted forced run of this selection: with --force it resumes (what it redid is
  // kept); without, this run keeps what it has not redone either.
  const auto marker = marker_of(store, force_selection(suites, a.only, a.section),
                                a.force ? "; this forced run would replace it" : "");
  if (marker && !a.force)
    fmt::print(stderr,
               "vaup: a forced run of this selection started {} was interrupted; without "
               "--force this run keeps what it has not redone; `vaup run --force` with the same "
               "options resumes it\n",
               marker->since());
  const auto survey =
      survey_store(work.units, work.tables, store,
                   {.force = a.force, .marker = a.force && marker ? &*marker : nullptr});
  // The dataset is written when every unit of the suites is there after the run: those of the
  // selection will be; the others must be already.
  std::string no_dataset;  // why the run would write no dataset
  // A --section or --only run with the rest still to run: its own part alone.
  bool partial = false;
  if (a.no_dataset)
    no_dataset = "--no-dataset";
  else if (!a.only.empty() || !a.section.empty()) {
    const auto whole = select_work(plans, "", "");
    partial = survey_store(whole.units, whole.tables, store).to_run() > survey.to_run();
  }
  if (a.json) {
    nlohmann::json items = nlohmann::json::array();
    for (const auto& i : survey.items)
      if (i.state != ItemState::Current) items.push_back(item_json(i));
    const nlohmann::json out{
        {"dry_run", true},
        {"configs", config_labels(suites)},
        {"overrides", override_texts(suites)},
        {"store", store.root().string()},
        {"resumes_forced_run_of", a.force && marker ? nlohmann::json(marker->since()) : nullptr},
        {"items", items},
        {"summary", survey_summary(survey)},
        {"writes_dataset", no_dataset.empty()},
        {"partial_dataset", partial}};
    fmt::print("{}\n", out.dump(1));
    return;
  }
  for (const auto& i : survey.items)
    if (i.state != ItemState::Current) fmt::print("{}\n", item_line(i));
  fmt::print("dry run: {}; then {}; nothing computed or written now\n", survey_line(survey),
             !no_dataset.empty() ? "no dataset (" + no_dataset + ")"
             : partial ? fmt::format("a partial dataset ({}) in {}", part_text(a), a.suite.data)
                       : "the dataset in " + a.suite.data);
}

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

// The combinations of options `vaup run` refuses, before anything is read.
void check_run_options(const RunArgs& a) {
  if (a.json && !a.dry_run) throw UsageError("--json: only with --dry-run");
  if (a.dry_run && !a.shard.empty())
    throw UsageError(
        "--dry-run with --shard: `vaup plan --shards N --json` lists each shard's items");
  // A forced run resumes through its marker, which the run completing the selection removes;
  // a shard cannot tell that the other shards are done, so it could neither remove the marker
  // nor leave it (a later --force would then take everything as redone).
  if (a.force && !a.shard.empty())
    throw UsageError(
        "--force with --shard: a forced run's marker can only be completed by a run of the "
        "whole selection; force the units with an unsharded `vaup run --force`, or run the "
        "shards into an empty store");
}

// A forced run marks its start in the store, so that run again after an interrupt it redoes
// only what it had not redone yet; an unforced run says when a forced one of its selection was
// interrupted.
std::optional<study::ForceMarker> begin_forced_run(const study::ResultStore& store,
                                                   const std::string& selection, const RunArgs& a) {
  std::optional<study::ForceMarker> force;
  if (a.force) {
    try {
      force = study::ForceMarker::begin(store, selection);
    } catch (const std::exception& e) {
      throw CommandExit(1, e.what());
    }
    if (!force->replaced().empty())
      fmt::print(stderr,
                 "vaup: replaced the marker of an interrupted forced run of another selection "
                 "({}): it is not resumed\n",
                 force->replaced());
    if (force->resumed() && !a.quiet)
      fmt::print(stderr, "vaup: resuming the forced run started {}: what it recomputed is kept\n",
                 force->since());
  } else if (const auto marker = marker_of(store, selection, ""); marker && !a.quiet) {
    fmt::print(stderr,
               "vaup: a forced run of this selection started {} was interrupted; this run "
               "(without --force) keeps what it has not redone; `vaup run --force` with the "
               "same options resumes it\n",
               marker->since());
  }
  return force;
}

// The units' run as it ended: its problems and stale kinds on stderr, exit 130 when interrupted,
// else its counts (unless --quiet).
void report_units_run(const study::RunSummary& summary, const RunArgs& a) {
  for (const auto& p : summary.problems) fmt::print(stderr, "vaup: recomputed {}\n", p);
  for (const auto& k : summary.stale_kinds) fmt::print(stderr, "vaup: stale: {}\n", k);
  if (summary.interrupted)
    throw CommandExit(
        130, fmt::format("interrupted: {} of {} units done ({} stored now); run the "
                         "same command again to resume",
                         summary.cached + summary.restamped + summary.computed + summary.copied,
                         summary.units, summary.computed + summary.copied));
  if (!a.quiet) {
    fmt::print("{} units: {} cached, {} computed ({} trials){} in {:.1f} s\n", summary.units,
               summary.cached, summary.computed, summary.trials,
               summary.copied > 0
                   ? fmt::format(", {} copied from twins (the same key in another section)",
                                 summary.copied)
                   : "",
               summary.seconds);
    if (summary.sampled > 0 || summary.stale > 0)
      fmt::print(
          "code fingerprint {}: {} units of another sampled (first trial), {} re-stamped, {} "
          "stale and recomputed\n",
          study::code_fingerprint(), summary.sampled, summary.restamped, summary.stale);
  }
}

// The dataset, written when every unit of the suites is there and of this code; of the run's
// selection alone (marked partial) when that is whole but the suites are not.
void write_run_dataset(const study::SuitePlans& plans, const std::vector<paths::Input>& configs,
                       const study::ResultStore& store, const Selection& work, const RunArgs& a,
                       bool computed_now) {
  const auto& [units, tables] = work;
  // A unit of other code not sampled yet (outside --section or --only) may hold results this
  // code would not give, and the dataset would carry its fingerprint.
  // Each unit file read once, for this check and for the dataset.
  const auto stored = dataset::stored_units(plans, store, a.jobs);
  // Counted for the whole suites and for the run's own selection (--section, --only): when
  // the selection is whole but the suites are not, the dataset of that part alone is written,
  // marked partial.
  int missing = 0, unchecked = 0, missing_here = 0, unchecked_here = 0;
  const bool selected = !a.section.empty() || !a.only.empty();
  std::set<std::string> here;  // the selection's units and tables, by their store paths
  for (const auto& u : units) here.insert(u.relative_path().string());
  for (const auto& t : tables) here.insert(t.relative_path().string());
  for (const auto& plan : plans) {
    for (const auto& u : plan.units) {
      const auto& loaded = stored.at(u);
      const int m = loaded.result ? 0 : 1;
      const int c =
          loaded.result && loaded.result->code_fingerprint != study::code_fingerprint() ? 1 : 0;
      missing += m;
      unchecked += c;
      if (here.count(u.relative_path().string())) missing_here += m, unchecked_here += c;
    }
    for (const auto& t : plan.tables) {
      std::string problem;
      const int m = study::ablation::load_ablation(store, t, problem).has_value() ? 0 : 1;
      missing += m;
      if (here.count(t.relative_path().string())) missing_here += m;
    }
  }
  std::vector<std::string> labels;
  for (const auto& c : configs) labels.push_back(c.label);
  const bool partial =
      (missing > 0 || unchecked > 0) && selected && missing_here == 0 && unchecked_here == 0;
  if (partial) {
    dataset::DatasetPart part;
    if (!a.section.empty()) part.sections = {a.section};
    part.only = a.only;
    const auto d = dataset::write_dataset(plans, labels, stored, a.suite.data, computed_now, part);
    if (!a.quiet)
      fmt::print(
          "dataset (partial: {}; the suite has {} units still to run): {} tally rows, {} "
          "performance rows, {} ablation tables in {}\n",
          part_text(a), missing, d.counts_rows, d.performance_rows, d.ablation_tables,
          a.suite.data);
    return;
  }
  if (missing > 0 || unchecked > 0) {
    if (!a.quiet) {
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
  const auto d = dataset::write_dataset(plans, labels, stored, a.suite.data, computed_now);
  if (!a.quiet)
    fmt::print("dataset: {} tally rows, {} performance {}, {} ablation tables in {}\n",
               d.counts_rows, d.performance_rows,
               d.curves ? "curves" : "rows (without curves: \"dataset\": {\"curves\": false})",
               d.ablation_tables, a.suite.data);
}

void run_suites(const RunArgs& a) {
  check_run_options(a);
  const auto configs = a.suite.config_files();
  const auto suites = load_suite_files(configs, a.suite.sets);
  if (!a.no_dataset) (void)dataset_options(suites);
  // Planned once: the selection, the store's survey and the dataset are of these units.
  const auto plans = study::plan_suites(suites);
  const auto work = select_work(plans, a.only, a.section);
  if (a.dry_run) return dry_run(suites, plans, work, a);
  if (!a.suite.configs_given() && !a.yes && a.shard.empty()) ask_before_the_default_suite(a, work);
  const auto& [units, tables] = work;
  const study::ResultStore store(a.suite.store());
  check_outputs(a, store, work);
  // The lock first: while --wait-lock waits, Ctrl-C ends the process at once (nothing is in
  // flight yet); the handlers, which let units in flight finish, come after.
  const auto lock = lock_store(store, a);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  if (!a.shard.empty())
    return run_shard(a.shard, units, tables, store, {a.jobs, a.force, a.quiet, &g_stop});
  const auto selection = force_selection(suites, a.only, a.section);
  std::optional<study::ForceMarker> force = begin_forced_run(store, selection, a);
  study::RunOptions options{.jobs = a.jobs, .force = a.force, .quiet = a.quiet, .stop = &g_stop};
  if (force)
    options.force_redone = [&](const study::Unit& u, const study::UnitResult& r) {
      return force->redone(store.root() / u.relative_path(), r.finished_at);
    };
  const auto summary = study::run_units(units, store, options);
  report_units_run(summary, a);
  const int tables_run = run_ablation_tables(tables, store, a, force ? &*force : nullptr);
  if (force) force->complete();
  const bool computed_now = summary.computed > 0 || tables_run > 0;
  if (a.no_dataset) return;
  write_run_dataset(plans, configs, store, work, a, computed_now);
}

// The switches of `vaup run` after --shard, in the order its --help lists them.
struct RunSwitch {
  const char* names;
  bool RunArgs::*member;
  const char* help;
};
constexpr RunSwitch kRunSwitches[] = {
    {"--no-dataset", &RunArgs::no_dataset, "Run units only; do not write the dataset"},
    {"--wait-lock", &RunArgs::wait_lock,
     "When another vaup run holds the store, wait for it instead of exiting 2"},
    {"-n,--dry-run", &RunArgs::dry_run,
     "List what would run and why (missing, corrupt, stale, unchecked, forced); compute and "
     "write nothing"},
    {"--json", &RunArgs::json, "With --dry-run: print the list as JSON"},
    {"-y,--yes", &RunArgs::yes,
     "Without --config: run the shipped thesis suite without asking first"}};

}  // namespace

void add_run_commands(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "Run a suite's units (cached, parallel, resumable)");
  add_suite_options(run, args->suite);
  run->add_option("--only", args->only, "counts, performance or ablation")
      ->check(CLI::IsMember({"counts", "performance", "ablation"}));
  run->add_option("--section", args->section, "Only this section, e.g. 5.2");
  run->add_option("-j,--jobs", args->jobs, "Threads (default: all cores)")
      ->transform(count_in(0, study::limits::kJobs));
  run->add_flag("-f,--force", args->force, "Recompute finished units");
  run->add_flag("-q,--quiet", args->quiet, "No progress lines");
  run->add_option("--shard", args->shard,
                  "K/N: only shard K (0-based) of N, cost-balanced; writes units, no dataset; "
                  "not with --force");
  for (const auto& [names, member, help] : kRunSwitches)
    run->add_flag(names, (*args).*member, help);
  run->callback([args] { run_suites(*args); });

  add_status_command(app);
}

VAUP_REGISTER_COMMAND(add_run_commands, 70);

}  // namespace vaup::cli
