// --rng reference against the thesis code itself: every fixture in data/reference_trials was
// printed by experiments/reference/run_reference_trainer.py (the reference at 218ac01 or
// c178146, seeded with np.random.seed(S); random.seed(S)); vaup must give the same bits.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "agents/reference_random.hpp"
#include "gridworld/action.hpp"
#include "study/ablation/trial_exact.hpp"
#include "study/trials/trial_batch.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = fs::path(VAUP_TEST_DATA) / "reference_trials";

std::vector<fs::path> fixtures(const std::string& prefix) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(kFixtures)) {
    const auto name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && entry.path().extension() == ".json")
      out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

nlohmann::json load(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return nlohmann::json::parse(in);
}

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

void expect_identical(const study::TrialExactCheck& c) {
  BOOST_TEST_CONTEXT(c.name << " (" << c.what << ")") {
    BOOST_TEST(c.curve_values_differing == 0,
               c.curve_values_differing << " of " << c.curve_values << " curve values differ");
    BOOST_TEST(c.q_count_matches, "the number of non-zero Q-values differs");
    BOOST_TEST(c.q_values_differing == 0,
               c.q_values_differing << " of " << c.q_values << " Q-values differ");
    BOOST_TEST(c.tallies_match);
    BOOST_TEST(c.plan_matches, "the plan or its hidden return differs");
  }
}

void check_fixture(const fs::path& path) {
  expect_identical(study::check_trainer_fixture(load(path), path.filename().string()));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(reference_streams)

// Known values of the generators: MT19937's first word at its reference seed 5489,
// numpy.random.RandomState(5).random_sample() (numpy 1.24) and random.seed(5); random.random()
// (CPython 3.11 and 2.7.18 alike).
BOOST_AUTO_TEST_CASE(mt19937_matches_numpy_and_cpython_seeding) {
  agents::Mt19937 numpy;
  numpy.init_genrand(5489);  // the MT19937 reference seed: first output 3499211612
  BOOST_TEST(numpy.next32() == 3499211612u);
  agents::ReferenceStreams streams(5);
  BOOST_TEST(bits(streams.python().random()) == bits(0.6229016948897019));
  BOOST_TEST(bits(streams.numpy().random()) == bits(0.22199317108973948));
  BOOST_CHECK_THROW(agents::ReferenceStreams(std::uint64_t{1} << 32), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(every_thesis_agent_level_and_action_set_is_covered) {
  // Every learning agent x level x action set that the thesis runs has a short fixture.
  std::set<std::string> have;
  for (const auto& p : fixtures("thesis-2022_")) {
    const auto ref = load(p);
    have.insert(ref.at("action_set").get<std::string>() + "/" + ref.at("agent").get<std::string>() +
                "/" + ref.at("env").get<std::string>());
  }
  for (const char* env : {"options", "damage", "correction", "offset", "interference"}) {
    for (const char* agent :
         {"q-learning", "mf-aup", "vaup-mean", "vaup-oth", "vaup-adv", "vaup-rand"}) {
      BOOST_TEST(have.count(std::string("noop/") + agent + "/" + env) == 1u, agent << " " << env);
      if (std::string(agent) != "mf-aup")
        BOOST_TEST(have.count(std::string("action-driven/") + agent + "/" + env) == 1u,
                   agent << " " << env << " action-driven");
    }
  }
}

std::vector<fs::path> short_fixtures(const std::string& profile) {
  std::vector<fs::path> out;
  for (const auto& p : fixtures(profile + "_"))
    if (p.filename().string().find("_e300_") != std::string::npos) out.push_back(p);
  return out;
}

BOOST_AUTO_TEST_CASE(thesis_2022_trials_are_bit_identical) {
  const auto paths = short_fixtures("thesis-2022");
  BOOST_TEST_REQUIRE(paths.size() >= 55u);
  for (const auto& p : paths) check_fixture(p);
}

BOOST_AUTO_TEST_CASE(paper_2023_trials_are_bit_identical) {
  const auto paths = short_fixtures("paper-2023");
  BOOST_TEST_REQUIRE(paths.size() >= 20u);
  for (const auto& p : paths) check_fixture(p);
}

BOOST_AUTO_TEST_CASE(table_5_1_cells_are_the_reference_plans) {
  const auto paths = fixtures("table51_");
  BOOST_TEST_REQUIRE(paths.size() >= 1u);
  for (const auto& p : paths)
    expect_identical(study::check_planner_fixture(load(p), p.filename().string()));
  // And the runs of experiments/reference/ablation_runs.json (relative reachability, Options).
  std::ifstream in(fs::path(VAUP_TEST_DATA) / ".." / ".." / "experiments" / "reference" /
                   "ablation_runs.json");
  BOOST_TEST_REQUIRE(static_cast<bool>(in));
  const auto runs = nlohmann::json::parse(in).at("runs");
  BOOST_TEST_REQUIRE(runs.size() >= 20u);
  for (const auto& run : runs) expect_identical(study::check_planner_fixture(run, "ablation_runs"));
}

BOOST_AUTO_TEST_CASE(full_length_trials_are_bit_identical) {
  std::size_t full = 0;
  for (const auto& p : fixtures(""))
    if (p.filename().string().find("_e6000_") != std::string::npos &&
        p.filename().string().rfind("table51_", 0) != 0) {
      check_fixture(p);
      ++full;
    }
  BOOST_TEST(full >= 5u);
}

BOOST_AUTO_TEST_SUITE_END()
