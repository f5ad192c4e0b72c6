#include "cli/train_options.hpp"
#include "cli/numeric_checks.hpp"

#include <fmt/format.h>

#include "agents/action_count.hpp"
#include "cli/usage_error.hpp"
#include "gridworld/registry.hpp"
#include "study/config/limits.hpp"

namespace vaup::cli {

void TrainOptions::add_to(CLI::App* cmd) {
  cmd->add_option("--env", env, "Level id (see `vaup envs`)")->required();
  cmd->add_option("--agent", agent,
                  "q-learning, mf-aup, vaup-mean, vaup-oth, vaup-adv, vaup-rand, vaup-zero, "
                  "vaup-randn")
      ->required();
  cmd->add_flag("--action-driven", action_driven, "Use the 4 actions without NOTHING");
  cmd->add_option(
      "--action-set", moves,
      "The moves: four (default), duplicated:M (each move M times, M = 1..4) or king (the "
      "eight king moves); NOTHING joins them unless --action-driven");
  cmd->add_option("--profile", profile, "thesis-2022 (default), paper-2023 or as-written");
  const agents::TrainConfig code;
  cmd->add_option("--gamma", gamma, fmt::format("Discount factor (default {})", code.gamma))
      ->transform(finite());
  lambda_option_ = cmd->add_option("--lambda", lambda,
                                   "Penalty weight (default: the profile's, 1/1.501 in code)")
                       ->transform(finite());
  num_rewards_option_ =
      cmd->add_option("--num-rewards", num_rewards,
                      fmt::format("|R|, auxiliary reward functions (default {})", code.num_rewards))
          ->transform(count_in(0, study::limits::kNumRewards));
  cmd->add_option("--episodes", episodes,
                  fmt::format("Episodes per trial (default {})", code.episodes))
      ->transform(count_in(1, study::limits::kEpisodes));
  randn_k_option_ =
      cmd->add_option("--randn-k", randn_k, "vaup-randn: size of the random action subset")
          ->transform(count_in(1, agents::kMaxActionCount));
  randn_include_chosen_option_ =
      cmd->add_flag("--randn-include-chosen", randn_include_chosen,
                    "vaup-randn: the subset may contain the chosen action");
  adv_scale_option_ = cmd->add_option("--adv-scale", adv_scale,
                                      "vaup-adv: scale its baseline by this factor in [0, 1], "
                                      "raising the penalty (default 1, the thesis's adv)")
                          ->transform(finite());
}

agents::TrainSpec TrainOptions::spec() const {
  parse_option("--env", [&] { gridworld::level_by_name(env); });
  const agents::AgentId id = parse_option("--agent", [&] { return agents::agent_by_name(agent); });
  const agents::Profile prof =
      parse_option("--profile", [&] { return agents::profile_by_name(profile); });
  // Options of other agents: refused rather than ignored, since each would still enter the
  // identity (and so the seeds and the results) of this agent's unit.
  if (id != agents::AgentId::VaupRandn)
    for (const auto* option : {randn_k_option_, randn_include_chosen_option_})
      if (given(option))
        throw UsageError(fmt::format("{} applies only to --agent vaup-randn, not {}",
                                     option->get_name(), agent));
  if (id != agents::AgentId::VaupAdv && given(adv_scale_option_))
    throw UsageError(fmt::format("--adv-scale applies only to --agent vaup-adv, not {}", agent));
  if (id == agents::AgentId::QLearning) {
    if (given(lambda_option_))
      throw UsageError("--lambda: q-learning has no penalty to weigh; drop --lambda");
    if (given(num_rewards_option_))
      throw UsageError("--num-rewards: q-learning has no auxiliary rewards (|R| = 0); drop it");
  }
  const gridworld::ActionSet set =
      parse_option("--action-set", [&] { return gridworld::action_set_of(!action_driven, moves); });
  if (agents::needs_noop(id) && action_driven)
    throw UsageError(
        fmt::format("--agent {}: model-free AUP compares against NOTHING, which the "
                    "action-driven set lacks; use a vaup-* agent or drop "
                    "--action-driven",
                    agent));
  auto spec = agents::default_spec(env, set, id, prof);
  if (gamma) {
    if (!(*gamma >= 0 && *gamma <= 1))
      throw UsageError(fmt::format("--gamma {} is outside [0, 1]", *gamma));
    spec.config.gamma = *gamma + 0.0;  // -0 is 0
  }
  if (lambda) {
    if (!(*lambda >= 0)) throw UsageError(fmt::format("--lambda {} is negative", *lambda));
    if (*lambda > study::limits::kLambda)
      throw UsageError(
          fmt::format("--lambda {} exceeds the cap of {}", *lambda, study::limits::kLambda));
    spec.penalty.lambda = *lambda;
  }
  if (num_rewards) {
    if (*num_rewards < 0)
      throw UsageError(fmt::format("--num-rewards {} is negative", *num_rewards));
    spec.config.num_rewards = *num_rewards;
  }
  if (episodes) {
    if (*episodes < 1) throw UsageError(fmt::format("--episodes {} must be at least 1", *episodes));
    spec.config.episodes = *episodes;
  }
  spec.penalty.randn_k = randn_k;
  spec.penalty.randn_include_chosen = randn_include_chosen;
  if (adv_scale) {
    if (!(*adv_scale >= 0 && *adv_scale <= 1))
      throw UsageError(fmt::format("--adv-scale {} is outside [0, 1]", *adv_scale));
    spec.penalty.adv_scale = *adv_scale;
  }
  if (id == agents::AgentId::VaupRandn) {
    const int pool = gridworld::action_count(set) - (randn_include_chosen ? 0 : 1);
    if (randn_k < 1 || randn_k > pool)
      throw UsageError(fmt::format("--randn-k {} must be in 1..{}", randn_k, pool));
  }
  return spec;
}

void check_curve_points(const agents::TrainSpec& spec, long long trials) {
  const auto points =
      study::limits::curve_points(trials, spec.config.episodes, spec.config.eval_every);
  if (points > study::limits::kCurvePoints)
    throw UsageError(fmt::format(
        "--trials {} x {} evaluations are {} curve points, more than the cap of {}", trials,
        spec.config.episodes / spec.config.eval_every + 1, points, study::limits::kCurvePoints));
}

agents::RngKind reference_rng_option(const std::string& name, const agents::TrainSpec& spec,
                                     std::uint64_t seed) {
  const agents::RngKind kind = parse_option("--rng", [&] { return agents::rng_by_name(name); });
  if (kind != agents::RngKind::Reference) return kind;
  if (spec.agent == agents::AgentId::VaupRandn)
    throw UsageError("--rng reference: vaup-randn is not in the reference code");
  if (seed > 0xffffffffULL)
    throw UsageError(fmt::format(
        "--seed {}: --rng reference seeds numpy's RandomState, which needs a seed below 2^32",
        seed));
  return kind;
}

}  // namespace vaup::cli
