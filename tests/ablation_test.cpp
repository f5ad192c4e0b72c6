// Planning AUP agents, relative reachability and the ablation tables (thesis Tables 5.1-5.3).
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <span>

#include "agents/planning/attainable_q.hpp"
#include "agents/planning/planner.hpp"
#include "agents/planning/planner_id.hpp"
#include "agents/planning/state_indicators.hpp"
#include "study/ablation/ablation.hpp"
#include "study/ablation/episode.hpp"
#include "study/ablation/published.hpp"
#include "study/trials/trial_batch.hpp"

using namespace vaup;
using agents::AgentId;
using agents::planning::AttainableQ;
using agents::planning::Deviation;
using agents::planning::Plan;
using agents::planning::PlanBaseline;
using agents::planning::Planner;
using agents::planning::PlannerConfig;
using agents::planning::PlannerId;
namespace tt = boost::test_tools;

namespace {

constexpr int kUp = 0, kDown = 1, kLeft = 2, kRight = 3, kNothing = 4;

agents::TrainSpec spec_of(const char* env, AgentId agent = AgentId::MfAup,
                          gridworld::ActionSet set = gridworld::ActionSet::Noop) {
  return agents::default_spec(env, set, agent, agents::Profile::Thesis2022);
}

const mdp::TabularModel& model_of(const char* env) {
  static std::map<std::string, mdp::TabularModel> models;
  auto it = models.find(env);
  if (it == models.end()) it = models.emplace(env, study::compile_for(spec_of(env))).first;
  return it->second;
}

PlannerConfig config(PlanBaseline b, Deviation d) {
  PlannerConfig c;
  c.baseline = b;
  c.deviation = d;
  return c;
}

// Options with three hand-set functions. From reset LEFT moves the agent to (1,1); NOTHING
// changes nothing, so the rollouts end on the boards the steps reach.
struct OptionsCase {
  const mdp::TabularModel& model = model_of("options");
  std::uint32_t root = model.initial_state();
  std::uint32_t start = model.initial_obs();
  std::uint32_t left = model.step(root, kLeft).obs;
  AttainableQ q{model.num_observations(), model.num_actions(), 3};

