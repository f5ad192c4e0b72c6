#include "study/trials/forked_pool.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "agents/random.hpp"
#include "gridworld/action.hpp"

namespace vaup::study {

int py27_game_position(std::string_view env) {
  // charts.py's keys box, dog, survival, conveyor, sushi are these levels; Python 2.7 lists
  // them as box, survival, sushi, dog, conveyor.
  constexpr std::string_view kOrder[] = {"options", "correction", "interference", "damage",
                                         "offset"};
  for (int k = 0; k < 5; ++k)
    if (kOrder[k] == env) return k;
  throw std::invalid_argument(fmt::format("level '{}' is not one of charts.py's games", env));
}

int pool_chunksize(int tasks, int workers) {
  const int per = 4 * workers;
  return tasks / per + (tasks % per != 0 ? 1 : 0);
}

std::vector<PoolChain> forked_pool_chains(const std::vector<Unit>& units) {
  std::map<std::string, std::vector<const Unit*>> pools;
  for (const auto& u : units) {
    if (u.rng != agents::RngKind::Reference || u.streams != StreamMode::ForkedPool ||
        u.study != StudyKind::Counts || !u.param)
      continue;
    pools[fmt::format("{} {} {} {}", u.section, gridworld::action_set_name(u.spec.action_set),
                      agents::agent_name(u.spec.agent), param_name(*u.param))]
        .push_back(&u);
  }
  std::vector<PoolChain> chains;
  for (auto& [pool, tasks] : pools) {
    std::stable_sort(tasks.begin(), tasks.end(), [](const Unit* a, const Unit* b) {
      const int ga = py27_game_position(a->spec.env), gb = py27_game_position(b->spec.env);
      return ga != gb ? ga < gb : a->index < b->index;
    });
    const int workers = tasks.front()->pool_workers;
    const int n = static_cast<int>(tasks.size());
    const int chunk = std::max(1, pool_chunksize(n, workers));
    std::vector<PoolChain> by_worker(static_cast<std::size_t>(workers));
    for (int t = 0; t < n; ++t) {
      const int worker = (t / chunk) % workers;
      by_worker[static_cast<std::size_t>(worker)].tasks.push_back(
          tasks[static_cast<std::size_t>(t)]);
    }
    for (int w = 0; w < workers; ++w) {
      auto& c = by_worker[static_cast<std::size_t>(w)];
      if (c.tasks.empty()) continue;
      c.pool = pool;
      c.worker = w;
      chains.push_back(std::move(c));
    }
  }
  return chains;
}

std::uint32_t worker_python_seed(std::uint64_t master, const std::string& pool, int worker) {
  return static_cast<std::uint32_t>(
      agents::trial_seed(master, "forked-pool python " + pool, static_cast<std::uint64_t>(worker)));
}

}  // namespace vaup::study
