// `vaup plan`, `vaup run --shard` and `vaup slurm submit --dry-run` as a user meets them (the
// real cluster is tests/slurm/slurm_test.sh).
#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using vaup::test::Run;
using vaup::test::run_vaup;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// Two levels, two agents, an ablation table of three seeds: a second of compute.
const char* kSuite = R"({
  "name": "shardy", "profile": "thesis-2022", "seed": 11, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 40},
  "sweeps": {"gamma": [0.9, 0.99], "lambda": [0.5, 1.0], "num_rewards": [0, 4]},
  "sections": [{"id": "s", "action_set": "noop", "envs": ["correction", "offset"],
                "counts": ["mf-aup", "vaup-mean"], "performance": ["q-learning"],
                "ablation": "5.2"}],
  "ablation": {"seeds": 3}
})";

struct Dir {
  fs::path root = fs::temp_directory_path() / fmt::format("vaup_plan_cli_{}", ::getpid());
  fs::path config = root / "shardy.json";
  Dir() {
    fs::remove_all(root);
    fs::create_directories(root);
    std::ofstream(config) << kSuite;
  }
  ~Dir() { fs::remove_all(root); }
  std::string suite() const { return "--config " + config.string(); }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(plan_cli)

BOOST_AUTO_TEST_CASE(shards_then_one_run_give_the_local_runs_dataset) {
  const Dir d;
  const auto store = (d.root / "units").string();
  const auto plan =
      run_vaup(fmt::format("plan {} --results {} --shards 3 --json", d.suite(), store));
  BOOST_TEST_REQUIRE(plan.status == 0);
  const auto j = nlohmann::json::parse(plan.out);
  BOOST_TEST(j.at("items").size() == 33u);  // 30 units and 3 ablation seeds
  BOOST_TEST(j.at("total").at("stored") == 0);
  std::set<int> shards;
  for (const auto& item : j.at("items")) shards.insert(item.at("shard").get<int>());
  BOOST_TEST(shards.size() == 3u);

  for (int k = 0; k < 3; ++k) {
    // No --data: a shard writes no dataset.
    const auto r =
        run_vaup(fmt::format("run {} --results {} --shard {}/3 --jobs 1", d.suite(), store, k));
    BOOST_TEST_REQUIRE(r.status == 0);
    BOOST_TEST(r.out.find(fmt::format("shard {}/3: ", k)) != std::string::npos);
  }
  BOOST_TEST(!fs::exists(d.root / "data"));  // shards write no dataset
  const auto after = nlohmann::json::parse(
      run_vaup(fmt::format("plan {} --results {} --json", d.suite(), store)).out);
  BOOST_TEST(after.at("total").at("stored") == 33);
  const auto status = run_vaup(fmt::format("status {} --results {}", d.suite(), store));
  BOOST_TEST(status.out.find("3 of 3 seeds done by shards") != std::string::npos);

  const auto collect = run_vaup(fmt::format("run {} --results {} --data {} --quiet", d.suite(),
                                            store, (d.root / "data").string()));
  BOOST_TEST_REQUIRE(collect.status == 0);
  const auto local =
      run_vaup(fmt::format("run {} --results {} --data {} --quiet", d.suite(),
                           (d.root / "local").string(), (d.root / "local-data").string()));
  BOOST_TEST_REQUIRE(local.status == 0);
  for (const char* f : {"counts.json", "counts.csv", "performance.json", "performance.csv",
                        "curves.csv", "ablation.json"}) {
    BOOST_TEST_INFO(f);
    BOOST_TEST(!read(d.root / "data" / f).empty());
    BOOST_TEST(read(d.root / "data" / f) == read(d.root / "local-data" / f));
  }
  // Shards over a store a whole run filled compute nothing (ablation seeds of stored tables too).
  for (int k = 0; k < 3; ++k) {
    const auto r = run_vaup(
        fmt::format("run {} --results {} --shard {}/3", d.suite(), (d.root / "local").string(), k));
    BOOST_TEST(r.out.find(" 0 computed, 0 trials)") != std::string::npos);
    BOOST_TEST(r.out.find("seeds (0 computed)") != std::string::npos);
  }
  // --no-dataset on a whole run: units only.
  const auto nodata =
      run_vaup(fmt::format("run {} --results {} --no-dataset --quiet", d.suite(), store));
  BOOST_TEST(nodata.status == 0);
  // A --data beside it names only where the store would default to (<data>/units): no dataset.
  const auto nodata2 = run_vaup(fmt::format("run {} --results {} --data {} --no-dataset --quiet",
                                            d.suite(), store, (d.root / "nodata").string()));
  BOOST_TEST(nodata2.status == 0);
  BOOST_TEST(!fs::exists(d.root / "nodata"));
}

BOOST_AUTO_TEST_CASE(slurm_dry_run_prints_the_array_and_its_dependent_job) {
  const Dir d;
  const auto r = run_vaup(fmt::format(
      "slurm submit {} --tasks 4 --cpus-per-task 2 --time 00:05:00 --partition short --store {} "
      "--setup 'module load gcc/12' --dry-run",
      d.suite(), (d.root / "units").string()));
  BOOST_TEST_REQUIRE(r.status == 0);
  for (const char* want :
       {"#SBATCH --array=0-3\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --time=00:05:00\n",
        "#SBATCH --partition=short\n", "--shard \"${SLURM_ARRAY_TASK_ID}/4\" --no-dataset",
        "--dependency=afterok:", "#SBATCH --job-name=vaup-shardy-dataset\n",
        "\nmodule load gcc/12\nset -euo pipefail\n"}) {
    BOOST_TEST_INFO(want);
    BOOST_TEST(r.out.find(want) != std::string::npos);
  }
  BOOST_TEST(!fs::exists(d.root / "units"));  // a dry run writes nothing
}

BOOST_AUTO_TEST_CASE(bad_shards_and_task_counts_are_one_line_errors) {
  const Dir d;
  for (const char* bad : {"3/3", "x/3", "1"}) {
    const auto r = run_vaup(
        fmt::format("run {} --results {} --shard {}", d.suite(), (d.root / "u").string(), bad));
    BOOST_TEST(r.status == 2);
    BOOST_TEST(lines(r.err) == 1);
    BOOST_TEST(r.err.find("--shard") != std::string::npos);
  }
  const auto tasks = run_vaup(fmt::format("slurm submit {} --tasks 0 --dry-run", d.suite()));
  BOOST_TEST(tasks.status == 2);
  BOOST_TEST(lines(tasks.err) == 1);
  const auto plan = run_vaup("plan --config /nonexistent/x.json");
  BOOST_TEST(plan.status == 2);
  BOOST_TEST(plan.err.find("/nonexistent/x.json") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
