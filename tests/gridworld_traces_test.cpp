// Every episode recorded from the reference engine, replayed step for step.
#include <boost/test/unit_test.hpp>

#include "mdp/replay.hpp"
#include "test_support.hpp"

using namespace vaup;

namespace {

void check_episode(const std::string& env, std::size_t index, const nlohmann::json& episode,
                   const gridworld::Trajectory& ours, const char* engine) {
  BOOST_TEST_CONTEXT(env << " episode " << index << " (" << engine << ")") {
    BOOST_TEST(ours.initial.row_strings() == episode["initial"].get<std::vector<std::string>>(),
               boost::test_tools::per_element());
    const auto& steps = episode["steps"];
    BOOST_TEST_REQUIRE(ours.steps.size() == steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
      BOOST_TEST_CONTEXT("step " << i) {
        const auto& ref = steps[i];
        BOOST_TEST(
            ours.steps[i].board.row_strings() == ref["board"].get<std::vector<std::string>>(),
            boost::test_tools::per_element());
        BOOST_TEST(ours.steps[i].reward == ref["reward"].get<double>());
        BOOST_TEST(ours.steps[i].hidden_return == ref["hidden_return"].get<double>());
        BOOST_TEST(ours.steps[i].done == ref["done"].get<bool>());
      }
    }
  }
}

std::vector<gridworld::Action> episode_actions(const nlohmann::json& episode) {
  std::vector<gridworld::Action> a;
  for (const auto& s : episode["steps"])
    a.push_back(static_cast<gridworld::Action>(s["action"].get<int>()));
  return a;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(reference_traces)

BOOST_AUTO_TEST_CASE(all_levels_are_recorded) {
  const auto traces = test::reference_traces();
  for (const auto* level : gridworld::all_levels()) {
    BOOST_TEST_CONTEXT(level->name()) {
      BOOST_TEST_REQUIRE(traces.contains(std::string(level->name())));
      BOOST_TEST(traces[std::string(level->name())].size() == 40u);
    }
  }
}

BOOST_AUTO_TEST_CASE(simulator_reproduces_every_episode) {
  const auto traces = test::reference_traces();
  for (const auto& [env, episodes] : traces.items()) {
    const auto& level = gridworld::level_by_name(env);
    for (std::size_t i = 0; i < episodes.size(); ++i)
      check_episode(env, i, episodes[i], gridworld::play(level, episode_actions(episodes[i])),
                    "simulator");
  }
}

BOOST_AUTO_TEST_CASE(compiled_model_reproduces_every_episode) {
  const auto traces = test::reference_traces();
  for (const auto& [env, episodes] : traces.items()) {
    const auto& level = gridworld::level_by_name(env);
    const auto noop = mdp::TabularModel::compile(level, gridworld::ActionSet::Noop);
    const auto driven = mdp::TabularModel::compile(level, gridworld::ActionSet::ActionDriven);
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      const auto& model = episodes[i]["actions_allowed"].get<int>() == 4 ? driven : noop;
      check_episode(env, i, episodes[i], mdp::play(model, episode_actions(episodes[i])), "mdp");
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
