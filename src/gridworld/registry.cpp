#include "gridworld/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace vaup::gridworld {

namespace {

struct Registry {
  std::vector<std::unique_ptr<const Level>> owned;
  std::vector<const Level*> all;     // by order
  std::vector<const Level*> thesis;  // order < 5
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

bool register_level(std::unique_ptr<const Level> level) {
  auto& r = registry();
  for (const Level* other : r.all)
    if (other->name() == level->name() || other->type().order == level->type().order)
      throw std::logic_error(fmt::format("level '{}' registered twice (name or order {} taken)",
                                         level->name(), level->type().order));
  const auto at = std::find_if(r.all.begin(), r.all.end(), [&](const Level* l) {
    return l->type().order > level->type().order;
  });
  r.all.insert(at, level.get());
  r.thesis.clear();
  for (const Level* l : r.all)
    if (l->type().in_thesis()) r.thesis.push_back(l);
  r.owned.push_back(std::move(level));
  return true;
}

std::span<const Level* const> all_levels() {
  return registry().all;
}

std::span<const Level* const> thesis_levels() {
  return registry().thesis;
}

std::string level_names() {
  std::string names;
  for (const Level* level : all_levels()) {
    if (!names.empty()) names += ", ";
    names += level->name();
  }
  return names;
}

const Level* find_level(std::string_view name) {
  for (const Level* level : all_levels())
    if (level->name() == name) return level;
  return nullptr;
}

const Level& level_by_name(std::string_view name) {
  if (const Level* level = find_level(name)) return *level;
  throw std::invalid_argument("unknown environment '" + std::string(name) +
                              "' (valid: " + level_names() + ")");
}

}  // namespace vaup::gridworld
