#include "study/config/unit.hpp"

#include <fmt/format.h>

#include <sstream>

#include "agents/random.hpp"
#include "gridworld/registry.hpp"

namespace vaup::study {

std::filesystem::path UnitAddress::directory() const {
  // The set as one path component (its name has '/' and ':' beyond the thesis's two).
  return std::filesystem::path(section) / std::string(study_name(study)) /
         gridworld::action_set_file_name(action_set) / std::string(agents::agent_name(agent)) / env;
}

std::string UnitAddress::stem() const {
  return param ? fmt::format("{}-{:02}", param_name(*param), index) : std::string("defaults");
}

std::filesystem::path UnitAddress::file(std::string_view key) const {
  return directory() / fmt::format("{}-{}.json", stem(), key);
}

std::string UnitAddress::label(double value) const {
  const std::string setting =
      param ? fmt::format("{}[{}]={:.4g}", param_name(*param), index, value) : "defaults";
  return fmt::format("{} {} {} {} {} {}", section, study, action_set, agent, env, setting);
}

std::optional<UnitAddress> address_of_label(std::string_view label) {
  std::vector<std::string> w;
  std::istringstream in{std::string(label)};
  for (std::string word; in >> word;) w.push_back(word);
  if (w.size() != 6) return std::nullopt;
  UnitAddress a;
  a.section = w[0];
  a.env = w[4];
  const auto study = kStudyKinds.find(w[1]);
  const auto set = gridworld::kActionSets.find(w[2]);
  const auto agent = agents::kAgents.find(w[3]);
  if (!study || !set || !agent) return std::nullopt;
  a.study = *study;
  a.action_set = *set;
  a.agent = *agent;
  if (w[5] == "defaults") return a;
  const auto open = w[5].find('[');
  const auto close = w[5].find("]=");
  if (open == std::string::npos || close == std::string::npos || close < open + 2)
    return std::nullopt;
  a.param = kSweepParams.find(std::string_view(w[5]).substr(0, open));
  if (!a.param) return std::nullopt;
  const auto digits = w[5].substr(open + 1, close - open - 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6)
    return std::nullopt;
  a.index = std::stoi(digits);
  return a;
}

UnitAddress Unit::address() const {
  return {section, study, spec.action_set, spec.agent, spec.env, param, index};
}

std::string Unit::seed_identity() const {
  const std::string sweep =
      param ? fmt::format("{}[{}]", param_name(*param), index) : std::string("defaults");
  return fmt::format("{};study={};sweep={}", spec.identity(), study_name(study), sweep);
}

std::uint32_t Unit::reference_seed() const {
  return static_cast<std::uint32_t>(agents::trial_seed(seed, seed_identity(), 0));
}

std::string Unit::key() const {
  auto text =
      fmt::format("{};trials={};seed={};engine={}", seed_identity(), trials, seed, kEngineVersion);
  // Named only when not the default, so the default units keep their keys.
  if (rng != agents::RngKind::Vaup)
    text += fmt::format(";rng={};streams={}", agents::rng_name(rng), stream_mode_name(streams));
  if (rng != agents::RngKind::Vaup && streams == StreamMode::ForkedPool)
    text += fmt::format(";workers={}", pool_workers);
  return fmt::format("{:016x}", agents::fnv1a64(text));
}

std::filesystem::path Unit::relative_path() const {
  return address().file(key());
}

std::string Unit::label() const {
  return address().label(value);
}

namespace {

agents::TrainSpec base_spec(const SuiteConfig& c, const Section& sec, agents::AgentId agent,
                            const std::string& env) {
  const auto profile = sec.profile.value_or(c.profile);
  auto spec = agents::default_spec(env, *sec.action_set, agent, profile);
  const auto num_rewards = spec.config.num_rewards;  // 0 for Q-learning
  spec.config = c.protocol;
  spec.config.gamma = c.gamma;
  spec.config.episodes = c.episodes;
  spec.config.num_rewards = agent == agents::AgentId::QLearning ? num_rewards : c.num_rewards;
  spec.penalty.lambda = c.lambda_for(profile);
  for (const auto& [s, value] : sec.switches) agents::apply_switch(spec, s, value);
  // Only the agents they concern, so other agents of the section keep their keys.
  if (agent == agents::AgentId::VaupRandn) {
    if (sec.randn_k) spec.penalty.randn_k = *sec.randn_k;
    if (sec.randn_include_chosen) spec.penalty.randn_include_chosen = *sec.randn_include_chosen;
  }
  if (agent == agents::AgentId::VaupAdv && sec.adv_scale) spec.penalty.adv_scale = *sec.adv_scale;
  return spec;
}

}  // namespace

std::vector<Unit> plan_units(const SuiteConfig& c, const UnitFilter& filter) {
  std::vector<Unit> units;
  for (const auto& sec : c.sections) {
    if (filter.section && *filter.section != sec.id) continue;
    if (!sec.action_set) continue;
    auto add = [&](StudyKind kind, agents::AgentId agent, const std::string& env,
                   std::optional<SweepParam> param, int index, double value) {
      Unit u;
      u.section = sec.id;
      u.study = kind;
      u.spec = base_spec(c, sec, agent, env);
      u.param = param;
      u.index = index;
      u.value = value;
      u.trials = sec.trials.value_or(c.trials);
      u.seed = sec.seed.value_or(c.seed);
      u.rng = c.rng;
      u.streams = c.streams;
      u.pool_workers = c.streams == StreamMode::ForkedPool ? c.pool_workers : 0;
      if (param == SweepParam::Gamma) u.spec.config.gamma = value;
      if (param == SweepParam::Lambda) u.spec.penalty.lambda = value;
      if (param == SweepParam::NumRewards) u.spec.config.num_rewards = static_cast<int>(value);
      units.push_back(std::move(u));
    };
    bool lambda_sweep_has_default = false;
    for (double l : c.lambda_sweep) lambda_sweep_has_default |= l == c.lambda;
    for (const auto& env : sec.envs) {
      for (auto agent : sec.counts)
        for (const auto& [p, name] : kSweepParams) {
          const auto values = c.sweep(p);
          for (std::size_t i = 0; i < values.size(); ++i)
            add(StudyKind::Counts, agent, env, p, static_cast<int>(i), values[i]);
        }
      std::vector<agents::AgentId> perf = sec.performance;
      // Counts agents whose lambda sweep misses the default need a unit of their own.
      if (!lambda_sweep_has_default) perf.insert(perf.end(), sec.counts.begin(), sec.counts.end());
      for (auto agent : perf) add(StudyKind::Performance, agent, env, std::nullopt, -1, 0);
    }
  }
  if (!filter.only) return units;
  // --only keeps a study's units, and for performance also the sweep units its curves come from.
  std::vector<Unit> kept;
  for (auto& u : units) {
    const bool curve_source = u.param == SweepParam::Lambda && u.value == c.lambda;
    if (u.study == *filter.only || (*filter.only == StudyKind::Performance && curve_source))
      kept.push_back(std::move(u));
  }
  return kept;
}

const Unit* performance_source(const std::vector<Unit>& units, const std::string& section,
                               gridworld::ActionSet set, agents::AgentId agent,
                               const std::string& env, const SuiteConfig& config) {
  const Unit* fallback = nullptr;
  for (const auto& u : units) {
    if (u.section != section || u.spec.action_set != set || u.spec.agent != agent ||
        u.spec.env != env)
      continue;
    if (u.study == StudyKind::Counts && u.param == SweepParam::Lambda && u.value == config.lambda)
      return &u;
    if (u.study == StudyKind::Performance) fallback = &u;
  }
  return fallback;
}

}  // namespace vaup::study
