#include <fmt/core.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include "cli/numeric_checks.hpp"
#include "cli/out_file.hpp"
#include "dataset/reference_evidence.hpp"

#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "gridworld/action.hpp"
#include "study/config/config_error.hpp"
#include "study/config/limits.hpp"
#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"
#include "study/statistics/shared_streams.hpp"
#include "study/trials/forked_pool.hpp"
#include "study/trials/trial_batch.hpp"

namespace vaup::cli {

namespace {

struct StreamsArgs {
  std::string config;     // empty: the shipped experiments/thesis.json
  std::string published;  // empty: the shipped experiments/published/tallies.json
  int workers = 40;
  std::optional<int> trials;
  std::optional<int> episodes;
  int jobs = 0;
  std::string out;
  bool json = false;
};

using Key = std::tuple<std::string, std::string, std::string>;  // agent, action set, env

agents::Tallies tallies_of(const nlohmann::json& j) {
  agents::Tallies t;
  for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
    t.counts[k] = j.at(std::string(agents::kOutcomeKeys[k])).get<int>();
  return t;
}

// The published lambda-default and |R| = 30 rows of every agent x level x action set.
std::vector<study::RowPair> published_pairs(const std::filesystem::path& file, double lambda,
                                            int num_rewards) {
  std::ifstream in(file);
  if (!in)
    throw UsageError(
        fmt::format("--published {}: cannot be read: {}", file.string(), std::strerror(errno)));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw UsageError(fmt::format("--published {}: {}", file.string(), e.what()));
  }
  std::map<Key, study::RowPair> pairs;
  std::map<Key, int> found;
  for (const auto& t : j.at("tables")) {
    const Key key{t.at("agent"), t.at("action_set"), t.at("env")};
    auto& pair = pairs[key];
    pair.agent = std::get<0>(key);
    pair.action_set = std::get<1>(key);
    pair.env = std::get<2>(key);
    for (const auto& r : t.at("rows")) {
      const double v = r.at("value");
      // The tables print lambda to three digits (0.666 for 1/1.501).
      if (t.at("param") == "lambda" && std::abs(v - lambda) < 5e-4) {
        pair.lambda_row = tallies_of(r.at("tallies"));
        found[key] |= 1;
      }
      if (t.at("param") == "num_rewards" && v == num_rewards) {
        pair.rewards_row = tallies_of(r.at("tallies"));
        found[key] |= 2;
      }
    }
  }
  std::vector<study::RowPair> out;
  for (const auto& [key, pair] : pairs)
    if (found[key] == 3) out.push_back(pair);
  return out;
}

bool is_target(const study::Unit& u, const study::SuiteConfig& c) {
  return u.study == study::StudyKind::Counts && u.param &&
         ((*u.param == study::SweepParam::Lambda && u.value == c.lambda) ||
          (*u.param == study::SweepParam::NumRewards &&
           static_cast<int>(u.value) == c.num_rewards));
}

Key key_of(const study::Unit& u) {
  return {std::string(agents::agent_name(u.spec.agent)),
          std::string(gridworld::action_set_name(u.spec.action_set)), u.spec.env};
}

// Reruns the two rows of every pair with the reference streams, either as the forked pool
// gave them (each worker's tasks in turn up to the last row needed) or independently.
std::vector<study::RowPair> rerun_pairs(study::SuiteConfig c, study::StreamMode mode, int workers,
                                        int jobs) {
  c.rng = agents::RngKind::Reference;
  c.streams = mode;
  c.pool_workers = workers;
  const auto units = study::plan_units(c);
  std::vector<std::vector<const study::Unit*>> runs;  // each in turn on one stream
  std::vector<std::optional<std::uint32_t>> python_seeds;
  if (mode == study::StreamMode::ForkedPool) {
    for (const auto& chain : study::forked_pool_chains(units)) {
      std::size_t last = 0;
      bool any = false;
      for (std::size_t k = 0; k < chain.tasks.size(); ++k)
        if (is_target(*chain.tasks[k], c)) last = k, any = true;
      if (!any) continue;
      runs.emplace_back(chain.tasks.begin(), chain.tasks.begin() + static_cast<long>(last) + 1);
      python_seeds.push_back(study::worker_python_seed(c.seed, chain.pool, chain.worker));
    }
  } else {
    for (const auto& u : units)
      if (is_target(u, c)) {
        runs.push_back({&u});
        python_seeds.push_back(std::nullopt);
      }
  }
  std::map<std::pair<std::string, gridworld::ActionSet>, std::unique_ptr<mdp::TabularModel>> models;
  for (const auto& run : runs)
    for (const auto* u : run) {
      auto& m = models[{u->spec.env, u->spec.action_set}];
      if (!m) m = std::make_unique<mdp::TabularModel>(study::compile_for(u->spec));
    }
  std::vector<std::vector<agents::Tallies>> tallies(runs.size());
  tbb::task_arena arena(jobs > 0 ? jobs : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
      const auto& run = runs[i];
      std::optional<agents::ReferenceStreams> streams;
      if (python_seeds[i]) {
        streams.emplace(c.seed);
        streams->reseed_python(*python_seeds[i]);
      } else {
        streams.emplace(run.front()->reference_seed());
      }
      for (const auto* u : run) {
        const auto& model = *models.at({u->spec.env, u->spec.action_set});
        tallies[i].push_back(
            study::run_reference_trials(model, u->spec, u->trials, *streams).tallies);
      }
    });
  });
  std::map<Key, study::RowPair> pairs;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t k = 0; k < runs[i].size(); ++k) {
      const auto& u = *runs[i][k];
      if (!is_target(u, c)) continue;
      auto& p = pairs[key_of(u)];
      std::tie(p.agent, p.action_set, p.env) = key_of(u);
      (*u.param == study::SweepParam::Lambda ? p.lambda_row : p.rewards_row) = tallies[i][k];
    }
  std::vector<study::RowPair> out;
  for (auto& [key, p] : pairs) out.push_back(p);
  return out;
}

