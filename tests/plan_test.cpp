// Sharding a run over many machines: the split, its balance, and that nothing of a result
// depends on it (units, ablation seeds, the shared store's temporary files).
#include <fmt/format.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "study/ablation/ablation_seeds.hpp"
#include "study/config/suite_config.hpp"
#include "study/plan/plan.hpp"
#include "study/schedule/scheduler.hpp"
#include "study/schedule/shard.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

const char* kSuite = R"({
  "name": "tiny", "profile": "thesis-2022", "seed": 7, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 40},
  "sweeps": {"gamma": [0.9, 0.99], "lambda": [0.5, 1.0], "num_rewards": [0, 4]},
  "sections": [{"id": "t", "action_set": "noop", "envs": ["correction", "offset"],
                "counts": ["mf-aup", "vaup-rand"], "performance": ["q-learning"],
                "ablation": "5.2"}],
  "ablation": {"seeds": 3}
})";

study::SuiteConfig tiny() {
  return study::parse_suite(kSuite, "tiny.json");
}

fs::path temp_store(const char* name) {
  const auto p = fs::temp_directory_path() / fmt::format("vaup_plan_test_{}_{}", name, ::getpid());
  fs::remove_all(p);
  return p;
}

study::Plan tiny_plan(int shards) {
  const auto c = tiny();
  return study::make_plan(study::plan_units(c), study::ablation::plan_ablation_units(c), shards);
}

