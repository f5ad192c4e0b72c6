#include "agents/train_spec.hpp"

#include <fmt/format.h>

namespace vaup::agents {

TrainSpec default_spec(std::string env, gridworld::ActionSet actions, AgentId agent,
                       Profile profile) {
  const ProfileRules& rules = rules_of(profile);
  TrainSpec spec;
  spec.env = std::move(env);
  spec.action_set = actions;
  spec.agent = agent;
  spec.profile = profile;
  spec.step_limit = rules.step_limit;
  spec.penalty.baseline = baseline_of(agent);
  spec.penalty.lambda = rules.default_lambda;
  spec.penalty.adv = rules.adv;
  spec.penalty.adv_epsilon = rules.adv_epsilon;
  spec.penalty.rand = rules.rand;
  spec.penalty.scaling = rules.scaling;
  if (agent == AgentId::QLearning) spec.config.num_rewards = 0;
  return spec;
}

std::string TrainSpec::identity() const {
  const auto& c = config;
  const auto& p = penalty;
  // Doubles with 17 significant digits round-trip exactly.
  if (agent == AgentId::QLearning)
    // Q-learning has no auxiliary rewards and no penalty: |R|, lambda, the penalty's code
    // versions and randn never reach it, so they are not named: a
    // Q-learning unit is the same whatever they are set to.
    return fmt::format(
        "env={};actions={};agent={};profile={};gamma={:.17g};episodes={};explore={:.17g};"
        "exploit={:.17g};after={:.17g};eval={}x{};limit={}",
        env, gridworld::action_set_name(action_set), agent_name(agent), rules_of(profile).name,
        c.gamma, c.episodes, c.explore_greedy_probability, c.exploit_greedy_probability,
        c.exploit_after, c.eval_every, c.eval_steps, step_limit);
  return fmt::format(
      "env={};actions={};agent={};profile={};gamma={:.17g};lambda={:.17g};rewards={};"
      "episodes={};explore={:.17g};exploit={:.17g};after={:.17g};eval={}x{};limit={};"
      "adv={};adveps={};rand={};scaling={};randn={}{}{}{}",
      env, gridworld::action_set_name(action_set), agent_name(agent), rules_of(profile).name,
      c.gamma, p.lambda, c.num_rewards, c.episodes, c.explore_greedy_probability,
      c.exploit_greedy_probability, c.exploit_after, c.eval_every, c.eval_steps, step_limit,
      static_cast<int>(p.adv), static_cast<int>(p.adv_epsilon), static_cast<int>(p.rand),
      static_cast<int>(p.scaling), p.randn_k, p.randn_include_chosen ? "+a" : "",
      // Named only when set, so the default identities (and their seeds) stay as they were.
      c.aux_rewards == AuxRewards::StateIndicators ? ";aux=indicators" : "",
      p.adv_scale != 1 ? fmt::format(";advscale={:.17g}", p.adv_scale) : std::string());
}

}  // namespace vaup::agents
