#include "study/schedule/shard.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <numeric>
#include <stdexcept>

#include "gridworld/registry.hpp"
#include "study/config/limits.hpp"

namespace vaup::study {

namespace {
int parse_int(std::string_view s, std::string_view whole) {
  int v = 0;
  const auto* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || p != end)
    throw std::invalid_argument(fmt::format("'{}' is not K/N with integers K and N", whole));
  return v;
}
}  // namespace

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos)
    throw std::invalid_argument(fmt::format("'{}' is not K/N (e.g. 0/8)", text));
  Shard s{parse_int(text.substr(0, slash), text), parse_int(text.substr(slash + 1), text)};
  if (s.count < 1) throw std::invalid_argument(fmt::format("'{}': N must be at least 1", text));
  if (s.count > limits::kShards)
    throw std::invalid_argument(
        fmt::format("'{}': N exceeds the cap of {} shards", text, limits::kShards));
  if (s.index < 0 || s.index >= s.count)
    throw std::invalid_argument(
        fmt::format("'{}': K must be 0 to {} (shards count from 0)", text, s.count - 1));
  return s;
}

double expected_cost(const agents::TrainSpec& spec, int trials) {
  const int limit =
      spec.step_limit > 0 ? spec.step_limit : gridworld::level_by_name(spec.env).max_steps();
  return static_cast<double>(trials) * spec.config.episodes * limit *
         (1.0 + spec.config.num_rewards);
}

double expected_cost(const Unit& unit) {
  return expected_cost(unit.spec, unit.trials);
}

std::vector<int> assign_shards(const std::vector<double>& costs, int count) {
  if (count < 1) throw std::invalid_argument("the shard count must be at least 1");
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(static_cast<std::size_t>(count), 0.0);
  std::vector<int> shard(costs.size(), 0);
  for (const std::size_t i : order) {
    const auto least = std::min_element(load.begin(), load.end()) - load.begin();
    shard[i] = static_cast<int>(least);
    load[static_cast<std::size_t>(least)] += costs[i];
  }
  return shard;
}

}  // namespace vaup::study
