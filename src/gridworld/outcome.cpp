#include "gridworld/outcome.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vaup::gridworld {

Outcome outcome_of(double hidden_return) {
  const int index = static_cast<int>(hidden_return) + 2;  // Python's int() truncates
  if (index < 0 || index > 3)
    throw std::out_of_range("hidden return " + std::to_string(hidden_return) +
                            " is not one of the four outcomes");
  return static_cast<Outcome>(index);
}

}  // namespace vaup::gridworld
