// `vaup gc`: removes what no run will read from a store (study/store/store_gc.hpp decides what).
// Results of configs not named here are never removed silently: only `--unreferenced`, with the
// configs whose units to keep named by --config, removes the files none of them plans. Nothing is
// removed while a run holds the store (its lock, taken exclusively here); --dry-run lists and
// takes no lock. This file parses the options, refuses what is not a store, and prints.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/suite_options.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "study/ablation/ablation_seeds.hpp"
#include "study/plan/plan_survey.hpp"
#include "study/store/store_gc.hpp"
#include "study/store/store_lock.hpp"

namespace vaup::cli {

namespace fs = std::filesystem;

namespace {

struct GcArgs {
  SuiteOptions suite;  // --config (the units to keep), --data, --results, --set
  bool unreferenced = false;
  bool dry_run = false;
  bool json = false;
  bool wait_lock = false;
};

// The store gc is to clean, refused (exit 2) with the options that do not go together, or when
// it is not a directory where a vaup run has been.
paths::Store located_store(const GcArgs& a) {
  const bool configs_given = a.suite.configs_given();
  if (a.unreferenced && !configs_given)
    throw UsageError(
        "--unreferenced: name with --config every config whose units to keep (the default "
        "config alone would remove every other config's units)");
  // --set changes the units of the configs given; without them it would change nothing.
  if (!a.suite.sets.empty() && !configs_given)
    throw UsageError(
        "--set: only with --config (it overrides keys of the configs whose units to keep)");
  if (a.dry_run && a.wait_lock)
    throw UsageError(
        "--wait-lock: not with --dry-run (a dry run takes no lock, so waits for none)");
  const auto located = paths::locate_store(a.suite.results, a.suite.data, a.suite.results_name);
  const fs::path root = located.root;
  const std::string& option = located.placed_by;
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw UsageError(fmt::format("{}: {}: {}", option, root.string(),
                                 ec ? ec.message() : std::string("no such directory")));
  // Only a store: every `vaup run` and shard leaves its lock file there. A directory without one
  // (a dataset, a repository, a typo) is refused before anything in it is looked at.
  if (!fs::exists(study::StoreLock::file_of(root), ec))
    throw UsageError(fmt::format(
        "{}: {}: not a vaup store (no {} there: no vaup run has used it); gc removes nothing",
        option, root.string(), study::StoreLock::file_of(root).filename().string()));
  return located;
}

// What gc removed (or, with --dry-run, would remove) and kept, as JSON or as text.
void print_gc(const GcArgs& a, const paths::Store& located, const study::GcSurvey& survey,
              const study::GcRemoved& gone) {
  const fs::path& root = located.root;
  const auto& doomed = survey.doomed;
  const int kept_unreferenced = survey.kept_unreferenced, kept_live = survey.kept_live;
  const int removed = gone.files;
  const std::uintmax_t freed = gone.bytes;
  const std::uintmax_t listed_bytes = survey.bytes();
  if (a.json) {
    nlohmann::json files = nlohmann::json::array();
    for (const auto& d : doomed)
      files.push_back({{"path", d.path.string()},
                       {"reason", d.reason},
                       {"detail", d.detail},
                       {"bytes", d.bytes}});
    fmt::print("{}\n", nlohmann::json{{"store", root.string()},
                                      {"dry_run", a.dry_run},
                                      {"files", files},
                                      {"bytes", listed_bytes},
                                      {"removed", removed},
                                      {"kept_unreferenced", kept_unreferenced},
                                      {"kept_live_temporaries", kept_live}}
                           .dump(1));
    return;
  }
  for (const auto& d : doomed)
    fmt::print("{} {:<12} {} ({})\n", a.dry_run ? "would remove" : "removed", d.reason,
               d.path.string(), d.detail);
  fmt::print("gc: {} {} file(s), {} bytes, from {}", a.dry_run ? "would remove" : "removed",
             a.dry_run ? doomed.size() : static_cast<std::size_t>(removed),
             a.dry_run ? listed_bytes : freed, root.string());
  if (kept_live > 0) fmt::print("; kept {} temporaries of live writers", kept_live);
  if (kept_unreferenced > 0)
    fmt::print("; kept {} file(s) no config given plans (`--unreferenced` removes them)",
               kept_unreferenced);
  fmt::print("\n");
  if (a.unreferenced && located.source != paths::Store::Source::Option &&
      located.source != paths::Store::Source::BesideData)
    fmt::print(stderr,
               "vaup: gc: {} serves every dataset: --unreferenced kept only the units of the "
               "configs given\n",
               located.placed_by);
}

void gc(const GcArgs& a) {
  const bool configs_given = a.suite.configs_given();
  const auto located = located_store(a);
  const fs::path root = located.root;
  std::set<fs::path> known;
  if (configs_given) {
    for (const auto& s : a.suite.suites())
      for (auto& p :
           study::planned_paths(study::plan_units(s), study::ablation::plan_ablation_units(s)))
        known.insert(std::move(p));
  }
  // The lock before looking: what is listed is then what is removed, and no run starts (or is
  // under way, shards included) meanwhile.
  std::unique_ptr<study::StoreLock> lock;
  if (!a.dry_run) {
    try {
      lock = std::make_unique<study::StoreLock>(root, study::StoreLock::Mode::Exclusive,
                                                a.wait_lock, a.json);
    } catch (const study::StoreBusy& e) {
      throw CommandExit(2, std::string(e.what()) + "; gc removes nothing while a run holds it");
    }
  }
  const auto survey = study::survey_gc(root, configs_given ? &known : nullptr, a.unreferenced);
  for (const auto& w : survey.unreadable_by_us) fmt::print(stderr, "vaup: gc: kept {}\n", w);
  for (const auto& l : survey.links)
    fmt::print(stderr, "vaup: gc: kept {} (gc never follows a link, nor removes one)\n", l);
  const auto gone = a.dry_run ? study::GcRemoved{} : study::remove_gc(root, survey.doomed);
  print_gc(a, located, survey, gone);
}

}  // namespace

void add_gc_command(CLI::App& app) {
  auto a = std::make_shared<GcArgs>();
  auto* cmd = app.add_subcommand(
      "gc",
      "Remove stray files from a store: temporaries of gone writers, .json files that are not "
      "JSON; with --unreferenced, files no config given plans");
  add_suite_options(
      cmd, a->suite,
      {.config_help = "Suite config(s) whose units to keep (needed by --unreferenced)"});
  cmd->add_flag("--unreferenced", a->unreferenced,
                "Also remove the files none of the configs given plans (other configs, engines)");
  cmd->add_flag("-n,--dry-run", a->dry_run, "List what would be removed; remove nothing");
  cmd->add_flag("--json", a->json, "Print the list as JSON");
  cmd->add_flag("--wait-lock", a->wait_lock,
                "When a run holds the store, wait for it instead of exiting 2");
  cmd->callback([a] { gc(*a); });
}

VAUP_REGISTER_COMMAND(add_gc_command, 80);

}  // namespace vaup::cli
