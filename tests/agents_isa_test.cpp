// The AVX2 training loops (four doubles a lane group) and the portable ones (two) give the same
// bits: every Q and Q_i value, every evaluation return, for every action count, |R| (lane
// tails of every length, the > 128 halving sums), baseline, profile and random stream.
#include <boost/test/unit_test.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "agents/isa.hpp"
#include "agents/planning/state_indicators.hpp"
#include "agents/trainer.hpp"
#include "study/trials/trial_batch.hpp"

using namespace vaup;
using agents::Isa;

namespace {
struct Learned {
  std::vector<float> performance;
  std::uint64_t steps = 0;
  std::vector<double> q, aux;
};

Learned learn(Isa isa, const mdp::TabularModel& model, const agents::TrainSpec& spec,
              const std::vector<std::uint32_t>& indicators, bool reference_rng) {
  agents::set_isa(isa);
  agents::Trainer trainer(model, spec.config, spec.penalty, indicators);
  Learned out;
  // Two trials in turn, so the second starts from the tables and streams the first left.
  agents::ReferenceStreams streams(7);
  for (int trial = 0; trial < 2; ++trial) {
    const auto r = reference_rng ? trainer.run(streams) : trainer.run(std::uint64_t{11} + trial);
    out.performance.insert(out.performance.end(), r.performance.begin(), r.performance.end());
    out.steps += r.steps;
  }
  const int nA = model.num_actions();
  for (std::uint32_t obs = 0; obs < model.num_observations(); ++obs)
    for (int a = 0; a < nA; ++a) {
      out.q.push_back(trainer.q(obs, a));
      const double* row = trainer.aux(obs, a);
      out.aux.insert(out.aux.end(), row, row + trainer.num_rewards());
    }
  return out;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// The two paths' runs took the same steps and learned the same bits.
void check_same_learning(const Learned& portable, const Learned& avx2, const std::string& what) {
  BOOST_TEST(portable.steps == avx2.steps, what);
  BOOST_TEST(same_bits(portable.performance, avx2.performance), what);
  BOOST_TEST(same_bits(portable.q, avx2.q), what);
  BOOST_TEST(same_bits(portable.aux, avx2.aux), what);
}
}  // namespace

BOOST_AUTO_TEST_SUITE(isa)

BOOST_AUTO_TEST_CASE(forcing_the_portable_path_is_honoured) {
  BOOST_TEST((agents::set_isa(Isa::Portable) == Isa::Portable));
  BOOST_TEST((agents::active_isa() == Isa::Portable));
  const Isa avx2 = agents::set_isa(Isa::Avx2);
  BOOST_TEST((avx2 == (agents::cpu_has_avx2() ? Isa::Avx2 : Isa::Portable)));
}

// Needs an AVX2 CPU (without one both runs would take the portable path and compare it with
// itself): disabled in the suite's own run, and run by name as ctest's agents_isa_avx2, which
// is skipped on a CPU without AVX2.
BOOST_AUTO_TEST_CASE(avx2_and_portable_loops_give_the_same_bits, *boost::unit_test::disabled()) {
  BOOST_TEST_REQUIRE(agents::cpu_has_avx2(), "an AVX2 CPU");
  const Isa before = agents::active_isa();
  int compared = 0;
  for (const char* env : {"options", "damage"}) {
    for (auto set : {gridworld::ActionSet::Noop, gridworld::ActionSet::ActionDriven}) {
      for (const auto& agent : agents::kAgents) {
        if (set == gridworld::ActionSet::ActionDriven && agents::needs_noop(agent.id)) continue;
        for (auto profile : {agents::Profile::Thesis2022, agents::Profile::Paper2023,
                             agents::Profile::AsWritten}) {
          for (int nR : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 16, 17, 30, 129, 131}) {
            if (agent.id == agents::AgentId::QLearning && nR > 0) continue;
            auto spec = agents::default_spec(env, set, agent.id, profile);
            spec.config.num_rewards = nR;
            spec.config.episodes = 30;
            const auto model = study::compile_for(spec);
            const bool reference = agent.id != agents::AgentId::VaupRandn && nR % 2 == 1;
            const auto portable = learn(Isa::Portable, model, spec, {}, reference);
            const auto avx2 = learn(Isa::Avx2, model, spec, {}, reference);
            const std::string what = std::string(env) + " " +
                                     std::string(gridworld::action_set_name(set)) + " " +
                                     std::string(agent.name) + " |R| " + std::to_string(nR);
            BOOST_TEST(portable.steps > 0);
            check_same_learning(portable, avx2, what);
            ++compared;
          }
        }
      }
    }
  }
  BOOST_TEST(compared > 500);
  agents::set_isa(before);
}

