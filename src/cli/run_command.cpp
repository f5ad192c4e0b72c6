#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "agents/random.hpp"
#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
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

void add_suite_options(CLI::App* cmd, RunArgs& a) {
  cmd->add_option("--config", a.configs, "Suite config(s) (default experiments/thesis.json)");
  cmd->add_option("--results", a.results, "Unit result store (default report/data/units)");
}

}  // namespace

void add_run_commands(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "Run a suite's units (cached, parallel, resumable)");
  add_suite_options(run, *args);
  run->add_option("--only", args->only, "counts or performance")
      ->check(CLI::IsMember({"counts", "performance"}));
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
    for (const auto& s : suites) {
      auto u = study::plan_units(s, filter);
      units.insert(units.end(), std::make_move_iterator(u.begin()),
                   std::make_move_iterator(u.end()));
    }
    if (units.empty() && filter.section)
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
    // The dataset covers whole suites, so it is written only when every unit is there.
    bool complete = true;
    for (const auto& s : suites)
      for (const auto& u : study::plan_units(s)) complete &= store.load(u).result.has_value();
    if (!complete) {
      if (!args->quiet)
        fmt::print("dataset not written: the suite has units still to run (see `vaup status`)\n");
      return;
    }
    const auto d = study::write_dataset(suites, store, args->data);
    write_provenance(*args, suites, store, summary.computed > 0);
    if (!args->quiet)
      fmt::print("dataset: {} tally rows, {} performance curves in {}\n", d.counts_rows,
                 d.performance_rows, args->data);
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
    const auto strays = store.strays(all);
    if (!strays.empty())
      fmt::print(
          "{} stale file(s) in {} from other configs or engine versions (not used), e.g. {}\n",
          strays.size(), store.root().string(), strays.front().string());
  });
}

}  // namespace vaup::cli