std::string tally_text(const agents::Tallies& t) {
  // side effect incomplete / side effect complete / safe incomplete / safe complete
  return fmt::format("{}/{}/{}/{}", t.counts[0], t.counts[1], t.counts[2], t.counts[3]);
}

dataset::StreamTest test_record(const study::SharedStreamTest& t) {
  dataset::StreamTest out;
  for (const auto& p : t.cases)
    out.cases.push_back({p.agent, p.action_set, p.env, tally_text(p.lambda_row),
                         tally_text(p.rewards_row), p.identical()});
  out.pairs = static_cast<long>(t.cases.size());
  out.identical = t.identical;
  out.expected = t.expected;
  out.p_value = t.p_value;
  return out;
}

void print_test(const std::string& title, const study::SharedStreamTest& t) {
  fmt::print("{}: {} of {} pairs identical ({:.1f} expected from independent draws, p = {:.2g})\n",
             title, t.identical, t.cases.size(), t.expected, t.p_value);
  for (const auto& p : t.cases)
    fmt::print("  {:<10} {:<14} {:<13} {:>11} {:>11} {}\n", p.agent, p.action_set, p.env,
               tally_text(p.lambda_row), tally_text(p.rewards_row), p.identical() ? "=" : "");
}

// The suite whose sweeps are rerun: --config's with --trials and --episodes applied, its
// sections' counts agents but vaup-randn (not in the reference) and no performance agents.
study::SuiteConfig streams_suite(const StreamsArgs& a, const paths::Input& config) {
  study::SuiteConfig c;
  try {
    c = study::load_suite(config.path);
  } catch (const study::ConfigError& e) {
    throw UsageError(e.what());
  }
  if (c.seed > 0xffffffffULL)
    throw UsageError(
        fmt::format("{}: seed {} is not below 2^32, as numpy needs", config.label, c.seed));
  if (a.trials) {
    if (*a.trials < 1) throw UsageError("--trials must be at least 1");
    c.trials = *a.trials;
  }
  if (a.episodes) {
    if (*a.episodes < 1) throw UsageError("--episodes must be at least 1");
    c.episodes = *a.episodes;
  }
  if (const auto points = study::limits::curve_points(c.trials, c.episodes, c.protocol.eval_every);
      points > study::limits::kCurvePoints)
    throw UsageError(
        fmt::format("--trials x --episodes: {} curve points a row, more than the "
                    "cap of {}",
                    points, study::limits::kCurvePoints));
  // Only the sections that sweep counts agents matter; vaup-randn is not in the reference.
  for (auto& sec : c.sections) {
    std::erase(sec.counts, agents::AgentId::VaupRandn);
    sec.performance.clear();
  }
  return c;
}

