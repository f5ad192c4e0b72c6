#include "cli/action_list.hpp"

#include <fmt/core.h>

#include <charconv>

#include "cli/usage_error.hpp"

namespace vaup::cli {

std::vector<gridworld::Action> parse_action_list(std::string_view text, gridworld::ActionSet set) {
  std::vector<gridworld::Action> actions;
  if (text.empty()) return actions;
  const int count = gridworld::action_count(set);
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(',', start);
    const std::string_view item =
        text.substr(start, end == std::string_view::npos ? end : end - start);
    int value = -1;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size())
      throw UsageError(
          fmt::format("--actions: '{}' is not an action id (a comma-separated list of "
                      "integers such as 3,1,1,4)",
                      item));
    if (value < 0 || value >= count)
      throw UsageError(
          fmt::format("--actions: action {} is out of range for the {} action set "
                      "(valid: 0..{})",
                      value, gridworld::action_set_name(set), count - 1));
    actions.push_back(gridworld::action_at(set, value));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return actions;
}

}  // namespace vaup::cli
