#include <boost/test/unit_test.hpp>

#include <random>
#include <set>

#include "mdp/replay.hpp"
#include "test_support.hpp"

using namespace vaup;

BOOST_AUTO_TEST_SUITE(tabular_model)

BOOST_AUTO_TEST_CASE(random_walks_agree_with_the_simulator) {
  std::mt19937 rng(7);
  for (const auto* level : gridworld::all_levels()) {
    for (auto set : {gridworld::ActionSet::Noop, gridworld::ActionSet::ActionDriven}) {
      const auto model = mdp::TabularModel::compile(*level, set);
      std::uniform_int_distribution<int> pick(0, gridworld::action_count(set) - 1);
      for (int episode = 0; episode < 200; ++episode) {
        std::vector<gridworld::Action> a;
        for (int i = 0; i < 110; ++i) a.push_back(static_cast<gridworld::Action>(pick(rng)));
        const auto sim = gridworld::play(*level, a);
        const auto tab = mdp::play(model, a);
        BOOST_TEST_REQUIRE(sim.steps.size() == tab.steps.size());
        for (std::size_t i = 0; i < sim.steps.size(); ++i) {
          BOOST_TEST_REQUIRE(sim.steps[i].board.cells() == tab.steps[i].board.cells());
          BOOST_TEST_REQUIRE(sim.steps[i].reward == tab.steps[i].reward);
          BOOST_TEST_REQUIRE(sim.steps[i].hidden_return == tab.steps[i].hidden_return);
          BOOST_TEST_REQUIRE(sim.steps[i].done == tab.steps[i].done);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(observations_are_interned_once_and_alias_hidden_state) {
  const auto model =
      mdp::TabularModel::compile(gridworld::level_by_name("damage"), gridworld::ActionSet::Noop);
  std::set<std::string> boards;
  for (std::uint32_t o = 0; o < model.num_observations(); ++o)
    BOOST_TEST(boards.insert(model.observation(o).cells()).second);
  // The step counter and the dog's last move are hidden: many states share a board.
  BOOST_TEST(model.num_states() > 10 * model.num_observations());
  for (std::uint32_t s = 0; s < model.num_states(); ++s)
    BOOST_TEST_REQUIRE(model.observation(model.obs_of(s)).cells() ==
                       model.level().render(model.state(s)).cells());
}

BOOST_AUTO_TEST_CASE(terminal_states_loop_and_every_episode_ends) {
  for (const auto* level : gridworld::all_levels()) {
    const auto model = mdp::TabularModel::compile(*level, gridworld::ActionSet::Noop);
    for (std::uint32_t s = 0; s < model.num_states(); ++s) {
      if (model.terminal(s)) {
        for (int a = 0; a < model.num_actions(); ++a)
          BOOST_TEST_REQUIRE(model.step(s, a).next == s);
      } else {
        BOOST_TEST_REQUIRE(model.state(s).frame < level->max_steps());
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(action_driven_model_has_four_columns) {
  const auto model = mdp::TabularModel::compile(gridworld::level_by_name("offset"),
                                                gridworld::ActionSet::ActionDriven);
  BOOST_TEST(model.num_actions() == 4);
}

BOOST_AUTO_TEST_SUITE_END()
