#include "study/ablation/trial_exact.hpp"

#include <fmt/format.h>

#include <bit>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "agents/outcome.hpp"
#include "agents/reference_random.hpp"
#include "study/ablation/ablation.hpp"
#include "study/trials/trial_batch.hpp"

namespace vaup::study {

namespace {

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TrialExactCheck check_trainer_fixture(const nlohmann::json& ref, std::string name) {
  TrialExactCheck c;
  c.name = std::move(name);
  c.kind = "trainer";
  const auto set = ref.at("action_set") == "action-driven" ? gridworld::ActionSet::ActionDriven
                                                           : gridworld::ActionSet::Noop;
  const auto env = ref.at("env").get<std::string>(), agent = ref.at("agent").get<std::string>();
  auto spec = agents::default_spec(env, set, agents::agent_by_name(agent),
                                   agents::profile_by_name(ref.at("profile").get<std::string>()));
  spec.config.episodes = ref.at("episodes");
  const int trials = ref.at("trials");
  c.what = fmt::format("{} {} {} {} {}x{} seed {}", ref.at("profile").get<std::string>(),
                       ref.at("action_set").get<std::string>(), ref.at("agent").get<std::string>(),
                       ref.at("env").get<std::string>(), trials, spec.config.episodes,
                       ref.at("seed").get<std::uint64_t>());
  c.reference_seconds = ref.value("seconds", 0.0);
  const auto model = compile_for(spec);
  agents::ReferenceStreams streams(ref.at("seed").get<std::uint64_t>());
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_reference_trials(model, spec, trials, streams);
  c.vaup_seconds = seconds_since(start);
  const auto& curves = ref.at("trial_curves");
  if (curves.size() != r.trials.size()) throw std::runtime_error("trial count differs");
  for (std::size_t t = 0; t < curves.size(); ++t) {
    const auto want = curves[t].get<std::vector<double>>();
    const auto& got = r.trials[t].performance;
    c.curve_values += static_cast<long>(want.size());
    if (got.size() != want.size()) {
      c.curve_values_differing += static_cast<long>(want.size());
      continue;
    }
    for (std::size_t k = 0; k < want.size(); ++k)
      c.curve_values_differing += bits(got[k]) != bits(want[k]);
  }
  const auto want_q = ref.at("q_sorted_nonzero").get<std::vector<double>>();
  c.q_values = static_cast<long>(want_q.size());
  c.q_count_matches = want_q.size() == r.q_sorted_nonzero.size();
  for (std::size_t k = 0; k < want_q.size() && k < r.q_sorted_nonzero.size(); ++k)
    c.q_values_differing += bits(want_q[k]) != bits(r.q_sorted_nonzero[k]);
  for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
    c.tallies_match &= ref.at("tallies").at(std::string(agents::kOutcomeKeys[k])).get<int>() ==
                       r.tallies.counts[k];
  return c;
}

TrialExactCheck check_planner_fixture(const nlohmann::json& ref, std::string name) {
  TrialExactCheck c;
  c.name = std::move(name);
  c.kind = "planner";
  const std::string agent = ref.at("agent"), env = ref.at("env");
  const auto seed = ref.at("seed").get<std::uint64_t>();
  ablation::AblationOptions options;
  options.episodes = ref.at("episodes");
  options.envs = {env};
  options.rng = agents::RngKind::Reference;
  c.what = fmt::format("thesis-2022 noop {} {} Table 5.1, learner 1x{} seed {}", agent, env,
                       options.episodes, seed);
  c.reference_seconds = ref.value("seconds", 0.0);
  const auto start = std::chrono::steady_clock::now();
  const auto t = ablation::run_ablation("5.1", seed, 1, 1, agents::Profile::Thesis2022, options);
  c.vaup_seconds = seconds_since(start);
  const auto& cell = t.cell(agent, env);
  c.plan_matches = cell.actions == ref.at("actions").get<std::vector<int>>() &&
                   bits(cell.hidden_return) == bits(ref.at("hidden_return").get<double>());
  return c;
}

std::vector<TrialExactCheck> check_fixtures(const std::vector<std::filesystem::path>& files) {
  std::vector<TrialExactCheck> out;
  for (const auto& path : files) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot be read: " + std::strerror(errno));
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw std::runtime_error(path.string() + ": " + e.what());
    }
    const std::string name = path.filename().string();
    if (j.contains("runs")) {
      int k = 0;
      for (const auto& run : j.at("runs"))
        out.push_back(check_planner_fixture(run, fmt::format("{}[{}]", name, k++)));
    } else if (j.contains("trial_curves")) {
      out.push_back(check_trainer_fixture(j, name));
    } else {
      out.push_back(check_planner_fixture(j, name));
    }
  }
  return out;
}

}  // namespace vaup::study