nlohmann::json without_seconds(nlohmann::json j) {
  j.erase("seconds");
  return j;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(sharding)

BOOST_AUTO_TEST_CASE(shard_specs_are_checked) {
  BOOST_TEST(study::parse_shard("0/8").index == 0);
  BOOST_TEST(study::parse_shard("7/8").index == 7);
  BOOST_TEST(study::parse_shard("7/8").count == 8);
  for (const char* bad : {"8/8", "-1/2", "a/2", "1", "1/0", "1/", "/3", "1/2x", ""})
    BOOST_CHECK_THROW(study::parse_shard(bad), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(longest_first_balances_and_is_deterministic) {
  const std::vector<double> costs{5, 1, 9, 3, 3, 7, 2, 8, 4, 6};
  const auto a = study::assign_shards(costs, 3);
  BOOST_TEST(a == study::assign_shards(costs, 3));
  std::vector<double> load(3, 0);
  for (std::size_t i = 0; i < costs.size(); ++i) load[static_cast<std::size_t>(a[i])] += costs[i];
  // 48 over 3 shards: the rule reaches 16, 16, 16 here.
  BOOST_TEST(*std::max_element(load.begin(), load.end()) == 16.0);
  BOOST_TEST(study::assign_shards(costs, 1) == std::vector<int>(costs.size(), 0));
  const auto many = study::assign_shards({1, 2, 3}, 5);  // more shards than items
  BOOST_TEST(std::set<int>(many.begin(), many.end()).size() == 3u);
  BOOST_CHECK_THROW(study::assign_shards(costs, 0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(the_shards_partition_the_plan) {
  const auto whole = tiny_plan(1);
  // 2 levels x (2 agents x 6 settings + 3 performance: the lambda sweep misses the default)
  // units, and 3 ablation seeds.
  BOOST_TEST(whole.units.size() == 30u);
  BOOST_TEST(whole.pieces.size() == 3u);
  std::set<std::string> all;
  for (const auto& item : whole.items) all.insert(item.key);
  BOOST_TEST(all.size() == whole.items.size());
  for (int n : {2, 3, 7, 40}) {
    const auto plan = tiny_plan(n);
    std::multiset<std::string> seen;
    for (int k = 0; k < n; ++k) {
      for (const auto& u : plan.shard_units(k)) seen.insert(u.key());
      for (const auto& p : plan.shard_pieces(k)) seen.insert(p.key());
    }
    BOOST_TEST(seen.size() == all.size());                                 // nothing twice ...
    BOOST_TEST((std::set<std::string>(seen.begin(), seen.end()) == all));  // ... nothing missed
    const auto costs = plan.shard_costs();
    double total = 0, most = 0, biggest_item = 0;
    for (double c : costs) total += c, most = std::max(most, c);
    for (const auto& item : plan.items) biggest_item = std::max(biggest_item, item.cost);
    BOOST_TEST(most <= total / n + biggest_item);  // the rule's guarantee
  }
}

BOOST_AUTO_TEST_CASE(costs_follow_trials_episodes_steps_and_functions) {
  const auto plan = tiny_plan(1);
  for (const auto& u : plan.units) {
    const int limit = u.spec.env == "offset" ? 20 : 100;
    BOOST_TEST(study::expected_cost(u) == 2.0 * 40 * limit * (1 + u.spec.config.num_rewards));
  }
}

BOOST_AUTO_TEST_CASE(seed_pieces_assemble_into_the_whole_table) {
  const auto c = tiny();
  const auto table = study::ablation::plan_ablation_units(c).at(0);
  const auto pieces = study::ablation::seed_pieces(table);
  BOOST_TEST_REQUIRE(pieces.size() == 3u);
  BOOST_TEST(pieces[2].seed == 9u);
  BOOST_TEST(pieces[2].seeds == 1);
  const auto dir = temp_store("pieces");
  const study::ResultStore store(dir);
  study::ablation::AblationOptions options;
  options.episodes = table.episodes;
  const auto whole = study::ablation::table_json(
      study::ablation::run_ablation(table.table, table.seed, table.seeds, 2, table.profile,
                                    options),
      table.section);
  std::string problem;
  BOOST_TEST(!study::ablation::assemble_from_pieces(store, table, problem));
  BOOST_TEST(!study::ablation::complete_from_pieces(store, table, 1));  // nothing to complete
  BOOST_TEST(study::ablation::run_piece(store, pieces[1], 1, false));
  BOOST_TEST(!study::ablation::run_piece(store, pieces[1], 1, false));  // stored: skipped
  BOOST_TEST(study::ablation::stored_pieces(store, table) == 1);
  BOOST_TEST(!study::ablation::assemble_from_pieces(store, table, problem));
  // One seed came from a shard: the rest are computed and the table assembled.
  BOOST_TEST(study::ablation::complete_from_pieces(store, table, 1));
  BOOST_TEST(study::ablation::stored_pieces(store, table) == 3);
  const auto stored = study::ablation::load_ablation(store, table, problem);
  BOOST_TEST_REQUIRE(stored.has_value());
  BOOST_TEST(without_seconds(*stored).dump() == without_seconds(whole).dump());
  // The table's shares count every seed, not only the master seed's.
  double shares = 0;
  for (const auto& cell : whole.at("cells")) shares += cell.at("share").get<double>();
  BOOST_TEST(shares > 0);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(sharded_runs_fill_a_store_as_one_run_does) {
  const auto plan = tiny_plan(3);
  const auto one_dir = temp_store("one"), many_dir = temp_store("many");
  const study::ResultStore one(one_dir), many(many_dir);
  study::run_units(plan.units, one, {1, false, true, nullptr});
  study::RunOptions shared{2, false, true, nullptr};
  shared.shared_store = true;
  // A temporary of another shard's unit in flight must survive; a stale one of our own goes.
  const auto mine = plan.shard_units(0), theirs = plan.shard_units(1);
  fs::create_directories(many.path_of(mine[0]).parent_path());
  fs::create_directories(many.path_of(theirs[0]).parent_path());
  auto tmp = [](fs::path p) { return p += ".tmp.othernode.123"; };
  std::ofstream(tmp(many.path_of(mine[0]))) << "half";
  std::ofstream(tmp(many.path_of(theirs[0]))) << "half";
  study::run_units(mine, many, shared);
  BOOST_TEST(!fs::exists(tmp(many.path_of(mine[0]))));
  BOOST_TEST(fs::exists(tmp(many.path_of(theirs[0]))));
  for (int k = 1; k < 3; ++k) study::run_units(plan.shard_units(k), many, shared);
  for (const auto& u : plan.units) {
    auto a = one.load(u).result, b = many.load(u).result;
    BOOST_TEST_REQUIRE(a.has_value());
    BOOST_TEST_REQUIRE(b.has_value());
    a->seconds = b->seconds = 0;
    a->finished_at = b->finished_at = "";
    BOOST_TEST(study::to_json(u, *a).dump() == study::to_json(u, *b).dump());
  }
  const auto rerun = study::run_units(plan.units, many, shared);
  BOOST_TEST(rerun.computed == 0);
  fs::remove_all(one_dir);
  fs::remove_all(many_dir);
}

BOOST_AUTO_TEST_SUITE_END()
