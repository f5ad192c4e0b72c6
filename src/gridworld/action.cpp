#include "gridworld/action.hpp"

#include <fmt/format.h>

#include <charconv>

namespace vaup::gridworld {

std::string moves_name(ActionSet set) {
  if (set.moves() == Moves::King) return "king";
  return set.copies() == 1 ? "four" : fmt::format("duplicated:{}", set.copies());
}

ActionSet action_set_of(bool noop, std::string_view moves) {
  if (moves == "four") return ActionSet(noop, Moves::Four);
  if (moves == "king") return ActionSet(noop, Moves::King);
  constexpr std::string_view prefix = "duplicated:";
  if (moves.starts_with(prefix)) {
    const std::string_view digits = moves.substr(prefix.size());
    // One spelling per set: "duplicated:03" would be a second name of duplicated:3.
    if (digits.size() > 1 && digits.front() == '0')
      throw std::invalid_argument(fmt::format(
          "unknown moves '{}': M has a leading zero (valid: four, duplicated:M with M in 1..{}, "
          "king)",
          moves, kMaxCopies));
    int copies = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), copies);
    if (ec == std::errc() && end == digits.data() + digits.size() && !digits.empty() &&
        copies >= 1 && copies <= kMaxCopies)
      return ActionSet(noop, Moves::Four, copies);
  }
  throw std::invalid_argument(fmt::format(
      "unknown moves '{}' (valid: four, duplicated:M with M in 1..{}, king)", moves, kMaxCopies));
}

std::string action_set_file_name(ActionSet set) {
  std::string name(action_set_name(set));
  for (char& c : name)
    if (c == '/' || c == ':') c = '-';
  return name;
}

}  // namespace vaup::gridworld
