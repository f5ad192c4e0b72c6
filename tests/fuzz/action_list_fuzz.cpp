// Fuzz target: the --actions parser of `vaup replay` and `vaup render` (cli/action_list.cpp).
// The first byte picks the action set; the rest is the option's text. Any input must give
// actions valid for the set or a UsageError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "cli/action_list.hpp"
#include "cli/usage_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto set =
      data[0] % 2 ? vaup::gridworld::ActionSet::ActionDriven : vaup::gridworld::ActionSet::Noop;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    for (const auto a : vaup::cli::parse_action_list(text, set))
      if (static_cast<int>(a) >= vaup::gridworld::action_count(set))
        std::abort();  // an action the set does not have got through
  } catch (const vaup::cli::UsageError&) {
  }
  return 0;
}