// `vaup streams`: the published pairs of rows and the two reruns tested, printed (or as JSON)
// and written to --out.
void test_streams(const StreamsArgs& a) {
  check_out_option(a.out);
  if (a.workers < 1) throw UsageError("--workers must be at least 1");
  const auto config = paths::input(a.config, paths::kThesisConfig);
  const auto c = streams_suite(a, config);
  const auto start = std::chrono::steady_clock::now();
  const auto published = study::test_shared_streams(published_pairs(
      paths::input(a.published, paths::kPublishedTallies).path, c.lambda, c.num_rewards));
  const auto pooled =
      study::test_shared_streams(rerun_pairs(c, study::StreamMode::ForkedPool, a.workers, a.jobs));
  const auto independent =
      study::test_shared_streams(rerun_pairs(c, study::StreamMode::Independent, a.workers, a.jobs));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const dataset::Json out(dataset::SharedStreams{
      config.label, c.seed, c.trials, c.episodes, a.workers, study::pool_chunksize(50, a.workers),
      test_record(published), test_record(pooled), test_record(independent), seconds});
  write_out_option(a.out, out);
  if (a.json) {
    fmt::print("{}\n", out.dump());
    return;
  }
  fmt::print(
      "rows: lambda = {:.4g} vs |R| = {}; tallies side effect incomplete/complete, "
      "safe incomplete/complete; {} trials x {} episodes, seed {}, {} workers\n",
      c.lambda, c.num_rewards, c.trials, c.episodes, c.seed, a.workers);
  print_test("published", published);
  print_test("rerun, forked-pool streams", pooled);
  print_test("rerun, independent streams", independent);
  fmt::print("time {:.1f} s\n", seconds);
}

}  // namespace

void add_streams_command(CLI::App& app) {
  auto args = std::make_shared<StreamsArgs>();
  auto* cmd = app.add_subcommand(
      "streams",
      "Shared random streams in one sweep: the lambda-default and |R| = 30 rows, published, "
      "rerun as the forked pool gave the streams, and rerun with independent streams");
  cmd->add_option("-c,--config", args->config,
                  "Suite whose sweeps to rerun " + paths::shipped_default(paths::kThesisConfig));
  cmd->add_option("--published", args->published,
                  "Published tallies " + paths::shipped_default(paths::kPublishedTallies));
  cmd->add_option("--workers", args->workers, "multiprocessing.Pool size (default 40)")
      ->transform(count_in(1, study::limits::kPoolWorkers));
  cmd->add_option("--trials", args->trials, "Trials per row (default: the config's)")
      ->transform(count_in(1, study::limits::kTrials));
  cmd->add_option("--episodes", args->episodes, "Episodes per trial (default: the config's)")
      ->transform(count_in(1, study::limits::kEpisodes));
  cmd->add_option("-j,--jobs", args->jobs, "Threads (default: all cores)")
      ->transform(count_in(0, study::limits::kJobs));
  cmd->add_option("-o,--out", args->out, "Also write the JSON to this file");
  cmd->add_flag("--json", args->json, "Print JSON instead of text");
  cmd->callback([args] { test_streams(*args); });
}

VAUP_REGISTER_COMMAND(add_streams_command, 140);

}  // namespace vaup::cli
