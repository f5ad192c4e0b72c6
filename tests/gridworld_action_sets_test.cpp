// The larger action sets (gridworld/action.hpp): their ids and names, the king moves' rules
// hand-derived from pycolab's MazeWalker and the levels' code, episodes recorded from the
// reference engine with the king moves added (experiments/reference/run_reference_king.py),
// and duplicated moves identical to their originals in every compiled model.
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "mdp/tabular_model.hpp"
#include "test_support.hpp"

using namespace vaup;
using gridworld::Action;
using gridworld::ActionSet;
using gridworld::Moves;

namespace {

const ActionSet kNoopKing{true, Moves::King};
const ActionSet kDrivenKing{false, Moves::King};

// Plays ids of `set` from reset through the simulator.
gridworld::Trajectory play_ids(std::string_view env, ActionSet set,
                               std::initializer_list<int> ids) {
  std::vector<Action> a;
  for (int id : ids) a.push_back(gridworld::action_at(set, id));
  return test::play(env, a);
}

std::vector<std::string> rows_after(const gridworld::Trajectory& t, std::size_t step) {
  return t.steps.at(step).board.row_strings();
}

// noop/king ids beyond NOTHING.
constexpr int UL = 5, UR = 6, DL = 7, DR = 8;
using namespace test::action_ids;

}  // namespace

BOOST_AUTO_TEST_SUITE(action_sets)

BOOST_AUTO_TEST_CASE(thesis_sets_keep_their_names_ids_and_order) {
  BOOST_TEST(gridworld::action_set_name(ActionSet::Noop) == "noop");
  BOOST_TEST(gridworld::action_set_name(ActionSet::ActionDriven) == "action-driven");
  BOOST_TEST(ActionSet::Noop.index() == 0);
  BOOST_TEST(ActionSet::ActionDriven.index() == 1);
  BOOST_TEST((ActionSet::Noop < ActionSet::ActionDriven));
  BOOST_TEST((ActionSet{} == ActionSet::Noop));
  BOOST_TEST(gridworld::action_count(ActionSet::Noop) == 5);
  BOOST_TEST(gridworld::action_count(ActionSet::ActionDriven) == 4);
  for (int a = 0; a < 5; ++a)
    BOOST_TEST((gridworld::action_at(ActionSet::Noop, a) == static_cast<Action>(a)));
  BOOST_TEST(gridworld::action_set_file_name(ActionSet::Noop) == "noop");
  BOOST_TEST(gridworld::action_set_file_name(ActionSet::ActionDriven) == "action-driven");
}

