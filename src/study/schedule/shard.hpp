#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "study/config/unit.hpp"

namespace vaup::study {

// Shard `index` (0-based) of `count`: the part of a plan one task of an array runs.
struct Shard {
  int index = 0;
  int count = 1;
};

// Parses "K/N" with 0 <= K < N; throws std::invalid_argument saying what is wrong.
Shard parse_shard(std::string_view text);

// What an item of work is expected to cost, in trial-steps: trials x episodes x step limit x
// (1 + |R|), the number of Q-updates its trials make at most (each step updates the agent's Q
// and its |R| auxiliary Q-functions). An estimate for balancing and for `--time`, not a timing.
double expected_cost(const agents::TrainSpec& spec, int trials);
double expected_cost(const Unit& unit);

// Assigns items of the given costs to `count` shards so that their summed costs are close:
// the longest-processing-time rule (the costliest item first, to the least loaded shard; ties
// by position and by shard index). A pure function of the costs and their order, so every task
// of an array computes the same split; every item is in exactly one shard.
std::vector<int> assign_shards(const std::vector<double>& costs, int count);

}  // namespace vaup::study