// Needs an AVX2 CPU, as the case above (run by name as ctest's agents_isa_avx2).
BOOST_AUTO_TEST_CASE(larger_action_sets_give_the_same_bits_on_both_paths,
                     *boost::unit_test::disabled()) {
  BOOST_TEST_REQUIRE(agents::cpu_has_avx2(), "an AVX2 CPU");
  // Every action count of the larger sets (8, 9, 12, 13, 16, 17): each instantiates its own
  // training loop (agents/action_count.hpp). Both random streams, |R| with and without lane
  // tails and past the > 128 halving sums.
  const Isa before = agents::active_isa();
  int compared = 0;
  for (const auto& [set, set_name] : gridworld::kActionSets) {
    if (set.is_thesis_set()) continue;
    for (const auto& agent : agents::kAgents) {
      if (!gridworld::has_noop(set) && agents::needs_noop(agent.id)) continue;
      for (auto profile : {agents::Profile::Thesis2022, agents::Profile::Paper2023}) {
        for (int nR : {0, 3, 30, 131}) {
          if ((agent.id == agents::AgentId::QLearning) != (nR == 0)) continue;
          auto spec = agents::default_spec("options", set, agent.id, profile);
          spec.config.num_rewards = nR;
          spec.config.episodes = 20;
          if (agent.id == agents::AgentId::VaupRandn) spec.penalty.randn_k = 7;
          const auto model = study::compile_for(spec);
          BOOST_TEST_REQUIRE(model.num_actions() == gridworld::action_count(set));
          const bool reference = agent.id != agents::AgentId::VaupRandn && nR % 2 == 1;
          const auto portable = learn(Isa::Portable, model, spec, {}, reference);
          const auto avx2 = learn(Isa::Avx2, model, spec, {}, reference);
          const std::string what =
              std::string(set_name) + " " + std::string(agent.name) + " |R| " + std::to_string(nR);
          BOOST_TEST(portable.steps > 0);
          check_same_learning(portable, avx2, what);
          ++compared;
        }
      }
    }
  }
  BOOST_TEST(compared > 200);
  agents::set_isa(before);
}

// Needs an AVX2 CPU, as the cases above (run by name as ctest's agents_isa_avx2).
BOOST_AUTO_TEST_CASE(state_indicator_clipping_is_the_same_on_both_paths,
                     *boost::unit_test::disabled()) {
  BOOST_TEST_REQUIRE(agents::cpu_has_avx2(), "an AVX2 CPU");
  const Isa before = agents::active_isa();
  for (auto set : {gridworld::ActionSet::Noop, gridworld::ActionSet::ActionDriven}) {
    auto spec =
        agents::default_spec("options", set, agents::AgentId::MfAup, agents::Profile::Thesis2022);
    if (set == gridworld::ActionSet::ActionDriven)
      spec = agents::default_spec("options", set, agents::AgentId::VaupMean,
                                  agents::Profile::Thesis2022);
    spec.config.episodes = 60;
    spec.config.aux_rewards = agents::AuxRewards::StateIndicators;
    const auto model = study::compile_for(spec);
    const auto indicators = agents::planning::state_indicators(model);
    spec.config.num_rewards = static_cast<int>(indicators.size());
    const auto portable = learn(Isa::Portable, model, spec, indicators, true);
    const auto avx2 = learn(Isa::Avx2, model, spec, indicators, true);
    check_same_learning(portable, avx2, std::string(gridworld::action_set_name(set)));
  }
  agents::set_isa(before);
}

BOOST_AUTO_TEST_SUITE_END()