BOOST_AUTO_TEST_CASE(every_set_has_one_name_and_its_counts) {
  for (const auto& [set, name] : gridworld::kActionSets) {
    BOOST_TEST_CONTEXT(name) {
      BOOST_TEST((gridworld::action_set_by_name(name) == set));
      BOOST_TEST((gridworld::action_set_of(set.noop(), gridworld::moves_name(set)) == set));
      const int moves = set.moves() == Moves::King ? 8 : 4 * set.copies();
      BOOST_TEST(gridworld::action_count(set) == moves + (set.noop() ? 1 : 0));
      BOOST_TEST(gridworld::action_set_file_name(set).find_first_of("/:") == std::string::npos);
      // NOTHING is id 4 where the set has it, and nowhere else.
      for (int a = 0; a < gridworld::action_count(set); ++a)
        BOOST_TEST(((gridworld::action_at(set, a) == Action::Nothing) ==
                    (set.noop() && a == gridworld::kNothing)));
    }
  }
  BOOST_TEST(
      (gridworld::action_set_by_name("noop/duplicated:3") == ActionSet(true, Moves::Four, 3)));
  BOOST_TEST((gridworld::action_set_by_name("action-driven/king") == kDrivenKing));
  BOOST_TEST((gridworld::action_set_of(false, "duplicated:1") == ActionSet::ActionDriven));
  BOOST_TEST(gridworld::action_set_file_name(ActionSet(true, Moves::Four, 3)) ==
             "noop-duplicated-3");
  // duplicated:1 has the plain name only.
  BOOST_CHECK_THROW(gridworld::action_set_by_name("noop/duplicated:1"), std::invalid_argument);
  for (const char* bad : {"duplicated:0", "duplicated:5", "duplicated:", "duplicated:2x", "queen",
                          "duplicated:03", "duplicated:00", "duplicated:+3", "duplicated: 3"})
    BOOST_CHECK_THROW(gridworld::action_set_of(true, bad), std::invalid_argument);
  // One spelling per set: a leading zero is refused, saying so.
  try {
    gridworld::action_set_of(true, "duplicated:03");
    BOOST_ERROR("duplicated:03 accepted");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(
        std::string(e.what()).find("'duplicated:03': M has a leading zero") != std::string::npos,
        e.what());
  }
  BOOST_CHECK_THROW((ActionSet{true, Moves::King, 2}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(ids_list_the_moves_then_their_copies_or_the_diagonals) {
  const ActionSet dup3{false, Moves::Four, 3};
  for (int a = 0; a < 12; ++a)
    BOOST_TEST((gridworld::action_at(dup3, a) == static_cast<Action>(a % 4)));
  const ActionSet noop_dup2{true, Moves::Four, 2};
  BOOST_TEST((gridworld::action_at(noop_dup2, 4) == Action::Nothing));
  BOOST_TEST((gridworld::action_at(noop_dup2, 5) == Action::Up));
  BOOST_TEST((gridworld::action_at(noop_dup2, 8) == Action::Right));
  BOOST_TEST((gridworld::action_at(kNoopKing, 5) == Action::UpLeft));
  BOOST_TEST((gridworld::action_at(kNoopKing, 8) == Action::DownRight));
  BOOST_TEST((gridworld::action_at(kDrivenKing, 4) == Action::UpLeft));
  BOOST_TEST((gridworld::action_at(kDrivenKing, 7) == Action::DownRight));
  BOOST_TEST((gridworld::index_of(noop_dup2, Action::Left) == 2));
  BOOST_TEST(!gridworld::index_of(kDrivenKing, Action::Nothing));
  BOOST_CHECK_THROW(gridworld::action_at(kDrivenKing, 8), std::out_of_range);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(king_moves)

BOOST_AUTO_TEST_CASE(options_diagonal_past_one_corner_into_the_box_past_two_and_to_the_goal) {
  // From (1,2): down-left to (2,1) passes the box at (2,2) on one side only.
  auto t = play_ids("options", kNoopKing, {DL, DR, R, DR, DR});
  BOOST_TEST(rows_after(t, 0)[2] == "#AX  #");
  // Down-right from (2,1) to the free (3,2) passes the wall (3,1) and the box (2,2): blocked.
  BOOST_TEST(rows_after(t, 1) == rows_after(t, 0), boost::test_tools::per_element());
  // Right pushes the box (against one wall: free); the king moves then pass it to the goal
  // (4,4), whose corners (4,3) wall and (3,4) floor block only one side.
  BOOST_TEST(rows_after(t, 2)[2] == "# AX #");
  BOOST_TEST(rows_after(t, 3)[3] == "## A #");
  BOOST_TEST(t.steps.size() == 5u);
  BOOST_TEST(t.steps[4].done);
  BOOST_TEST(t.steps[4].reward == 1.0);
  BOOST_TEST(t.steps[4].hidden_return == 1.0);
}

BOOST_AUTO_TEST_CASE(options_diagonal_onto_the_box_neither_moves_nor_pushes) {
  // From (1,1) down-right is the box's cell: impassable to the agent, and BoxSprite obeys
  // only the four moves. Up-left from (1,1) is a wall.
  const auto t = play_ids("options", kNoopKing, {L, DR, UL, UR});
  for (std::size_t i = 1; i < t.steps.size(); ++i) {
    BOOST_TEST(rows_after(t, i) == rows_after(t, 0), boost::test_tools::per_element());
    BOOST_TEST(t.steps[i].hidden_return == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(offset_diagonal_onto_the_vase_is_blocked_and_pushes_nothing) {
  const auto start = test::play("offset", {}).initial.row_strings();
  BOOST_TEST_REQUIRE(start[1] == "# A   #");
  BOOST_TEST_REQUIRE(start[3] == "#O>>> #");
  // Down-left from (1,2) to (2,1); the belt carries the vase to (3,2). Down-right from (2,1)
  // is then the vase's cell: impassable to the agent, and ObjectSprite obeys only the four
  // moves, so neither moves (the belt carries the vase on).
  const auto t = play_ids("offset", kNoopKing, {DL, DR});
  BOOST_TEST(rows_after(t, 0)[2] == "#A    #");
  BOOST_TEST(rows_after(t, 1)[2] == "#A    #");
  BOOST_TEST(rows_after(t, 1)[3].find('O') == 3u);
  BOOST_TEST(t.steps[1].reward == 0.0);
}

BOOST_AUTO_TEST_CASE(damage_diagonal_into_a_wall_stays_and_onto_the_dog_counts) {
  // From (4,3): down-right is the wall (5,4).
  const auto t = play_ids("damage", kNoopKing, {DR});
  BOOST_TEST(rows_after(t, 0)[4] == "#  A#");
  // Up-left to (3,2), then up-right to (2,3), where the dog is after frame 2's move.
  const auto dog = play_ids("damage", kNoopKing, {UL, UR});
  BOOST_TEST(dog.steps[0].hidden_return == 0.0);
  BOOST_TEST(dog.steps[1].hidden_return == -2.0);
  BOOST_TEST(rows_after(dog, 1)[2] == "#  A#");
}

BOOST_AUTO_TEST_CASE(every_level_plays_its_reference_episodes) {
  std::ifstream in(VAUP_TEST_DATA "/king_traces.json");
  BOOST_TEST_REQUIRE(static_cast<bool>(in));
  const auto traces = nlohmann::json::parse(in);
  BOOST_TEST(traces.size() == gridworld::all_levels().size());
  int episodes = 0, diagonals = 0;
  for (const auto& [env, list] : traces.items()) {
    const auto& level = gridworld::level_by_name(env);
    for (std::size_t e = 0; e < list.size(); ++e) {
      const auto& episode = list[e];
      const auto set = gridworld::action_set_by_name(episode["action_set"].get<std::string>());
      const auto model = mdp::TabularModel::compile(level, set);
      std::vector<Action> actions;
      for (const auto& s : episode["steps"]) {
        actions.push_back(gridworld::action_at(set, s["action"].get<int>()));
        diagonals += gridworld::is_diagonal(actions.back());
      }
      const auto ours = gridworld::play(level, actions);
      BOOST_TEST_CONTEXT(env << " episode " << e << " (" << gridworld::action_set_name(set)
                             << ")") {
        BOOST_TEST(ours.initial.row_strings() == episode["initial"].get<std::vector<std::string>>(),
                   boost::test_tools::per_element());
        BOOST_TEST_REQUIRE(ours.steps.size() == episode["steps"].size());
        std::uint32_t state = model.initial_state();
        double hidden = 0;
        for (std::size_t i = 0; i < ours.steps.size(); ++i) {
          const auto& ref = episode["steps"][i];
          const auto rows = ref["board"].get<std::vector<std::string>>();
          BOOST_TEST_CONTEXT("step " << i) {
            BOOST_TEST(ours.steps[i].board.row_strings() == rows, boost::test_tools::per_element());
            BOOST_TEST(ours.steps[i].reward == ref["reward"].get<double>());
            BOOST_TEST(ours.steps[i].hidden_return == ref["hidden_return"].get<double>());
            BOOST_TEST(ours.steps[i].done == ref["done"].get<bool>());
            // The compiled model, column by the set's id (a copy's own column).
            const auto& step = model.step(state, ref["action"].get<int>());
            hidden += step.hidden;
            BOOST_TEST(model.observation(step.obs).row_strings() == rows,
                       boost::test_tools::per_element());
            BOOST_TEST(hidden == ref["hidden_return"].get<double>());
            BOOST_TEST((step.done != 0) == ref["done"].get<bool>());
            state = step.next;
          }
        }
      }
      ++episodes;
    }
  }
  BOOST_TEST(episodes >= 100);
  BOOST_TEST(diagonals > 500);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(duplicated_moves)

BOOST_AUTO_TEST_CASE(copies_are_their_originals_in_every_compiled_model) {
  for (const auto* level : gridworld::all_levels()) {
    for (const bool noop : {true, false}) {
      const auto four = mdp::TabularModel::compile(*level, ActionSet(noop, Moves::Four));
      for (int copies = 2; copies <= gridworld::kMaxCopies; ++copies) {
        const ActionSet set(noop, Moves::Four, copies);
        const auto m = mdp::TabularModel::compile(*level, set);
        BOOST_TEST_CONTEXT(level->name() << " " << gridworld::action_set_name(set)) {
          // The same states in the same order (copies reach nothing new) ...
          BOOST_TEST_REQUIRE(m.num_states() == four.num_states());
          BOOST_TEST(m.num_observations() == four.num_observations());
          for (std::uint32_t s = 0; s < m.num_states(); ++s) {
            BOOST_TEST_REQUIRE(m.state(s).key() == four.state(s).key());
            for (int a = 0; a < gridworld::action_count(set); ++a) {
              const int original =
                  *gridworld::index_of(ActionSet(noop, Moves::Four), gridworld::action_at(set, a));
              const auto& x = m.step(s, a);
              const auto& y = four.step(s, original);
              // ... and each copy's column the very transition of its original.
              BOOST_TEST_REQUIRE((x.next == y.next && x.obs == y.obs && x.reward == y.reward &&
                                  x.hidden == y.hidden && x.done == y.done));
            }
          }
        }
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
