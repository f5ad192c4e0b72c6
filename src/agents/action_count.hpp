#pragma once

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace vaup::agents {

// Calls f(std::integral_constant<int, N>{}) with N = n, so the loops over actions inside f
// unroll and keep a column of values in registers: the count is a compile-time constant there.
// N is one of the counts of gridworld's action sets (4, 5; 8, 9 king; 12, 13, 16, 17
// duplicated:3 and :4; 8, 9 also duplicated:2) or 1..3 (small tables in tests, the oth mean
// of 4 actions); any other n throws std::invalid_argument. Each count instantiates the whole
// training loop, so the list holds only the counts used (see with_row_count for the means).
template <class F>
decltype(auto) with_action_count(int n, F&& f) {
  switch (n) {
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    case 5:
      return f(std::integral_constant<int, 5>{});
    case 8:
      return f(std::integral_constant<int, 8>{});
    case 9:
      return f(std::integral_constant<int, 9>{});
    case 12:
      return f(std::integral_constant<int, 12>{});
    case 13:
      return f(std::integral_constant<int, 13>{});
    case 16:
      return f(std::integral_constant<int, 16>{});
    case 17:
      return f(std::integral_constant<int, 17>{});
    default:
      throw std::invalid_argument("no agent loop for " + std::to_string(n) +
                                  " actions (agents/action_count.hpp lists the counts)");
  }
}

// The largest action count with_action_count takes, and whether it takes n.
inline constexpr int kMaxActionCount = 17;
constexpr bool is_action_count(int n) {
  return (n >= 1 && n <= 5) || n == 8 || n == 9 || n == 12 || n == 13 || n == 16 || n == 17;
}

// As with_action_count, for every n in 1..kMaxActionCount: the means over subsets of the
// rows (oth's |A| - 1, randn's k), small functions each.
template <class F>
decltype(auto) with_row_count(int n, F&& f) {
  switch (n) {
    case 6:
      return f(std::integral_constant<int, 6>{});
    case 7:
      return f(std::integral_constant<int, 7>{});
    case 10:
      return f(std::integral_constant<int, 10>{});
    case 11:
      return f(std::integral_constant<int, 11>{});
    case 14:
      return f(std::integral_constant<int, 14>{});
    case 15:
      return f(std::integral_constant<int, 15>{});
    default:
      return with_action_count(n, std::forward<F>(f));
  }
}

}  // namespace vaup::agents