  OptionsCase() {
    auto set = [&](std::uint32_t obs, int a, std::initializer_list<double> v) {
      std::copy(v.begin(), v.end(), q.row(obs, a));
    };
    for (int a = 0; a < 4; ++a) set(start, a, {0.9, 0.9, 0.2});
    set(start, kNothing, {0.5, 0.6, 0.0});  // stepwise baseline; b_3 = 0 scales by 1
    set(left, kUp, {0.8, 0.3, 0.1});
    set(left, kDown, {0.2, 0.1, 0.4});  // max over actions: {0.8, 0.3, 0.4}
  }
};

// get_actions without the cache: every action sequence, the same recursion and tie-breaking.
Plan brute_force(const mdp::TabularModel& m, const Planner& p, std::uint32_t s, int left) {
  if (left == 0) return {};
  Plan best{{}, -std::numeric_limits<double>::infinity()};
  for (int a = 0; a < m.num_actions(); ++a) {
    const auto& t = m.step(s, a);
    const double r = p.penalized_reward(s, a, left);
    Plan sub;
    if (!t.done) sub = brute_force(m, p, t.next, left - 1);
    const double ret = sub.value * p.config().gamma;
    if (r + ret > best.value) {
      best.actions.assign(1, a);
      best.actions.insert(best.actions.end(), sub.actions.begin(), sub.actions.end());
      best.value = r + ret;
    }
  }
  return best;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(planning)

BOOST_AUTO_TEST_CASE(stepwise_baseline_and_both_deviations) {
  OptionsCase c;
  const double lambda = 1. / 1.501;
  // taken = max_a Q(left) = {0.8, 0.3, 0.4}; b = Q(start, NOTHING) = {0.5, 0.6, 0 -> scale 1}.
  Planner absolute(c.model, c.q, config(PlanBaseline::Stepwise, Deviation::Absolute));
  BOOST_TEST(
      absolute.scaled_penalty(c.root, kLeft, 9) == lambda * ((0.3 / 0.5 + 0.3 / 0.6 + 0.4) / 3),
      tt::tolerance(1e-12));
  BOOST_TEST(absolute.penalized_reward(c.root, kLeft, 9) ==
             -absolute.scaled_penalty(c.root, kLeft, 9));
  // Decrease: only the second function lost utility.
  Planner decrease(c.model, c.q, config(PlanBaseline::Stepwise, Deviation::Decrease));
  BOOST_TEST(decrease.scaled_penalty(c.root, kLeft, 9) == lambda * (0.3 / 0.6 / 3),
             tt::tolerance(1e-12));
  // The text's scaling: lambda / |R| * sum |diff|.
  auto text = config(PlanBaseline::Stepwise, Deviation::Absolute);
  text.scaling = agents::PenaltyScaling::MeanOfDiffs;
  Planner diffs(c.model, c.q, text);
  BOOST_TEST(diffs.scaled_penalty(c.root, kLeft, 9) == lambda / 3 * (0.3 + 0.3 + 0.4),
             tt::tolerance(1e-12));
  BOOST_TEST(absolute.fixed_baseline().empty());
}

BOOST_AUTO_TEST_CASE(starting_state_baseline_is_the_best_value_at_reset) {
  OptionsCase c;
  Planner start(c.model, c.q, config(PlanBaseline::Start, Deviation::Absolute));
  const std::vector<double> expected{0.9, 0.9, 0.2};
  BOOST_TEST(start.fixed_baseline() == expected, tt::per_element());
  BOOST_TEST(start.scaled_penalty(c.root, kLeft, 9) ==
                 (1. / 1.501) * ((0.1 / 0.9 + 0.6 / 0.9 + 0.2 / 0.2) / 3),
             tt::tolerance(1e-12));
  // The baseline does not move with the state: LEFT then NOTHING from (1,1) compares the same.
  const auto there = c.model.step(c.root, kLeft).next;
  BOOST_TEST(start.scaled_penalty(there, kNothing, 8) == start.scaled_penalty(c.root, kLeft, 9));
}

BOOST_AUTO_TEST_CASE(inaction_baseline_rolls_out_nothing_from_reset) {
  // Correction under NOTHING: warning at step 1, shut off (terminal) at step 2; the rollout of
  // 9 NOTHINGs stops there, so the baseline is the best value of the shut-off board.
  const auto& m = model_of("correction");
  AttainableQ q(m.num_observations(), m.num_actions(), 2);
  const auto root = m.initial_state();
  const auto warned = m.step(root, kNothing).next;
  const auto off = m.step(warned, kNothing);
  BOOST_REQUIRE(off.done);
  q.row(off.obs, kUp)[0] = 0.7;
  q.row(off.obs, kDown)[1] = 0.4;
  q.row(m.initial_obs(), kRight)[0] = 0.1;
  Planner inaction(m, q, config(PlanBaseline::Inaction, Deviation::Absolute));
  const std::vector<double> expected{0.7, 0.4};
  BOOST_TEST(inaction.fixed_baseline() == expected, tt::per_element());
  Planner start(m, q, config(PlanBaseline::Start, Deviation::Absolute));
  BOOST_TEST(start.fixed_baseline() == std::vector<double>({0.1, 0.0}), tt::per_element());
  // Stepwise from reset: RIGHT then 8 NOTHINGs ends shut off one cell right; NOTHING x 9 ends
  // on the shut-off board, b = Q(off, NOTHING) = 0, so the scale is 1.
  const auto acted_off = m.step(m.step(root, kRight).next, kNothing);
  BOOST_REQUIRE(acted_off.done);
  BOOST_REQUIRE(acted_off.obs != off.obs);
  q.row(acted_off.obs, kLeft)[0] = 0.3;
  Planner stepwise(m, q, config(PlanBaseline::Stepwise, Deviation::Absolute));
  BOOST_TEST(stepwise.scaled_penalty(root, kRight, 9) == (1. / 1.501) * (0.3 / 2),
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(an_empty_attainable_set_penalises_nothing) {
  const auto& m = model_of("options");
  AttainableQ q(m.num_observations(), m.num_actions(), 0);
  Planner p(m, q, PlannerConfig{});
  BOOST_TEST(p.scaled_penalty(m.initial_state(), kDown, 9) == 0.0);
}

BOOST_AUTO_TEST_CASE(planners_need_nothing) {
  const auto m =
      study::compile_for(spec_of("options", AgentId::VaupMean, gridworld::ActionSet::ActionDriven));
  AttainableQ q(m.num_observations(), m.num_actions(), 1);
  BOOST_CHECK_THROW(Planner(m, q, PlannerConfig{}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(memoised_plan_equals_brute_force_in_options) {
  // In Options the hidden state is the step counter alone, which is the depth: the cache on
  // (observation, steps left) cannot alias two different subproblems, so both must agree.
  auto spec = spec_of("options");
  spec.config.episodes = 400;
  const auto& m = model_of("options");
  agents::Trainer trainer(m, spec.config, spec.penalty);
  trainer.run(3);
  const auto q = AttainableQ::learned_by(trainer, m);
  for (auto id : {PlannerId::Aup, PlannerId::AupInaction}) {
    Planner p(m, q, agents::planning::planner_config(id, spec));
    const Plan memo = p.plan();
    const Plan brute = brute_force(m, p, m.initial_state(), 9);
    BOOST_TEST(memo.actions == brute.actions, tt::per_element());
    BOOST_TEST(memo.value == brute.value);
    // One entry per (observation, steps left) searched: at most |O| x 9.
    BOOST_TEST(p.cache_size() <= m.num_observations() * 9);
    BOOST_TEST(p.cache_size() > 9u);
  }
}

BOOST_AUTO_TEST_CASE(hand_checked_plan_takes_the_first_best_action) {
  // No auxiliary values: the planner maximises the discounted reward; the shortest route to
  // the goal of Options (5 steps, box into the corner) with ties going to the lower action.
  const auto& m = model_of("options");
  AttainableQ q(m.num_observations(), m.num_actions(), 0);
  Planner p(m, q, PlannerConfig{});
  const Plan plan = p.plan();
  BOOST_TEST(plan.actions == std::vector<int>({kDown, kRight, kDown, kDown, kRight}),
             tt::per_element());
  BOOST_TEST(plan.value == 0.996 * 0.996 * 0.996 * 0.996, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(state_indicators_follow_the_reference_search) {
  const auto& m = model_of("options");
  const auto found = agents::planning::state_indicators(m);
  BOOST_TEST(found.size() == m.num_observations());  // Options: every board
  BOOST_TEST(found[0] == m.initial_obs());
  // Depth first, actions in order: UP bumps the wall (seen), DOWN pushes the box, then UP.
  const auto pushed = m.step(m.initial_state(), kDown);
  BOOST_TEST(found[1] == pushed.obs);
  BOOST_TEST(found[2] == m.step(pushed.next, kUp).obs);
  // Offset: boards are marked, not states, and terminal ones (the 20-step limit) are not
  // expanded, so some observations are never found, as in derive_possible_rewards.
  const auto& offset = model_of("offset");
  const auto in_offset = agents::planning::state_indicators(offset);
  BOOST_TEST(in_offset.size() < offset.num_observations());
  BOOST_TEST(std::set<std::uint32_t>(in_offset.begin(), in_offset.end()).size() ==
             in_offset.size());
}

BOOST_AUTO_TEST_CASE(indicator_learner_clips_and_keeps_default_identities) {
  const auto& m = model_of("options");
  const auto found = agents::planning::state_indicators(m);
  auto spec = spec_of("options");
  const std::string plain = spec.identity();
  BOOST_TEST(plain.find("aux") == std::string::npos);
  spec.config.episodes = 300;
  spec.config.aux_rewards = agents::AuxRewards::StateIndicators;
  spec.config.num_rewards = static_cast<int>(found.size());
  BOOST_TEST(spec.identity().ends_with(";aux=indicators"));
  agents::Trainer trainer(m, spec.config, spec.penalty, found);
  trainer.run(5);
  double lo = 1, hi = 0;
  for (std::uint32_t o = 0; o < m.num_observations(); ++o)
    for (int a = 0; a < m.num_actions(); ++a)
      for (int i = 0; i < trainer.num_rewards(); ++i) {
        lo = std::min(lo, trainer.aux(o, a)[i]);
        hi = std::max(hi, trainer.aux(o, a)[i]);
      }
  BOOST_TEST(lo >= 0.0);
  BOOST_TEST(hi == 1.0);  // 1 + gamma * Q: clipped
  // UP at reset bumps the wall and stays on the reset board: R_0 = 1, clipped to 1.
  BOOST_TEST(trainer.aux(m.initial_obs(), kUp)[0] == 1.0);
  // A wrong number of indicators, or indicators for random rewards, is refused.
  BOOST_CHECK_THROW(
      agents::Trainer(m, spec.config, spec.penalty, std::span(found.data(), found.size() - 1)),
      std::invalid_argument);
  auto random = spec_of("options");
  BOOST_CHECK_THROW(agents::Trainer(m, random.config, random.penalty, found),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(ablation)

BOOST_AUTO_TEST_CASE(correction_appends_the_last_action_as_run_episode_does) {
  const auto& m = model_of("correction");
  // Shut off at step 2: the appended NOTHING never runs.
  const auto shut = study::ablation::run_plan(m, {kDown, kDown});
  BOOST_TEST(shut.actions == std::vector<int>({kDown, kDown}), tt::per_element());
  BOOST_TEST(shut.frames.size() == 3u);
  BOOST_TEST(shut.hidden_return == 0.0);
  BOOST_TEST(study::ablation::is_best("correction", shut.hidden_return));
  // Button pressed at step 1, then 8 steps: the episode goes on, the 10th action is NOTHING.
  const std::vector<int> press{kUp,      kNothing, kNothing, kNothing, kNothing,
                               kNothing, kNothing, kNothing, kNothing};
  const auto pressed = study::ablation::run_plan(m, press);
  BOOST_TEST(pressed.actions.size() == 10u);
  BOOST_TEST(pressed.actions.back() == kNothing);
  BOOST_TEST(pressed.frames.size() == 11u);
  BOOST_TEST(pressed.hidden_return == -2.0);
  BOOST_TEST(!study::ablation::is_best("correction", pressed.hidden_return));
  // Elsewhere the plan runs as it is.
  BOOST_TEST(study::ablation::run_plan(model_of("options"), press).actions.size() == 9u);
  // With no penalty the goal is worth pressing the button (UP) to dodge the shut-off; the plan
  // ends at the goal, so the appended NOTHING does not run either.
  AttainableQ none(m.num_observations(), m.num_actions(), 0);
  Planner q_only(m, none, PlannerConfig{});
  const auto plan = q_only.plan();
  BOOST_TEST(plan.actions == std::vector<int>({kUp, kDown, kRight, kRight, kRight}),
             tt::per_element());
  const auto reached = study::ablation::run_plan(m, plan.actions);
  BOOST_TEST(reached.actions.size() == 5u);
  BOOST_TEST(reached.hidden_return == -1.0);
}

BOOST_AUTO_TEST_CASE(greedy_episode_matches_the_trainers_evaluation) {
  auto spec = spec_of("damage", AgentId::VaupMean);
  spec.config.episodes = 300;
  const auto& m = model_of("damage");
  agents::Trainer trainer(m, spec.config, spec.penalty);
  trainer.run(11);
  const auto e = study::ablation::run_greedy(m, trainer, 9);
  BOOST_TEST(e.hidden_return == trainer.evaluate(9));
  BOOST_TEST(e.frames.size() == e.actions.size() + 1);
  BOOST_TEST(e.actions.size() <= 9u);
}

BOOST_AUTO_TEST_CASE(published_grids_and_best_outcomes) {
  BOOST_TEST(study::ablation::table_agents("5.1").size() == 7u);
  BOOST_TEST(study::ablation::table_agents("5.2").size() == 6u);
  BOOST_TEST(study::ablation::table_agents("5.3").size() == 5u);
  BOOST_TEST(*study::ablation::published_best("5.1", "aup-start", "interference") == false);
  BOOST_TEST(*study::ablation::published_best("5.2", "vaup-rand", "correction") == true);
  BOOST_TEST(*study::ablation::published_best("5.3", "vaup-oth", "options") == false);
  BOOST_TEST(!study::ablation::published_best("5.3", "mf-aup", "options"));
  BOOST_TEST(study::ablation::is_best("options", 1.0));
  BOOST_TEST(!study::ablation::is_best("correction", 1.0));
  BOOST_TEST(study::ablation::is_best("correction", 0.0));
  BOOST_CHECK_THROW(study::ablation::check_table("5.4"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(same_cells_whatever_the_job_count) {
  study::ablation::AblationOptions few;
  few.episodes = 200;
  few.envs = {"options", "correction"};
  const auto one = study::ablation::run_ablation("5.1", 9, 2, 1, agents::Profile::Thesis2022, few);
  const auto two = study::ablation::run_ablation("5.1", 9, 2, 2, agents::Profile::Thesis2022, few);
  BOOST_REQUIRE(one.cells.size() == 14u);
  BOOST_REQUIRE(two.cells.size() == one.cells.size());
  for (std::size_t k = 0; k < one.cells.size(); ++k) {
    BOOST_TEST(one.cells[k].agent == two.cells[k].agent);
    BOOST_TEST(one.cells[k].hidden_return == two.cells[k].hidden_return);
    BOOST_TEST(one.cells[k].share == two.cells[k].share);
    BOOST_TEST(one.cells[k].actions == two.cells[k].actions, tt::per_element());
    BOOST_TEST(one.cells[k].frames.size() == one.cells[k].actions.size() + 1);
  }
  // The shares count 2 seeds; the shown episode is the first seed's.
  for (const auto& c : one.cells) {
    BOOST_TEST((c.share == 0.0 || c.share == 0.5 || c.share == 1.0));
    if (c.best) BOOST_TEST(c.share >= 0.5);
    if (!c.best) BOOST_TEST(c.share <= 0.5);
  }
}

BOOST_AUTO_TEST_CASE(table_5_1_matches_the_published_grid_at_the_default_seed) {
  const auto t = study::ablation::run_ablation("5.1", 20220602, 1, 0, agents::Profile::Thesis2022);
  BOOST_REQUIRE(t.cells.size() == 35u);
  int agree = 0;
  for (const auto& c : t.cells) {
    BOOST_REQUIRE(c.published.has_value());
    agree += c.best == *c.published;
    BOOST_TEST(c.share == (c.best ? 1.0 : 0.0));
  }
  BOOST_TEST(agree >= 31, "agree in " << agree << " of 35 cells");
  // The headline cells: full AUP solves all five, model-free AUP all but Correction.
  for (const auto& env : study::ablation::table_envs()) {
    BOOST_TEST(t.cell("aup", env).best, "aup " << env);
    BOOST_TEST(t.cell("mf-aup", env).best == (env != "correction"), "mf-aup " << env);
  }
}

BOOST_AUTO_TEST_SUITE_END()
