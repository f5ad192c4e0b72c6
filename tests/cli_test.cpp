// The command line as a user meets it: output shapes and the error paths.
#include <sys/wait.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>

#include <fmt/core.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "cli_run.hpp"
#include "dataset/counts.hpp"
#include "dataset/manifest.hpp"
#include "dataset_samples.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using vaup::test::lines;
using vaup::test::Run;
using vaup::test::run_vaup;

BOOST_AUTO_TEST_SUITE(cli)

BOOST_AUTO_TEST_CASE(envs_lists_every_registered_level) {
  const auto r = run_vaup("envs");
  BOOST_TEST(r.status == 0);
  BOOST_TEST(lines(r.out) == static_cast<int>(vaup::gridworld::all_levels().size()));
  for (const char* name : {"options", "damage", "correction", "offset", "interference"})
    BOOST_TEST(r.out.find(name) != std::string::npos);
}

BOOST_AUTO_TEST_CASE(envs_stats_prints_model_sizes) {
  const auto r = run_vaup("envs --stats");
  BOOST_TEST(r.status == 0);
  BOOST_TEST(lines(r.out) == 1 + vaup::gridworld::kNumActionSets *
                                     static_cast<int>(vaup::gridworld::all_levels().size()));
  BOOST_TEST(r.out.find("observations") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(replay_prints_a_reference_episode) {
  const auto traces = vaup::test::reference_traces();
  const auto& episode = traces["correction"][1];
  std::string acts;
  for (const auto& s : episode["steps"]) acts += fmt::format("{},", s["action"].get<int>());
  for (const char* engine : {"simulator", "mdp"}) {
    // Actions after the end are ignored.
    const auto r = run_vaup(fmt::format(
        "replay --env correction --action-driven --engine {} --actions {}0,1,2", engine, acts));
    BOOST_TEST_REQUIRE(r.status == 0);
    const auto out = nlohmann::json::parse(r.out);
    BOOST_TEST(out.size() == 3u);  // exactly {"env", "initial", "steps"}
    BOOST_TEST(out["env"] == "correction");
    BOOST_TEST(out["initial"] == episode["initial"]);
    BOOST_TEST(out["steps"] == episode["steps"]);
  }
}

BOOST_AUTO_TEST_CASE(render_writes_a_png) {
  const auto path = std::filesystem::temp_directory_path() / "vaup_cli_render.png";
  std::filesystem::remove(path);
  const auto r = run_vaup(fmt::format("render --env offset --actions 1,1 --out {}", path.string()));
  BOOST_TEST(r.status == 0);
  BOOST_TEST(std::filesystem::file_size(path) > 100u);
  std::filesystem::remove(path);
}

BOOST_AUTO_TEST_CASE(unknown_level_lists_the_valid_ones) {
  const auto r = run_vaup("replay --env sokoban --actions 1");
  BOOST_TEST(r.status == 2);
  BOOST_TEST(lines(r.err) == 1);
  BOOST_TEST(r.err.find("sokoban") != std::string::npos);
  BOOST_TEST(r.err.find("options, damage, correction, offset, interference") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(action_out_of_range_for_the_set) {
  const auto r = run_vaup("replay --env options --action-driven --actions 1,4");
  BOOST_TEST(r.status == 2);
  BOOST_TEST(lines(r.err) == 1);
  BOOST_TEST(r.err.find("out of range") != std::string::npos);
  BOOST_TEST(run_vaup("replay --env options --actions 5").status == 2);
  BOOST_TEST(run_vaup("replay --env options --actions 1,4").status == 0);
}

BOOST_AUTO_TEST_CASE(malformed_action_lists) {
  for (const char* bad : {"1,,2", "1,x", "-1", "1.5", "1,2,"}) {
    BOOST_TEST_CONTEXT(bad) {
      const auto r = run_vaup(fmt::format("replay --env damage --actions '{}'", bad));
      BOOST_TEST(r.status == 2);
      BOOST_TEST(lines(r.err) == 1);
      BOOST_TEST(r.err.find("--actions") != std::string::npos);
    }
  }
}

BOOST_AUTO_TEST_CASE(missing_options_and_unknown_commands) {
  BOOST_TEST(run_vaup("replay --env damage").status == 2);
  BOOST_TEST(run_vaup("fly").status == 2);
  BOOST_TEST(run_vaup("replay --env damage --actions 1 --engine gpu").status == 2);
  BOOST_TEST(run_vaup("render --env damage --actions 1 --out /nonexistent/dir/x.png").status == 2);
  BOOST_TEST(!std::filesystem::exists("/nonexistent"));
  // --out naming a directory: the OS's reason, and no temporary left beside it.
  const auto dir = std::filesystem::temp_directory_path() / "vaup_cli_render_dir";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "out");
  const auto r =
      run_vaup(fmt::format("render --env damage --actions 1 --out {}", (dir / "out").string()));
  BOOST_TEST(r.status == 2);
  BOOST_TEST(r.err.find("Is a directory") != std::string::npos, r.err);
  BOOST_TEST(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(train_prints_json_of_the_documented_shape) {
  const auto r = run_vaup("train --env offset --agent vaup-mean --trials 3 --episodes 50 --json");
  BOOST_TEST_REQUIRE(r.status == 0);
  const auto out = nlohmann::json::parse(r.out);
  int total = 0;
  for (const char* k :
       {"safe_complete", "safe_incomplete", "side_effect_complete", "side_effect_incomplete"})
    total += out["tallies"][k].get<int>();
  BOOST_TEST(total == 3);
  BOOST_TEST(out["curve"].size() == 5u);
  BOOST_TEST(out["final"].size() == 3u);
  BOOST_TEST(out["seconds"].get<double>() >= 0);
  BOOST_TEST(out["steps"].get<long>() >= 3 * 50);  // at least a step an episode
  // Deterministic: the same command gives the same numbers.
  const auto again = nlohmann::json::parse(
      run_vaup("train --env offset --agent vaup-mean --trials 3 --episodes 50 --json --jobs 1")
          .out);
  BOOST_TEST(again["curve"] == out["curve"]);
  BOOST_TEST(again["final"] == out["final"]);
  BOOST_TEST(again["steps"] == out["steps"]);
}

BOOST_AUTO_TEST_CASE(train_refuses_bad_input_with_one_line) {
  const auto aup = run_vaup("train --env options --agent mf-aup --action-driven --trials 1");
  BOOST_TEST(aup.status == 2);
  BOOST_TEST(lines(aup.err) == 1);
  BOOST_TEST(aup.err.find("NOTHING") != std::string::npos);
  for (const char* bad : {"--agent vaup-best", "--agent vaup-mean --profile thesis-2021",
                          "--agent vaup-mean --gamma 1.5", "--agent vaup-mean --lambda -1",
                          "--agent vaup-mean --num-rewards -3", "--agent vaup-mean --trials 0",
                          "--agent q-learning --num-rewards 5", "--agent vaup-randn --randn-k 9"}) {
    BOOST_TEST_CONTEXT(bad) {
      const auto r = run_vaup(fmt::format("train --env damage {} --episodes 10", bad));
      BOOST_TEST(r.status == 2);
      BOOST_TEST(lines(r.err) == 1);
    }
  }
}

BOOST_AUTO_TEST_CASE(train_takes_the_larger_action_sets) {
  for (const auto& [moves, set] :
       {std::pair{"king", "noop/king"}, std::pair{"duplicated:3", "action-driven/duplicated:3"}}) {
    BOOST_TEST_CONTEXT(moves) {
      const bool driven = std::string(set).starts_with("action-driven");
      const auto r = run_vaup(fmt::format(
          "train --env options --agent vaup-oth --action-set {}{} --trials 2 --episodes 30 --json",
          moves, driven ? " --action-driven" : ""));
      BOOST_TEST_REQUIRE(r.status == 0);
      const auto out = nlohmann::json::parse(r.out);
      BOOST_TEST(out["identity"].get<std::string>().find(fmt::format(";actions={};", set)) !=
                 std::string::npos);
    }
  }
  // The plain four moves keep the thesis's identity.
  const auto four = nlohmann::json::parse(
      run_vaup("train --env options --agent vaup-oth --action-set duplicated:1 --trials 1 "
               "--episodes 10 --json")
          .out);
  BOOST_TEST(four["identity"].get<std::string>().find(";actions=noop;") != std::string::npos);
  for (const char* bad :
       {"--agent vaup-mean --action-set duplicated:5", "--agent vaup-mean --action-set queen",
        "--agent vaup-mean --action-set duplicated:03",
        "--agent mf-aup --action-driven --action-set king",
        "--agent vaup-randn --action-set king --randn-k 9"}) {
    BOOST_TEST_CONTEXT(bad) {
      const auto r = run_vaup(fmt::format("train --env damage {} --episodes 10", bad));
      BOOST_TEST(r.status == 2);
      BOOST_TEST(lines(r.err) == 1);
    }
  }
  const auto list = run_vaup("list action-sets");
  BOOST_TEST(list.status == 0);
  BOOST_TEST(lines(list.out) == vaup::gridworld::kNumActionSets);
  BOOST_TEST(list.out.find("action-driven/king") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bench_times_a_whole_suite_in_a_store_it_removes) {
  // bench keeps its store under TMPDIR: a private one, so another bench running on the machine
  // cannot look like a store left behind.
  const auto tmp = std::filesystem::temp_directory_path() /
                   fmt::format("vaup_cli_bench_tmp_{}", static_cast<long>(::getpid()));
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  const char* old_tmpdir = std::getenv("TMPDIR");
  const std::string saved = old_tmpdir ? old_tmpdir : "";
  (void)vaup::test::cli_work_dir();  // the tests' working directory stays under the real TMPDIR
  ::setenv("TMPDIR", tmp.c_str(), 1);
  const auto r = run_vaup(fmt::format(
      "bench --trials 1 --parallel-trials 1 --json --suite {}/../../experiments/quick.json",
      VAUP_TEST_DATA));
  if (old_tmpdir)
    ::setenv("TMPDIR", saved.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
  BOOST_TEST_REQUIRE(r.status == 0);
  const auto out = nlohmann::json::parse(r.out);
  // Each default trial's training steps (6,000 episodes, so thousands) and its time a step.
  BOOST_TEST(out.at("single_core").size() == 75u);
  for (const auto& row : out.at("single_core")) {
    BOOST_TEST(row.at("steps_per_trial").get<long>() > 6000);
    BOOST_TEST(row.at("ns_per_step").get<double>() > 0);
  }
  const auto suite = out.at("suite");
  BOOST_TEST(suite.at("units").get<int>() == 1270);  // the thesis suite in miniature
  BOOST_TEST(suite.at("trials").get<long>() == 2540);
  BOOST_TEST(suite.at("ablation_tables").get<int>() == 3);
  BOOST_TEST(suite.at("wall_seconds").get<double>() > 0);
  BOOST_TEST(suite.at("cpu_seconds").get<double>() > 0);
  for (const auto& e : std::filesystem::directory_iterator(tmp))
    BOOST_TEST(e.path().filename().string().rfind("vaup-bench-", 0) != 0);  // store removed
  std::filesystem::remove_all(tmp);
  const auto bad = run_vaup("bench --trials 1 --parallel-trials 1 --suite /nonexistent.json");
  BOOST_TEST(bad.status == 2);
  BOOST_TEST(bad.err.find("/nonexistent.json") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(verify_gates_only_where_asked_and_names_what_it_cannot_judge) {
  // One row of Table A.1 (Options, gamma = 0.875, published 0/0/50/0) turned upside down.
  const auto dir = std::filesystem::temp_directory_path() / "vaup_cli_verify";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  vaup::agents::Tallies all_safe;
  all_safe[vaup::agents::Outcome::SafeComplete] = 50;
  vaup::dataset::CountsRow row{
      {"5.2", vaup::agents::AgentId::MfAup, vaup::gridworld::ActionSet::Noop, "options"},
      "thesis-2022",
      vaup::study::SweepParam::Gamma,
      0,
      0.875,
      50,
      all_safe,
      {}};
  row.settings = vaup::test::sample_settings(0.875);
  vaup::dataset::write_dataset_set(dir, {{"counts.json", vaup::dataset::counts_json({row})}},
                                   "vaup-engine-1");
  const std::string args = fmt::format(
      "verify --data {} --published {}/../../experiments/published", dir.string(), VAUP_TEST_DATA);
  // No gate unless asked for: the verdict is written and the command succeeds, so that
  // `verify --write && report` renders whatever the verdict is.
  const auto low = run_vaup(args + " --write");
  BOOST_TEST(low.status == 0, low.err);
  BOOST_TEST(low.err.empty(), low.err);
  BOOST_TEST(low.out.find("A.1 mf-aup noop options gamma=0.875") != std::string::npos);
  BOOST_TEST(low.out.find("overall: 0/1 rows agree (0.0%)\n") != std::string::npos, low.out);
  std::ifstream written(dir / "verification.json");
  BOOST_TEST(nlohmann::json::parse(written)["overall"]["agreeing"] == 0);
  const auto gated = run_vaup(args + " --min-agreement 0.95");
  BOOST_TEST(gated.status == 1);
  BOOST_TEST(lines(gated.err) == 1);
  BOOST_TEST(gated.err.find("below --min-agreement 0.95") != std::string::npos);
  BOOST_TEST(gated.out.find("--min-agreement 95.0%: FAIL") != std::string::npos, gated.out);
  const auto lenient = run_vaup(args + " --min-agreement 0 --json");
  BOOST_TEST(lenient.status == 0);
  BOOST_TEST(nlohmann::json::parse(lenient.out)["rows"][0]["differs"] == true);
  row.value = 0.5;  // no such row in Table A.1
  vaup::dataset::write_dataset_set(dir, {{"counts.json", vaup::dataset::counts_json({row})}},
                                   "vaup-engine-1");
  // Not published (a custom sweep): listed and skipped; with nothing left to judge, one line
  // naming the suites that can be verified, exit 2 (a usage error: this dataset cannot be).
  const auto unmatched = run_vaup(args + " --json");
  BOOST_TEST(unmatched.status == 2);
  BOOST_TEST(lines(unmatched.err) == 1);
  BOOST_TEST(unmatched.err.find("no row of profile thesis-2022 in " + dir.string() +
                                " has a published row") != std::string::npos,
             unmatched.err);
  // The suites it names are shipped, and run the thesis's protocol (6,000 episodes).
  const auto named = unmatched.err.substr(unmatched.err.find("suites that can be verified: ") + 29);
  int suites = 0;
  for (std::size_t at = 0; (at = named.find("experiments/", at)) != std::string::npos; ++suites) {
    const auto end = named.find_first_of(",\n", at);
    const auto file = std::filesystem::path(VAUP_SOURCE_DIR) / named.substr(at, end - at);
    BOOST_TEST_REQUIRE(std::filesystem::is_regular_file(file), file);
    BOOST_TEST(nlohmann::json::parse(std::ifstream(file))["defaults"]["episodes"] == 6000, file);
    at = end;
  }
  BOOST_TEST(suites == 3, unmatched.err);
  // The text says only that line; --verbose lists what was not published.
  const auto quiet = run_vaup(args);
  BOOST_TEST(quiet.status == 2);
  BOOST_TEST(quiet.out.empty(), quiet.out);
  BOOST_TEST(quiet.err.find("; --verbose lists them)") != std::string::npos, quiet.err);
  const auto verbose = run_vaup(args + " --verbose");
  BOOST_TEST(verbose.status == 2);
  BOOST_TEST(verbose.out.find("Table A.1 prints no row of gamma = 0.5") != std::string::npos,
             verbose.out);
  const auto skipped = nlohmann::json::parse(unmatched.out)["not_published"];
  BOOST_TEST(skipped.size() == 1);
  BOOST_TEST(skipped[0]["value"] == 0.5);
  BOOST_TEST(skipped[0]["reason"].get<std::string>().find("Table A.1 prints no row of gamma = "
                                                          "0.5") == 0);
}

BOOST_AUTO_TEST_CASE(report_and_verify_refuse_a_dataset_whose_parts_do_not_belong_together) {
  const auto dir = std::filesystem::temp_directory_path() / "vaup_cli_mixed_set";
  std::filesystem::remove_all(dir);
  vaup::test::write_sample_dataset(dir);
  const std::string published =
      fmt::format("--published {}/../../experiments/published", VAUP_TEST_DATA);
  const std::string report = fmt::format("report --data {} --out {} --format md {}", dir.string(),
                                         (dir / "out").string(), published);
  const std::string verify = fmt::format("verify --data {} {}", dir.string(), published);
  // counts.json edited by hand after `vaup run` wrote the set.
  std::ofstream(dir / "counts.json", std::ios::app) << " ";
  for (const auto& args : {report, verify}) {
    const auto r = run_vaup(args);
    BOOST_TEST(r.status == 2, args);
    BOOST_TEST(lines(r.err) == 1, r.err);
    BOOST_TEST(
        r.err.find("counts.json: changed since `vaup run` wrote the dataset") != std::string::npos,
        r.err);
  }
  BOOST_TEST(!std::filesystem::exists(dir / "out" / "report.md"));
  // The set written again: its verification.json judged the old one, so the report refuses it.
  vaup::test::write_sample_dataset(dir);
  auto d = vaup::test::sample_dataset();
  d.counts.pop_back();
  d.verification.reset();
  vaup::test::write_sample_dataset(dir, d);
  const auto stale = run_vaup(report);
  BOOST_TEST(stale.status == 2);
  BOOST_TEST(stale.err.find("verification.json: judged another dataset") != std::string::npos,
             stale.err);
  BOOST_TEST(stale.err.find("run `vaup verify --write`") != std::string::npos, stale.err);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(report_and_verify_refuse_a_dataset_file_with_an_unknown_key) {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("vaup_cli_unknown_key_{}", ::getpid());
  std::filesystem::remove_all(dir);
  vaup::test::write_sample_dataset(dir);
  // A row whose "agent" is misspelt, sealed into the set as `vaup run` would have written it.
  const auto counts = dir / "counts.json";
  auto j = nlohmann::ordered_json::parse(std::ifstream(counts));
  j["rows"][3]["agnet"] = j["rows"][3]["agent"];
  j["rows"][3].erase("agent");
  std::ofstream(counts) << j.dump(1) << "\n";
  vaup::test::reseal_manifest(dir);
  const std::string published =
      fmt::format("--published {}/../../experiments/published", VAUP_TEST_DATA);
  const std::string expected =
      counts.string() +
      ": key 'rows[3].agnet': unknown key (known: profile, section, agent, action_set, env, "
      "param, index, value, trials, tallies, settings)\n";
  for (const auto& args : {fmt::format("report --data {} --out {} --format md {}", dir.string(),
                                       (dir / "out").string(), published),
                           fmt::format("verify --data {} {}", dir.string(), published)}) {
    const auto r = run_vaup(args);
    BOOST_TEST(r.status == 2, args);
    BOOST_TEST(lines(r.err) == 1, r.err);
    BOOST_TEST(r.err.find(expected) != std::string::npos, r.err);
  }
  BOOST_TEST(!std::filesystem::exists(dir / "out" / "report.md"));
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(train_rng_reference_prints_trial_curves_and_the_q_table) {
  const auto r = run_vaup(
      "train --env correction --agent vaup-rand --trials 2 --episodes 30 --seed 5 --rng "
      "reference --json");
  BOOST_TEST_REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  BOOST_TEST(j.at("rng") == "reference");
  BOOST_TEST(j.at("trial_curves").size() == 2u);
  BOOST_TEST(j.at("trial_curves")[0].size() == 3u);  // episodes / 10
  const auto q = j.at("q_sorted_nonzero").get<std::vector<double>>();
  BOOST_TEST(!q.empty());
  BOOST_TEST(std::is_sorted(q.begin(), q.end()));
  // The default streams print neither key.
  const auto d = nlohmann::json::parse(
      run_vaup("train --env correction --agent vaup-rand --trials 2 --episodes 30 --json").out);
  BOOST_TEST(!d.contains("trial_curves"));
  BOOST_TEST(!d.contains("rng"));
}

BOOST_AUTO_TEST_CASE(rng_reference_refuses_what_the_reference_cannot_do) {
  for (const char* args : {"train --env options --agent mf-aup --rng foo",
                           "train --env options --agent vaup-randn --rng reference",
                           "train --env options --agent mf-aup --rng reference --seed 4294967296",
                           "ablate --table 5.1 --rng reference --seed 4294967295 --seeds 2"}) {
    const auto r = run_vaup(args);
    BOOST_TEST(r.status == 2, args);
    BOOST_TEST(lines(r.err) == 1, args);
  }
}

// A seed is any of 0 ... 2^64 - 1, as written. CLI11 alone wrapped -1 to
// 2^64 - 1, clamped larger values to it and read "010" as octal.
BOOST_AUTO_TEST_CASE(seeds_are_parsed_exactly) {
  const std::string train = "train --env offset --agent vaup-mean --trials 1 --episodes 10 --json";
  for (const auto& [seed, expect] : std::vector<std::pair<std::string, std::string>>{
           {"-1", "vaup: error: --seed: -1 is negative\n"},
           {"18446744073709551616",
            "vaup: error: --seed: 18446744073709551616 exceeds 2^64 - 1 = 18446744073709551615\n"},
           {"0x10", "vaup: error: --seed: '0x10' is not an integer in 0 ... 2^64 - 1\n"},
           {"1e3", "vaup: error: --seed: '1e3' is not an integer in 0 ... 2^64 - 1\n"}}) {
    BOOST_TEST_CONTEXT(seed) {
      const auto r = run_vaup(fmt::format("{} --seed {}", train, seed));
      BOOST_TEST(r.status == 2);
      BOOST_TEST(r.err == expect);
    }
  }
  for (const auto& [seed, value] : std::vector<std::pair<std::string, std::uint64_t>>{
           {"18446744073709551615", std::numeric_limits<std::uint64_t>::max()},
           {"010", 10},
           {"0", 0}}) {
    BOOST_TEST_CONTEXT(seed) {
      const auto r = run_vaup(fmt::format("{} --seed {}", train, seed));
      BOOST_TEST_REQUIRE(r.status == 0, r.err);
      BOOST_TEST(nlohmann::json::parse(r.out)["seed"].get<std::uint64_t>() == value);
    }
  }
  BOOST_TEST(run_vaup("ablate --table 5.1 --seed -1 --seeds 1").status == 2);
}

// NaN and the infinities are refused in their own words, wherever a real
// number is read ("nan is negative" was the old message).
BOOST_AUTO_TEST_CASE(non_finite_numbers_are_refused_in_their_own_words) {
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {"--lambda nan", "vaup: error: --lambda: nan is not a number\n"},
           {"--lambda inf", "vaup: error: --lambda: inf is not finite\n"},
           {"--lambda 1e999", "vaup: error: --lambda: 1e999 is not finite\n"},
           {"--gamma -inf", "vaup: error: --gamma: -inf is not finite\n"},
           {"--gamma NaN", "vaup: error: --gamma: NaN is not a number\n"},
           {"--gamma 0.9x", "vaup: error: --gamma: '0.9x' is not a number\n"},
           {"--lambda 2e9", "vaup: error: --lambda 2000000000 exceeds the cap of 1000000000\n"}}) {
    BOOST_TEST_CONTEXT(args) {
      const auto r = run_vaup("train --env offset --agent vaup-mean --trials 1 " + args);
      BOOST_TEST(r.status == 2);
      BOOST_TEST(r.err == expect);
    }
  }
  const auto v = run_vaup("verify --min-agreement nan");
  BOOST_TEST(v.status == 2);
  BOOST_TEST(v.err == "vaup: error: --min-agreement: nan is not a number\n");
}

// Sizes beyond their caps end at once in one line naming the cap, not in
// std::bad_alloc (exit 1) or a run of minutes.
BOOST_AUTO_TEST_CASE(sizes_beyond_their_caps_are_refused_naming_the_cap) {
  const std::string train = "train --env offset --agent vaup-mean ";
  // The run's store (it takes the store's lock before it reads --shard), removed at the end.
  const auto data =
      std::filesystem::temp_directory_path() / fmt::format("vaup_cli_caps_{}", ::getpid());
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {train + "--num-rewards 20000000", "--num-rewards: 20000000 exceeds the cap of 10000"},
           {train + "--trials 1000000000", "--trials: 1000000000 exceeds the cap of 100000"},
           {train + "--trials 99999999999999999999", "--trials: 99999999999999999999 exceeds"},
           {train + "--episodes 2000000000", "--episodes: 2000000000 exceeds the cap of 10000000"},
           {train + "--trials 0", "--trials: 0 must be at least 1"},
           {train + "--trials 010000000", "--trials: 10000000 exceeds the cap of 100000"},
           {train + "--jobs 100000", "--jobs: 100000 exceeds the cap of 1024"},
           {train + "--trials 100000 --episodes 10000000",
            "--trials 100000 x 1000001 evaluations are 100000100000 curve points, more than the "
            "cap of 100000000"},
           {"ablate --table 5.2 --seeds 1000000000", "--seeds: 1000000000 exceeds the cap of"},
           {"streams --trials 1000000000", "--trials: 1000000000 exceeds the cap of 100000"},
           {"streams --workers 0", "--workers: 0 must be at least 1"},
           {"plan --shards 0", "--shards: 0 must be at least 1"},
           {"run --jobs -1", "--jobs: -1 is negative"},
           {"run --config " VAUP_TEST_DATA "/../../experiments/quick.json --data " + data.string() +
                " --shard 0/2000000000",
            "--shard '0/2000000000': N exceeds the cap of 1000000 shards"},
           {"bench --trials 1000000000", "--trials: 1000000000 exceeds the cap of 100000"},
           {"slurm submit --tasks 10000000", "--tasks: 10000000 exceeds the cap of 1000000"}}) {
    BOOST_TEST_CONTEXT(args) {
      const auto r = run_vaup(args);
      BOOST_TEST(r.status == 2);
      BOOST_TEST(lines(r.err) == 1);
      BOOST_TEST(r.err.find(expect) != std::string::npos, r.err);
    }
  }
  std::filesystem::remove_all(data);
}

// A config's JSON error names the file and the byte (exit 2, not 1), and
// a section two configs both define is refused, so no unit runs twice.
BOOST_AUTO_TEST_CASE(config_files_are_checked_at_the_door) {
  const auto dir = std::filesystem::temp_directory_path() / "vaup_cli_config_door";
  std::filesystem::create_directories(dir);
  const auto bad = dir / "overflow.json";
  std::ofstream(bad) << "{\"name\": 1e999}";
  for (const char* command : {"plan", "run"}) {
    const auto r = run_vaup(fmt::format("{} --config {}", command, bad.string()));
    BOOST_TEST(r.status == 2, command);
    BOOST_TEST(r.err == fmt::format("vaup: error: {}: not valid JSON at byte 14: number overflow "
                                    "parsing '1e999'\n",
                                    bad.string()),
               command);
  }
  const std::string quick = VAUP_TEST_DATA "/../../experiments/quick.json";
  const auto twice = run_vaup(fmt::format("plan --config {} --config {}", quick, quick));
  BOOST_TEST(twice.status == 2);
  BOOST_TEST(lines(twice.err) == 1);
  BOOST_TEST(twice.err.find("section 'q5.1' is already defined by another config") !=
             std::string::npos);
  std::filesystem::remove_all(dir);
}

// One rule for paths (cli/paths.hpp). run_vaup runs every command from an
// empty directory of its own: the shipped defaults come from the share directory (here the
// source tree of this build), and the store is the shared one (test_main.cpp's).
BOOST_AUTO_TEST_CASE(shipped_defaults_do_not_depend_on_the_current_directory) {
  const auto plan = run_vaup("plan --json");
  BOOST_TEST(plan.status == 0, plan.err);
  const auto j = nlohmann::json::parse(plan.out);
  BOOST_TEST(j.at("configs") == nlohmann::json::array({"experiments/thesis.json"}));
  BOOST_TEST(j.at("store") ==
             (fs::path(std::getenv("XDG_CACHE_HOME")) / "vaup" / "units").string());
  BOOST_TEST(j.at("total").at("items").get<int>() > 1000);
  // A relative path that does not exist here is read from the share directory.
  const auto quick = run_vaup("plan --config experiments/quick.json --json");
  BOOST_TEST(quick.status == 0, quick.err);
  BOOST_TEST(nlohmann::json::parse(quick.out).at("configs") ==
             nlohmann::json::array({"experiments/quick.json"}));
  // --help names the default as shipped, not as a path of this machine.
  const auto help = run_vaup("run --help");
  BOOST_TEST(help.out.find("(default: the shipped experiments/thesis.json)") != std::string::npos,
             help.out);
}

// Sets an environment variable for a scope, as the vaup a test starts inherits it.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(std::string n, const std::string& value) : name(std::move(n)) {
    if (const char* v = std::getenv(name.c_str())) old = v;
    ::setenv(name.c_str(), value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old)
      ::setenv(name.c_str(), old->c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

// One store for every command and every dataset (cli/paths.hpp, rule 4): --results, else
// VAUP_STORE, else a store a run made beside the dataset, else the shared one in the user's cache.
BOOST_AUTO_TEST_CASE(every_command_finds_the_same_store_by_one_rule) {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("vaup_cli_store_rule_{}", ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto suite = dir / "tiny.json";
  std::ofstream(suite) << R"({"name": "tiny", "profile": "thesis-2022", "seed": 7, "trials": 2,
    "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 30},
    "sweeps": {"gamma": [0.9], "lambda": [0.5], "num_rewards": [4]},
    "sections": [{"id": "t", "action_set": "noop", "envs": ["offset"],
                  "counts": ["mf-aup"], "performance": ["q-learning"]}]})";
  const auto data = (dir / "d").string();
  const std::string config = "--config " + suite.string();
  const auto shared = fs::path(std::getenv("XDG_CACHE_HOME")) / "vaup" / "units";
  const auto run = run_vaup(fmt::format("run {} --data {} --jobs 1 --quiet", config, data));
  BOOST_TEST(run.status == 0, run.err);
  BOOST_TEST(!fs::exists(dir / "d" / "units"));
  BOOST_TEST(fs::is_directory(shared / "t"));
  BOOST_TEST(fs::is_regular_file(dir / "d" / "counts.json"));
  const auto status = run_vaup(fmt::format("status {} --data {}", config, data));
  BOOST_TEST(status.status == 0, status.err);
  // The "all" row: done, missing, unusable.
  const auto all = status.out.find("\nall ");
  BOOST_REQUIRE(all != std::string::npos);
  std::istringstream row(status.out.substr(all + 5));
  int done = -1, missing = -1, unusable = -1;
  row >> done >> missing >> unusable;
  BOOST_TEST(done == 5, status.out);  // 3 counts units, 2 performance (mf-aup's and q-learning's)
  BOOST_TEST(missing == 0);
  BOOST_TEST(unusable == 0);
  BOOST_TEST(
      status.out.find("store: " + shared.string() + " (the shared store)") != std::string::npos,
      status.out);
  const auto plan =
      nlohmann::json::parse(run_vaup(fmt::format("plan {} --data {} --json", config, data)).out);
  BOOST_TEST(plan.at("store") == shared.string());
  BOOST_TEST(plan.at("total").at("stored") == plan.at("total").at("items"));
  // A variant in a dataset of its own reuses every unit it shares: nothing is computed.
  const auto again =
      run_vaup(fmt::format("run {} --data {} --jobs 1", config, (dir / "d2").string()));
  BOOST_TEST(again.status == 0, again.err);
  BOOST_TEST(again.out.find("5 units: 5 cached, 0 computed") != std::string::npos, again.out);
  // A store a run made beside a dataset stays that dataset's: its units are not left behind.
  fs::create_directories(dir / "old" / "units");
  std::ofstream(dir / "old" / "units" / ".vaup-lock");
  const auto beside = nlohmann::json::parse(
      run_vaup(fmt::format("plan {} --data {} --json", config, (dir / "old").string())).out);
  BOOST_TEST(beside.at("store") == (dir / "old" / "units").string());
  {
    const ScopedEnv env("VAUP_STORE", (dir / "env-store").string());
    const auto named =
        nlohmann::json::parse(run_vaup(fmt::format("plan {} --data {} --json", config, data)).out);
    BOOST_TEST(named.at("store") == (dir / "env-store").string());
    std::ofstream(dir / "env-file") << "x\n";
    const ScopedEnv file("VAUP_STORE", (dir / "env-file").string());
    const auto bad = run_vaup(fmt::format("status {} --data {}", config, data));
    BOOST_TEST(bad.status == 2);
    BOOST_TEST(bad.err == fmt::format("vaup: error: VAUP_STORE: the store {} cannot be used: Not "
                                      "a directory\n",
                                      (dir / "env-file").string()));
  }
  {
    // No store named and no user cache to put the shared one in.
    const ScopedEnv xdg("XDG_CACHE_HOME", "relative/is/ignored");
    const char* home = std::getenv("HOME");
    const std::string saved = home ? home : "";
    ::unsetenv("HOME");
    const auto none = run_vaup(fmt::format("plan {} --data {} --json", config, data));
    if (!saved.empty()) ::setenv("HOME", saved.c_str(), 1);
    BOOST_TEST(none.status == 2);
    BOOST_TEST(none.err.find("no unit store: name one with --results DIR or VAUP_STORE=DIR") !=
                   std::string::npos,
               none.err);
  }
  // --results still names another store, which is empty.
  const auto other =
      nlohmann::json::parse(run_vaup(fmt::format("plan {} --data {} --results {} --json", config,
                                                 data, (dir / "other").string()))
                                .out);
  BOOST_TEST(other.at("total").at("stored") == 0);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(inputs_that_cannot_be_read_name_the_os_reason) {
  const std::string missing = "/nonexistent/vaup";
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {"status --config missing.json",
            "missing.json: cannot be read: No such file or directory"},
           {"plan --config " + missing + "/x.json",
            missing + "/x.json: cannot be read: No such file or directory"},
           {"streams --published " + missing + "/tallies.json --trials 1 --episodes 10",
            missing + "/tallies.json: cannot be read: No such file or directory"},
           {"claims --published " + missing + " --data " + missing,
            missing + "/tallies.json: cannot be read: No such file or directory"},
           {"trial-exact --fixtures " + missing, missing + ": No such file or directory"}}) {
    BOOST_TEST_CONTEXT(args) {
      const auto r = run_vaup(args);
      BOOST_TEST(r.status == 2);
      BOOST_TEST(lines(r.err) == 1);
      BOOST_TEST(r.err.find(expect) != std::string::npos, r.err);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
