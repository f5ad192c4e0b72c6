#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "agents/random.hpp"
#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/config_error.hpp"
#include "study/dataset.hpp"
#include "study/scheduler.hpp"

namespace vaup::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) {
  g_stop.store(true);
}

struct RunArgs {
  std::vector<std::string> configs{"experiments/thesis.json"};
  std::string only;
  std::string section;
  std::string results = "report/data/units";
  std::string data = "report/data";
  int jobs = 0;
  bool force = false;
  bool quiet = false;
};

std::vector<study::SuiteConfig> load_suites(const std::vector<std::string>& files) {
  std::vector<study::SuiteConfig> suites;
  std::set<std::string> sections;
  for (const auto& f : files) {
    try {
      suites.push_back(study::load_suite(f));
    } catch (const study::ConfigError& e) {
      throw UsageError(e.what());
    }
    for (const auto& s : suites.back().sections)
      if (!sections.insert(s.id).second)
        throw UsageError(
            fmt::format("{}: key 'sections': section '{}' is already defined by "
                        "another config",
                        f, s.id));
  }
  return suites;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string git_commit() {
  std::string out;
  if (FILE* p = popen("git rev-parse --short=12 HEAD 2>/dev/null", "r")) {
    char buf[64];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

// What the report's first page states. Derived from the store (unit times and finish dates),
// so a cached rerun rewrites the same bytes; the commit is refreshed only when units ran.
void write_provenance(const RunArgs& args, const std::vector<study::SuiteConfig>& suites,
                      const study::ResultStore& store, bool computed_now) {
  const auto path = std::filesystem::path(args.data) / "provenance.json";
  std::string commit = "unknown";
  if (std::ifstream old(path); old) {
    try {
      commit = nlohmann::json::parse(old).value("git_commit", "unknown");
    } catch (const std::exception&) {
    }
  }
  if (computed_now || commit == "unknown") commit = git_commit();
  nlohmann::json configs = nlohmann::json::array();
  long trials = 0;
  int units = 0;
  double seconds = 0;
  std::string last;
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const auto& s = suites[i];
    configs.push_back(
        {{"file", args.configs[i]},
         {"name", s.name},
         {"hash", fmt::format("{:016x}", agents::fnv1a64(read_text(args.configs[i])))},
         {"profile", agents::rules_of(s.profile).name},
         {"seed", s.seed}});
    for (const auto& u : study::plan_units(s)) {
      auto loaded = store.load(u);
      if (!loaded.result) continue;
      ++units;
      trials += u.trials;
      seconds += loaded.result->seconds;
      last = std::max(last, loaded.result->finished_at);
    }
  }
  const nlohmann::json j{{"configs", configs},   {"engine", study::kEngineVersion},
                         {"git_commit", commit}, {"units", units},
                         {"trials", trials},     {"compute_seconds", seconds},
                         {"last_finished", last}};
  study::write_atomically(path, j.dump(1) + "\n");
}

// Ablation tables run one after another, each on all cores; a stop request is honoured between
// tables (one takes seconds).
int run_ablation_tables(const std::vector<study::ablation::AblationUnit>& tables,
                        const study::ResultStore& store, const RunArgs& args) {
  int run = 0;
  for (const auto& t : tables) {
    std::string problem;
    if (!args.force && study::ablation::load_ablation(store, t, problem)) continue;
    if (!problem.empty()) fmt::print(stderr, "vaup: recomputed {}\n", problem);
    if (g_stop.load())
      throw CommandExit(130, "interrupted before " + t.label() + "; run again to resume");
    if (!args.quiet) fmt::print(stderr, "{} ...\n", t.label());
    study::ablation::AblationOptions options;
    options.rng = t.rng;
    options.episodes = t.episodes;
    const auto table =
        study::ablation::run_ablation(t.table, t.seed, t.seeds, args.jobs, t.profile, options);
    study::ablation::save_ablation(store, t, table);
    ++run;
  }
  if (g_stop.load()) throw CommandExit(130, "interrupted; run the same command again to resume");
  return run;
}

int write_ablation_dataset(const std::vector<study::SuiteConfig>& suites,
                           const study::ResultStore& store, const std::string& data) {
  nlohmann::json tables = nlohmann::json::array();
  for (const auto& s : suites)
    for (const auto& t : study::ablation::plan_ablation_units(s)) {
      std::string problem;
      auto j = study::ablation::load_ablation(store, t, problem);
      if (!j) throw std::runtime_error(t.label() + " is missing: " + problem);
      j->erase("seconds");  // wall time varies; the dataset must not
      tables.push_back(std::move(*j));
    }
  study::write_atomically(std::filesystem::path(data) / "ablation.json",
                          nlohmann::json{{"tables", tables}}.dump(1) + "\n");
  return static_cast<int>(tables.size());
}

void add_suite_options(CLI::App* cmd, RunArgs& a) {
  cmd->add_option("--config", a.configs, "Suite config(s) (default experiments/thesis.json)");
  cmd->add_option("--results", a.results, "Unit result store (default report/data/units)");
}

}  // namespace

void add_run_commands(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "Run a suite's units (cached, parallel, resumable)");
  add_suite_options(run, *args);
  run->add_option("--only", args->only, "counts, performance or ablation")
      ->check(CLI::IsMember({"counts", "performance", "ablation"}));
  run->add_option("--section", args->section, "Only this section, e.g. 5.2");
  run->add_option("--data", args->data, "Where the collected dataset goes (default report/data)");
  run->add_option("--jobs", args->jobs, "Threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--force", args->force, "Recompute finished units");
  run->add_flag("--quiet", args->quiet, "No progress lines");
  run->callback([args] {
    const auto suites = load_suites(args->configs);
    study::UnitFilter filter;
    if (!args->only.empty())
      filter.only =
          args->only == "counts" ? study::StudyKind::Counts : study::StudyKind::Performance;
    if (!args->section.empty()) filter.section = args->section;
    std::vector<study::Unit> units;
    std::vector<study::ablation::AblationUnit> tables;
    for (const auto& s : suites) {
      if (args->only != "ablation") {
        auto u = study::plan_units(s, filter);
        units.insert(units.end(), std::make_move_iterator(u.begin()),
                     std::make_move_iterator(u.end()));
      }
      if (args->only.empty() || args->only == "ablation")
        for (auto& t : study::ablation::plan_ablation_units(s, filter.section)) tables.push_back(t);
    }
    if (units.empty() && tables.empty() && filter.section)
      throw UsageError(fmt::format("--section {}: no such section with units in the config(s)",
                                   *filter.section));
    const study::ResultStore store(args->results);
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    const auto summary =
        study::run_units(units, store, {args->jobs, args->force, args->quiet, &g_stop});
    for (const auto& p : summary.problems) fmt::print(stderr, "vaup: recomputed {}\n", p);
    if (summary.interrupted)
      throw CommandExit(
          130, fmt::format("interrupted: {} of {} units done ({} stored now); run the "
                           "same command again to resume",
                           summary.cached + summary.computed, summary.units, summary.computed));
    if (!args->quiet)
      fmt::print("{} units: {} cached, {} computed ({} trials) in {:.1f} s\n", summary.units,
                 summary.cached, summary.computed, summary.trials, summary.seconds);
    const int tables_run = run_ablation_tables(tables, store, *args);
    const bool computed_now = summary.computed > 0 || tables_run > 0;
    // The dataset covers whole suites, so it is written only when every unit is there.
    bool complete = true;
    for (const auto& s : suites) {
      for (const auto& u : study::plan_units(s)) complete &= store.load(u).result.has_value();
      for (const auto& t : study::ablation::plan_ablation_units(s)) {
        std::string problem;
        complete &= study::ablation::load_ablation(store, t, problem).has_value();
      }
    }
    if (!complete) {
      if (!args->quiet)
        fmt::print("dataset not written: the suite has units still to run (see `vaup status`)\n");
      return;
    }
    const auto d = study::write_dataset(suites, store, args->data);
    const int ablation_tables = write_ablation_dataset(suites, store, args->data);
    write_provenance(*args, suites, store, computed_now);
    if (!args->quiet)
      fmt::print("dataset: {} tally rows, {} performance curves, {} ablation tables in {}\n",
                 d.counts_rows, d.performance_rows, ablation_tables, args->data);
  });

  auto sargs = std::make_shared<RunArgs>();
  auto* status = app.add_subcommand("status", "Which units are done, missing or stale");
  add_suite_options(status, *sargs);
  status->callback([sargs] {
    const auto suites = load_suites(sargs->configs);
    const study::ResultStore store(sargs->results);
    std::vector<study::Unit> all;
    std::map<std::string, std::array<int, 3>> rows;  // done, missing, unusable
    for (const auto& s : suites) {
      for (auto& u : study::plan_units(s)) {
        auto loaded = store.load(u);
        auto& r = rows[fmt::format("{} {} {}", u.section, study::study_name(u.study),
                                   gridworld::action_set_name(u.spec.action_set))];
        if (loaded.result)
          ++r[0];
        else if (loaded.problem.empty())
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
    std::set<std::filesystem::path> known;
    for (const auto& u : all) known.insert(u.relative_path());
    for (const auto& s : suites)
      for (const auto& t : study::ablation::plan_ablation_units(s)) {
        known.insert(t.relative_path());
        std::string problem;
        const bool done = study::ablation::load_ablation(store, t, problem).has_value();
        fmt::print("{:<32} {:>6} {:>8} {:>9}\n", t.section + " ablation " + t.table, done ? 1 : 0,
                   done || !problem.empty() ? 0 : 1, problem.empty() ? 0 : 1);
        if (!problem.empty()) fmt::print("unusable: {}\n", problem);
      }
    const auto strays = store.strays(known);
    if (!strays.empty())
      fmt::print(
          "{} stale file(s) in {} from other configs or engine versions (not used), e.g. {}\n",
          strays.size(), store.root().string(), strays.front().string());
  });
}

}  // namespace vaup::cli
