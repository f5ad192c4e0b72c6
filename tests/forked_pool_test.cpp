// The forked-pool stream mode: charts.py's task order, Pool.map's chunks, one numpy stream per
// worker from a shared start, and what that does to the same setting in two sweeps.
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <fmt/format.h>
#include <filesystem>

#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"
#include "study/schedule/scheduler.hpp"
#include "study/statistics/shared_streams.hpp"
#include "study/store/result_store.hpp"
#include "study/trials/forked_pool.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

// The thesis's sweep sizes (lambda and |R| with 10 values, all five levels) in miniature.
std::string suite(const std::string& streams) {
  return fmt::format(R"({{
  "name": "pool", "profile": "thesis-2022", "seed": 11, "trials": 3, "rng": "reference"{},
  "defaults": {{"gamma": 0.996, "num_rewards": 30, "episodes": 200}},
  "sweeps": {{"gamma": [0.996],
             "lambda": {{"reciprocal_arange": {{"start": 0.001, "stop": 3.001, "step": 0.3}}}},
             "num_rewards": [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}},
  "sections": [{{"id": "p", "action_set": "noop", "counts": ["vaup-mean"]}}]
}})",
                     streams);
}

std::vector<study::RowPair> pairs_of(const std::vector<study::Unit>& units,
                                     const study::ResultStore& store) {
  std::map<std::string, study::RowPair> pairs;
  for (const auto& u : units) {
    if (u.study != study::StudyKind::Counts) continue;
    const bool lambda = *u.param == study::SweepParam::Lambda && u.index == 5;
    const bool rewards = *u.param == study::SweepParam::NumRewards && u.index == 6;
    if (!lambda && !rewards) continue;
    auto r = store.load(u).result;
    BOOST_TEST_REQUIRE(r.has_value());
    auto& p = pairs[u.spec.env];
    p.env = u.spec.env;
    (lambda ? p.lambda_row : p.rewards_row) = r->tallies;
  }
  std::vector<study::RowPair> out;
  for (auto& [env, p] : pairs) out.push_back(p);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(forked_pool)

BOOST_AUTO_TEST_CASE(tasks_follow_charts_py_order_and_pool_map_chunks) {
  BOOST_TEST(study::py27_game_position("options") == 0);
  BOOST_TEST(study::py27_game_position("correction") == 1);
  BOOST_TEST(study::py27_game_position("interference") == 2);
  BOOST_TEST(study::py27_game_position("damage") == 3);
  BOOST_TEST(study::py27_game_position("offset") == 4);
  BOOST_TEST(study::pool_chunksize(50, 40) == 1);  // divmod(50, 160) = (0, 50): 1
  BOOST_TEST(study::pool_chunksize(50, 2) == 7);   // divmod(50, 8) = (6, 2): 7
  BOOST_TEST(study::pool_chunksize(40, 5) == 2);

  auto c = study::parse_suite(suite(R"(, "streams": "forked-pool", "pool_workers": 40)"), "p.json");
  const auto units = study::plan_units(c);
  const auto chains = study::forked_pool_chains(units);
  // lambda and |R|: 50 tasks on 40 workers, 10 workers with two (an Options task, then an
  // Offset one); gamma: 5 tasks, one each.
  std::map<std::string, int> two;
  for (const auto& chain : chains) {
    BOOST_TEST_REQUIRE(!chain.tasks.empty());
    // Worker w's first task is task w: level-major in Python 2.7's order, 10 values each
    // (the gamma sweep here has one value, so one task per level).
    constexpr const char* kOrder[] = {"options", "correction", "interference", "damage", "offset"};
    const bool gamma = chain.pool.find("gamma") != std::string::npos;
    BOOST_TEST(chain.tasks.front()->spec.env == kOrder[gamma ? chain.worker : chain.worker / 10]);
    if (chain.tasks.size() == 2) {
      ++two[chain.pool];
      BOOST_TEST(chain.tasks[1]->spec.env == "offset");
      BOOST_TEST(chain.tasks[1]->index == chain.tasks[0]->index);
    }
  }
  BOOST_TEST(two["p noop vaup-mean lambda"] == 10);
  BOOST_TEST(two["p noop vaup-mean num_rewards"] == 10);
}

BOOST_AUTO_TEST_CASE(the_same_setting_in_two_sweeps_shares_its_stream_only_in_a_forked_pool) {
  for (const bool pooled : {true, false}) {
    BOOST_TEST_CONTEXT(std::string(pooled ? "forked-pool" : "independent")) {
      const auto c = study::parse_suite(
          suite(pooled ? R"(, "streams": "forked-pool")" : R"(, "streams": "independent")"),
          "p.json");
      BOOST_TEST(c.lambda_sweep[5] == c.lambda);  // the default-lambda row is the default
      const auto units = study::plan_units(c);
      const auto dir = fs::temp_directory_path() /
                       fmt::format("vaup_forked_pool_test_{}_{}", pooled, ::getpid());
      fs::remove_all(dir);
      const study::ResultStore store(dir);
      study::RunOptions options;
      options.quiet = true;
      study::run_units(units, store, options);
      int identical = 0;
      for (const auto& p : pairs_of(units, store)) identical += p.identical();
      // Forked pool: both rows start from the same numpy state and run the same setting, so
      // all five pairs are the same trials. Independent: the rows' curves differ somewhere
      // (the tallies of 3 trials may still agree, so the curves decide).
      if (pooled) BOOST_TEST(identical == 5);
      std::size_t same_curves = 0;
      for (const auto& u : units) {
        if (u.study != study::StudyKind::Counts || *u.param != study::SweepParam::Lambda ||
            u.index != 5)
          continue;
        for (const auto& v : units)
          if (v.study == study::StudyKind::Counts && *v.param == study::SweepParam::NumRewards &&
              v.index == 6 && v.spec.env == u.spec.env)
            same_curves += store.load(u).result->curves == store.load(v).result->curves;
      }
      if (pooled)
        BOOST_TEST(same_curves == 5u);
      else
        BOOST_TEST(same_curves < 5u);
      // Rerunning with the store in place recomputes nothing and changes no byte.
      const auto again = study::run_units(units, store, options);
      BOOST_TEST(again.computed == 0);
      fs::remove_all(dir);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_forked_pools_tasks_have_no_twins) {
  // Section p again as q: the same keys, but a pool's Python seed derives from its section and
  // a task's numpy stream continues its chain's, so no task is copied from its namesake.
  auto j = nlohmann::json::parse(suite(R"(, "streams": "forked-pool", "pool_workers": 4)"));
  j["sections"][0]["envs"] = {"offset"};
  auto q = j["sections"][0];
  q["id"] = "q";
  j["sections"].push_back(q);
  const auto units = study::plan_units(study::parse_suite(j.dump(), "p.json"));
  std::vector<study::Unit> p_units, q_units;
  for (const auto& u : units) (u.section == "p" ? p_units : q_units).push_back(u);
  BOOST_TEST_REQUIRE(p_units.size() == q_units.size());
  BOOST_TEST_REQUIRE(p_units.front().key() == q_units.front().key());
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_forked_twins_{}", ::getpid());
  fs::remove_all(dir);
  const study::ResultStore store(dir);
  study::RunOptions options;
  options.quiet = true;
  const auto n = static_cast<int>(p_units.size());
  BOOST_TEST(study::run_units(p_units, store, options).computed == n);
  const auto later = study::run_units(units, store, options);
  BOOST_TEST(later.copied == 0);
  BOOST_TEST(later.computed == n);
  BOOST_TEST(later.cached == n);
  fs::remove_all(dir);
  const auto both = study::run_units(units, study::ResultStore(dir), options);
  BOOST_TEST(both.copied == 0);
  BOOST_TEST(both.computed == 2 * n);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(published_sweeps_share_streams) {
  // The published pairs of this finding (experiments/published/tallies.json): 13 of 23
  // identical where 4.5 are expected; see vaup streams. Here the statistics on known cases.
  study::RowPair same{"a", "noop", "options", {}, {}};
  same.lambda_row.counts = {0, 23, 0, 27};
  same.rewards_row.counts = {0, 23, 0, 27};
  study::RowPair differ = same;
  differ.rewards_row.counts = {0, 24, 0, 26};
  study::RowPair flat = same;
  flat.lambda_row.counts = {0, 0, 0, 50};
  flat.rewards_row.counts = {0, 0, 50, 0};
  const auto t = study::test_shared_streams({same, differ, flat});
  BOOST_TEST(t.cases.size() == 2u);  // each row of `flat` is all one outcome
  BOOST_TEST(t.identical == 1);
  // Two draws of Binomial(50, 0.5) agree with probability C(100, 50) / 4^50 = 0.0796.
  BOOST_TEST(study::identical_probability(50, {0, 0.5, 0, 0.5}) == 0.0795892373871787,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(t.p_value > 0.1);
  BOOST_TEST(t.p_value < 0.2);
}

BOOST_AUTO_TEST_SUITE_END()
