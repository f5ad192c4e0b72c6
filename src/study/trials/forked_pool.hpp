#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "study/config/unit.hpp"

namespace vaup::study {

// The thesis ran each sweep as one multiprocessing.Pool(NUM_CORES).map(run_exp, tasks) of
// experiments/charts.py, on Linux (fork). The tasks are itertools.product(games.values(),
// sweep values): level-major in Python 2.7's order of the dict `games`, then the sweep's
// order. Pool.map cuts them into chunks of ceil(n / (4 * workers)); a forked worker inherits
// the parent's numpy state (the parent never draws, so every worker of every pool starts from
// the same one) and gets Python's `random` reseeded from the OS. Which chunk a free worker
// takes depends on timing; the model here is the simplest assignment, chunk c to worker
// c mod workers, each worker running its chunks in turn on one numpy stream.

// Position of a level in charts.py's `games` under Python 2.7's dict order (measured with
// CPython 2.7.18: box, survival, sushi, dog, conveyor).
int py27_game_position(std::string_view env);

// Pool.map's chunk size in Python 2.7: divmod(tasks, 4 * workers), rounded up.
int pool_chunksize(int tasks, int workers);

// One worker's share of one pool: its tasks in the order it runs them.
struct PoolChain {
  std::string pool;  // section, action set, agent and swept parameter
  int worker = 0;
  std::vector<const Unit*> tasks;
};

// The chains of every forked-pool counts unit among `units` (others are ignored), pools and
// workers in a fixed order.
std::vector<PoolChain> forked_pool_chains(const std::vector<Unit>& units);

// The Python `random` seed of a worker: fresh per worker, as fork's reseeding makes it (the OS
// supplied it; here it derives from the master seed, the pool and the worker).
std::uint32_t worker_python_seed(std::uint64_t master, const std::string& pool, int worker);

}  // namespace vaup::study
