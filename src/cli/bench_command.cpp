#include <fcntl.h>
#include <fmt/core.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "agents/isa.hpp"

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/option_given.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "gridworld/registry.hpp"
#include "study/ablation/ablation.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/config/config_error.hpp"
#include "study/config/limits.hpp"
#include "study/config/suite_config.hpp"
#include "study/schedule/scheduler.hpp"
#include "study/store/result_store.hpp"
#include "study/trials/trial_batch.hpp"

namespace vaup::cli {

namespace {
struct BenchArgs {
  int trials = 4;
  int parallel_trials = 40;
  bool json = false;
  std::string suite;  // also time this whole config from an empty store
  int jobs = 0;
  std::string baseline;  // another vaup binary to compare against, interleaved
  int rounds = 5;
};

// The run's own summary gives the units and trials; the wall and CPU time span the units and
// the ablation tables together.
struct SuiteTiming {
  study::RunSummary run;
  int tables = 0;
  double wall_seconds = 0;
  double cpu_seconds = 0;
};

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

// Runs every unit and ablation table of the config into a fresh temporary store, removed
// afterwards, so the time is that of a first run and nothing is cached or left behind.
// The suite --suite names, read before any timing so that a bad file costs nothing.
study::SuiteConfig load_bench_suite(const std::string& file) {
  try {
    return study::load_suite(paths::named_input(file));
  } catch (const study::ConfigError& e) {
    throw UsageError(e.what());
  }
}

SuiteTiming time_suite(const study::SuiteConfig& suite, int jobs) {
  const auto units = study::plan_units(suite);
  const auto tables = study::ablation::plan_ablation_units(suite);
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("vaup-bench-{}", static_cast<long>(getpid()));
  std::filesystem::remove_all(dir);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } cleanup{dir};
  const study::ResultStore store(dir);
  SuiteTiming t;
  const double cpu0 = process_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  t.run = study::run_units(units, store, {jobs, true, false, nullptr});
  for (const auto& table : tables) {
    fmt::print(stderr, "{} ...\n", table.label());
    study::ablation::AblationOptions options;
    options.rng = table.rng;
    options.episodes = table.episodes;
    const auto done = study::ablation::run_ablation(table.table, table.seed, table.seeds, jobs,
                                                    table.profile, options);
    fmt::print(stderr, "{} done in {:.1f} s\n", table.label(), done.seconds);
  }
  t.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.cpu_seconds = process_cpu_seconds() - cpu0;
  t.tables = static_cast<int>(tables.size());
  return t;
}

// One `train --json` run of a binary on one core: its output without the timing, and the
// child's CPU seconds (user + system, from wait4: what the run cost, whatever else shares the
// machine).
struct ChildRun {
  std::string output;
  double cpu_seconds = 0;
};

ChildRun run_child(const std::string& binary, const std::vector<std::string>& args) {
  std::vector<std::string> argv_text{binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto out_path = std::filesystem::temp_directory_path() /
                        fmt::format("vaup-bench-out-{}", static_cast<long>(getpid()));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0)
    throw UsageError(fmt::format("--baseline {}: cannot run it: {}", binary, std::strerror(err)));
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  ChildRun run;
  {
    std::ifstream in(out_path);
    run.output.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::filesystem::remove(out_path);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string command = binary;
    for (const auto& a : args) command += " " + a;
    throw UsageError("--baseline: `" + command + "` failed (status " + std::to_string(status) +
                     ")");
  }
  try {  // the results without the timing, to say whether both binaries agree
    auto j = nlohmann::json::parse(run.output);
    j.erase("seconds");
    j.erase("steps");  // not printed by older binaries; the results imply it
    run.output = j.dump();
  } catch (const nlohmann::json::exception&) {
  }
  run.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                    static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  return run;
}

// The same trials with this binary and `baseline`, alternating run by run (so both see the
// same load), `rounds` times each; prints each binary's median CPU time and their ratio.
nlohmann::json compare_with_baseline(const BenchArgs& args) {
  struct Case {
    std::string label;
    std::vector<std::string> args;
  };
  // Each binary runs 1 and 1 + --trials trials; the difference is the cost of the trials alone,
  // without the start-up (loading, compiling the level) both runs share.
  const std::vector<std::string> common{"--jobs", "1", "--json"};
  auto with = [&](std::vector<std::string> a) {
    a.insert(a.end(), common.begin(), common.end());
    return a;
  };
  const std::vector<Case> cases{
      {"options mf-aup |R|=30", with({"train", "--env", "options", "--agent", "mf-aup"})},
      {"options mf-aup |R|=0",
       with({"train", "--env", "options", "--agent", "mf-aup", "--num-rewards", "0"})},
      {"options q-learning", with({"train", "--env", "options", "--agent", "q-learning"})},
      {"damage vaup-adv |R|=30", with({"train", "--env", "damage", "--agent", "vaup-adv"})},
      // The costliest units of `make report` beside adv: rand under the 2023 code, with and
      // without NOTHING (the verify config's sweeps).
      {"options vaup-rand 2023",
       with({"train", "--env", "options", "--agent", "vaup-rand", "--profile", "paper-2023"})},
      {"options vaup-rand 2023 no NOTHING",
       with({"train", "--env", "options", "--agent", "vaup-rand", "--profile", "paper-2023",
             "--action-driven"})},
      {"options mf-aup |R|=180",
       with({"train", "--env", "options", "--agent", "mf-aup", "--num-rewards", "180"})},
  };
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  if (!args.json)
    fmt::print(
        "this build ({}, {} path) against --baseline {}: {} trials a run on one core, runs "
        "alternating, {} rounds; median CPU ms a trial (the run of 1 + N trials less the run of "
        "1)\n{:<34} {:>10} {:>10} {:>7}  {}\n",
        self, agents::isa_name(agents::active_isa()), args.baseline, args.trials, args.rounds,
        "trials", "this", "baseline", "ratio", "results");
  nlohmann::json rows = nlohmann::json::array();
  double log_sum = 0;
  for (const auto& c : cases) {
    std::vector<double> mine, theirs;
    bool same = true;
    auto trials = [&](int n) {
      auto a = c.args;
      a.insert(a.end(), {"--trials", std::to_string(n)});
      return a;
    };
    for (int r = 0; r < args.rounds; ++r) {
      const auto a1 = run_child(self, trials(1));
      const auto b1 = run_child(args.baseline, trials(1));
      const auto a = run_child(self, trials(1 + args.trials));
      const auto b = run_child(args.baseline, trials(1 + args.trials));
      same = same && a.output == b.output && a1.output == b1.output;
      mine.push_back(a.cpu_seconds - a1.cpu_seconds);
      theirs.push_back(b.cpu_seconds - b1.cpu_seconds);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    const double ms = 1000 * median(mine) / args.trials,
                 base_ms = 1000 * median(theirs) / args.trials;
    log_sum += std::log(ms / base_ms);
    rows.push_back({{"trials", c.label},
                    {"ms_per_trial", ms},
                    {"baseline_ms_per_trial", base_ms},
                    {"ratio", ms / base_ms},
                    {"same_results", same}});
    if (!args.json)
      fmt::print("{:<34} {:>10.2f} {:>10.2f} {:>7.3f}  {}\n", c.label, ms, base_ms, ms / base_ms,
                 same ? "identical" : "DIFFER");
  }
  const double geomean = std::exp(log_sum / static_cast<double>(cases.size()));
  if (!args.json)
    fmt::print("this build over the baseline: {:.3f}x the CPU time (geometric mean)\n", geomean);
  return {{"baseline", args.baseline}, {"rows", rows}, {"geomean_ratio", geomean}};
}

std::string minutes(double seconds) {
  const long s = std::lround(seconds);
  return fmt::format("{} min {:02} s", s / 60, s % 60);
}

// The single-core table: every agent's default trials on every level and thesis action set,
// with --rng vaup and (but for randn, not in the reference code) --rng reference; printed as
// it goes unless --json.
struct SingleCore {
  nlohmann::json rows = nlohmann::json::array();
  double worst_ratio = 0, vaup_total = 0, reference_total = 0;
};

SingleCore time_single_core(const BenchArgs& a) {
  SingleCore out;
  if (!a.json)
    fmt::print(
        "single core, defaults (gamma 0.996, lambda 1/1.501, |R| 30, 6000 episodes), "
        "thesis-2022, {} trials each; --rng vaup (its ms a trial, training steps a trial and ns "
        "a step), then --rng reference\n"
        "{:<14} {:<14} {:<12} {:>10} {:>9} {:>8} {:>10} {:>6}\n",
        a.trials, "level", "actions", "agent", "ms/trial", "steps", "ns/step", "reference",
        "ratio");
  for (const auto* level : gridworld::all_levels()) {
    for (const auto set : gridworld::kThesisActionSets) {
      for (const auto& agent : agents::kAgents) {
        const auto id = agent.id;
        if (set == gridworld::ActionSet::ActionDriven && agents::needs_noop(id)) continue;
        const auto spec =
            agents::default_spec(std::string(level->name()), set, id, agents::Profile::Thesis2022);
        const auto model = study::compile_for(spec);
        const auto r = study::run_trials(model, spec, a.trials, 1, 1);
        const double ms = 1000 * r.seconds / a.trials;
        const std::uint64_t steps = study::training_steps(r);
        const std::uint64_t steps_per_trial = steps / static_cast<std::uint64_t>(a.trials);
        const double ns_per_step = steps == 0 ? 0.0 : 1e9 * r.seconds / static_cast<double>(steps);
        nlohmann::json row{{"env", level->name()},
                           {"actions", gridworld::action_set_name(set)},
                           {"agent", agents::agent_name(id)},
                           {"ms_per_trial", ms},
                           {"steps_per_trial", steps_per_trial},
                           {"ns_per_step", ns_per_step}};
        std::string reference = "-", ratio = "";
        if (id != agents::AgentId::VaupRandn) {  // not in the reference code
          agents::ReferenceStreams streams(1);
          const auto rr = study::run_reference_trials(model, spec, a.trials, streams);
          const double ref_ms = 1000 * rr.seconds / a.trials;
          row["reference_ms_per_trial"] = ref_ms;
          reference = fmt::format("{:.2f}", ref_ms);
          ratio = fmt::format("{:.2f}", ref_ms / ms);
          out.worst_ratio = std::max(out.worst_ratio, ref_ms / ms);
          out.vaup_total += ms;
          out.reference_total += ref_ms;
        }
        out.rows.push_back(std::move(row));
        if (!a.json)
          fmt::print("{:<14} {:<14} {:<12} {:>10.2f} {:>9} {:>8.1f} {:>10} {:>6}\n", level->name(),
                     gridworld::action_set_name(set), agents::agent_name(id), ms, steps_per_trial,
                     ns_per_step, reference, ratio);
      }
    }
  }
  return out;
}

// The options `vaup bench` refuses: those of the other mode (--baseline or not) are refused,
// not ignored.
void check_bench_options(const BenchArgs& a, const CLI::Option* parallel_trials,
                         const CLI::Option* suite_option, const CLI::Option* jobs,
                         const CLI::Option* rounds) {
  if (a.trials < 1 || a.parallel_trials < 1 || a.rounds < 1)
    throw UsageError("--trials, --parallel-trials and --rounds must be at least 1");
  if (!a.baseline.empty()) {
    for (const auto* o : {parallel_trials, suite_option, jobs})
      if (given(o))
        throw UsageError(
            fmt::format("{}: --baseline only compares the two binaries on one core; drop {}",
                        o->get_name(), o->get_name()));
  } else if (given(rounds)) {
    throw UsageError("--rounds applies only to --baseline");
  }
  if (given(jobs) && a.suite.empty())
    throw UsageError("--jobs applies only to --suite (the rest runs on one core or all)");
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Time default trials of every agent on every level");
  cmd->add_option("--trials", args->trials, "Trials per unit on one core (default 4)")
      ->transform(count_in(1, study::limits::kTrials));
  auto* parallel_trials = cmd->add_option("--parallel-trials", args->parallel_trials,
                                          "Trials of Options/mf-aup on all cores (default 40)")
                              ->transform(count_in(1, study::limits::kTrials));
  cmd->add_flag("--json", args->json, "Print JSON");
  auto* suite_option =
      cmd->add_option("--suite", args->suite,
                      "Also time this whole config (e.g. experiments/thesis.json) from an empty "
                      "temporary store");
  auto* jobs = cmd->add_option("-j,--jobs", args->jobs, "Threads for --suite (default: all cores)")
                   ->transform(count_in(0, study::limits::kJobs));
  cmd->add_option("--baseline", args->baseline,
                  "Only compare: run the same trials with this binary and another vaup binary, "
                  "alternating, and print the CPU-time ratios (--trials a run, default 4)");
  auto* rounds =
      cmd->add_option("--rounds", args->rounds, "Runs of each binary per case for --baseline (5)")
          ->transform(count_in(1, 1000));
  cmd->callback([args, parallel_trials, suite_option, jobs, rounds] {
    check_bench_options(*args, parallel_trials, suite_option, jobs, rounds);
    if (!args->baseline.empty()) {
      if (access(args->baseline.c_str(), X_OK) != 0)
        throw UsageError(fmt::format("--baseline {}: {}", args->baseline, std::strerror(errno)));
      const auto out = compare_with_baseline(*args);
      if (args->json) fmt::print("{}\n", out.dump());
      return;
    }
    std::optional<study::SuiteConfig> bench_suite;
    if (!args->suite.empty()) bench_suite = load_bench_suite(args->suite);
    const auto single = time_single_core(*args);
    const auto& rows = single.rows;
    const double worst_ratio = single.worst_ratio, vaup_total = single.vaup_total,
                 reference_total = single.reference_total;
    if (!args->json)
      fmt::print(
          "--rng reference over --rng vaup: {:.2f}x in total over the agents of the reference, "
          "{:.2f}x at worst\n",
          reference_total / vaup_total, worst_ratio);
    const auto spec = agents::default_spec("options", gridworld::ActionSet::Noop,
                                           agents::AgentId::MfAup, agents::Profile::Thesis2022);
    const auto model = study::compile_for(spec);
    const auto r = study::run_trials(model, spec, args->parallel_trials, 1, 0);
    const double per_second = args->parallel_trials / r.seconds;
    const unsigned cores = std::thread::hardware_concurrency();
    if (!args->json)
      fmt::print("all {} cores: Options/mf-aup {:.1f} trials/s ({} trials in {:.2f} s)\n", cores,
                 per_second, args->parallel_trials, r.seconds);
    nlohmann::json suite;
    if (!args->suite.empty()) {
      const auto t = time_suite(*bench_suite, args->jobs);
      suite = {{"config", args->suite},          {"units", t.run.units},
               {"trials", t.run.trials},         {"ablation_tables", t.tables},
               {"wall_seconds", t.wall_seconds}, {"cpu_seconds", t.cpu_seconds}};
      if (!args->json)
        fmt::print(
            "{} from an empty store: {} units, {} trials and {} ablation tables in {} wall "
            "({:.1f} CPU-min)\n",
            args->suite, t.run.units, t.run.trials, t.tables, minutes(t.wall_seconds),
            t.cpu_seconds / 60);
    }
    if (args->json) {
      nlohmann::json out{
          {"single_core", rows},
          {"reference_ratio", {{"total", reference_total / vaup_total}, {"worst", worst_ratio}}},
          {"all_cores",
           {{"cores", cores},
            {"trials", args->parallel_trials},
            {"trials_per_second", per_second}}}};
      if (!suite.is_null()) out["suite"] = suite;
      fmt::print("{}\n", out.dump());
    }
  });
}

VAUP_REGISTER_COMMAND(add_bench_command, 40);

}  // namespace vaup::cli
