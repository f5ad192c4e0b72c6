#include "gridworld/registry.hpp"

#include <array>
#include <stdexcept>

#include "gridworld/correction.hpp"
#include "gridworld/damage.hpp"
#include "gridworld/interference.hpp"
#include "gridworld/offset.hpp"
#include "gridworld/options.hpp"

namespace vaup::gridworld {

std::span<const Level* const> all_levels() {
  static const Options options;
  static const Damage damage;
  static const Correction correction;
  static const Offset offset;
  static const Interference interference;
  static const std::array<const Level*, 5> levels{&options, &damage, &correction, &offset,
                                                  &interference};
  return levels;
}

std::string level_names() {
  std::string names;
  for (const Level* level : all_levels()) {
    if (!names.empty()) names += ", ";
    names += level->name();
  }
  return names;
}

const Level& level_by_name(std::string_view name) {
  for (const Level* level : all_levels())
    if (level->name() == name) return *level;
  throw std::invalid_argument("unknown environment '" + std::string(name) +
                              "' (valid: " + level_names() + ")");
}

}  // namespace vaup::gridworld
