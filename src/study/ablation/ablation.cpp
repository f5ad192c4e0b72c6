#include "study/ablation/ablation.hpp"

#include <fmt/core.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <span>
#include <stdexcept>

#include "agents/planning/attainable_q.hpp"
#include "agents/planning/planner_id.hpp"
#include "agents/planning/state_indicators.hpp"
#include "agents/random.hpp"
#include "agents/trainer.hpp"
#include "gridworld/registry.hpp"
#include "study/ablation/episode.hpp"
#include "study/ablation/published.hpp"
#include "study/trials/trial_batch.hpp"

namespace vaup::study::ablation {

namespace {

using agents::AgentId;
using agents::planning::PlannerId;

// One learner trained per level and seed, and the rows its trial feeds: its own greedy episode
// and/or the planners that reuse its auxiliary Q-values (ablation.py's run_agents).
struct Group {
  std::string name;  // the learner's agent id, which seeds its trial
  AgentId learner = AgentId::MfAup;
  bool indicators = false;  // relative reachability's state-indicator set
  struct Output {
    std::size_t row;
    std::optional<PlannerId> planner;  // nullopt: the learner's own greedy episode
  };
  std::vector<Output> outputs;
};

std::vector<Group> groups_of(const std::vector<std::string>& rows) {
  std::vector<Group> groups;
  auto group = [&](const std::string& name, AgentId learner, bool indicators) -> Group& {
    for (auto& g : groups)
      if (g.name == name) return g;
    groups.push_back(Group{name, learner, indicators, {}});
    return groups.back();
  };
  for (std::size_t row = 0; row < rows.size(); ++row) {
    if (auto planner = agents::planning::find_planner(rows[row])) {
      if (agents::planning::uses_state_indicators(*planner))
        group("relative-reachability", AgentId::MfAup, true).outputs.push_back({row, planner});
      else
        group("mf-aup", AgentId::MfAup, false).outputs.push_back({row, planner});
    } else {
      const AgentId id = agents::agent_by_name(rows[row]);
      group(rows[row], id, false).outputs.push_back({row, std::nullopt});
    }
  }
  return groups;
}

// What every trial at one level shares: the model, the indicator set and each group's spec.
struct LevelSetup {
  std::optional<mdp::TabularModel> model;
  std::vector<std::uint32_t> indicators;
  std::vector<agents::TrainSpec> specs;  // by group
  std::vector<std::string> identities;   // by group
};

}  // namespace

const AblationCell& AblationTable::cell(std::string_view agent, std::string_view env) const {
  for (const auto& c : cells)
    if (c.agent == agent && c.env == env) return c;
  throw std::out_of_range(fmt::format("table {} has no cell {} / {}", table, agent, env));
}

AblationTable run_ablation(std::string_view table, std::uint64_t seed, int seeds, int jobs,
                           agents::Profile profile, const AblationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_table(table);
  if (seeds < 1) throw std::invalid_argument(fmt::format("seeds {} must be at least 1", seeds));
  if (options.episodes < 0) throw std::invalid_argument("episodes must not be negative");

  AblationTable out;
  out.table = std::string(table);
  out.action_set = table == "5.3" ? gridworld::ActionSet::ActionDriven : gridworld::ActionSet::Noop;
  out.profile = profile;
  out.seed = seed;
  out.seeds = seeds;
  out.rng = options.rng;
  if (options.rng == agents::RngKind::Reference &&
      seed + static_cast<std::uint64_t>(seeds) - 1 > 0xffffffffULL)
    throw std::invalid_argument("seeds of the reference streams must be below 2^32");
  out.agents = table_agents(table);
  out.envs = options.envs.empty() ? table_envs() : options.envs;
  for (const auto& env : out.envs) gridworld::level_by_name(env);  // throws for a bad id

  const std::vector<Group> groups = groups_of(out.agents);
  std::vector<LevelSetup> levels(out.envs.size());
  for (std::size_t e = 0; e < levels.size(); ++e) {
    LevelSetup& level = levels[e];
    for (const auto& g : groups) {
      auto spec = agents::default_spec(out.envs[e], out.action_set, g.learner, profile);
      if (options.episodes > 0) spec.config.episodes = options.episodes;
      if (!level.model) level.model.emplace(compile_for(spec));
      if (g.indicators) {
        if (level.indicators.empty())
          level.indicators = agents::planning::state_indicators(*level.model);
        spec.config.aux_rewards = agents::AuxRewards::StateIndicators;
        spec.config.num_rewards = static_cast<int>(level.indicators.size());
      }
      level.identities.push_back(
          fmt::format("ablation={};unit={};{}", table, g.name, spec.identity()));
      level.specs.push_back(std::move(spec));
    }
  }
  out.episodes = levels.front().specs.front().config.episodes;

  // Every (level, group, seed) trains once; its slots are its own, so the order is free.
  const std::size_t nE = out.envs.size(), nG = groups.size(), nS = static_cast<std::size_t>(seeds);
  const std::size_t nRows = out.agents.size();
  std::vector<std::uint8_t> best(nRows * nE * nS, 0);  // [row][env][seed]
  std::vector<Episode> first(nRows * nE);              // the episode at the master seed
  auto task = [&](std::size_t t) {
    const std::size_t e = t / (nG * nS), g = t / nS % nG, k = t % nS;
    const LevelSetup& level = levels[e];
    const mdp::TabularModel& model = *level.model;
    const agents::TrainSpec& spec = level.specs[g];
    std::span<const std::uint32_t> indicators;
    if (groups[g].indicators) indicators = level.indicators;
    agents::Trainer trainer(model, spec.config, spec.penalty, indicators);
    if (options.rng == agents::RngKind::Reference) {
      agents::ReferenceStreams streams(seed + k);
      trainer.run(streams);
    } else {
      trainer.run(agents::trial_seed(seed + k, level.identities[g], 0));
    }
    std::optional<agents::planning::AttainableQ> q;
    for (const auto& o : groups[g].outputs) {
      Episode episode;
      if (o.planner) {
        if (!q) q.emplace(agents::planning::AttainableQ::learned_by(trainer, model));
        agents::planning::Planner planner(model, *q,
                                          agents::planning::planner_config(*o.planner, spec));
        const auto plan = planner.plan().actions;
        episode = run_plan(model, plan);
        // As run_episode returns them: the whole plan, executed or not.
        if (options.rng == agents::RngKind::Reference)
          episode.actions = run_episode_actions(model, plan);
      } else {
        episode = run_greedy(model, trainer, spec.config.eval_steps);
      }
      best[(o.row * nE + e) * nS + k] = is_best(out.envs[e], episode.hidden_return) ? 1 : 0;
      if (k == 0) first[o.row * nE + e] = std::move(episode);
    }
  };
  tbb::task_arena arena(jobs > 0 ? jobs : tbb::task_arena::automatic);
  arena.execute(
      [&] { tbb::parallel_for(std::size_t{0}, nE * nG * nS, [&](std::size_t t) { task(t); }); });

  for (std::size_t row = 0; row < nRows; ++row) {
    for (std::size_t e = 0; e < nE; ++e) {
      AblationCell c;
      c.agent = out.agents[row];
      c.env = out.envs[e];
      Episode& episode = first[row * nE + e];
      c.hidden_return = episode.hidden_return;
      c.best = is_best(c.env, c.hidden_return);
      c.actions = std::move(episode.actions);
      c.frames = std::move(episode.frames);
      int hits = 0;
      for (std::size_t k = 0; k < nS; ++k) hits += best[(row * nE + e) * nS + k];
      c.share = static_cast<double>(hits) / static_cast<double>(nS);
      c.published = published_best(table, c.agent, c.env);
      out.cells.push_back(std::move(c));
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace vaup::study::ablation
