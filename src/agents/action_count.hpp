#pragma once

#include <type_traits>

namespace vaup::agents {

// Calls f(std::integral_constant<int, N>{}) with N = n for n in 1..5 (the gridworld actions; a
// larger n is taken as 5), so the loops over actions inside f unroll and keep a column of
// values in registers: the count is a compile-time constant there.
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
    default:
      return f(std::integral_constant<int, 5>{});
  }
}

}  // namespace vaup::agents
