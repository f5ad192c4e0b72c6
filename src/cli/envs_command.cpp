#include <fmt/core.h>

#include "cli/commands.hpp"
#include "gridworld/registry.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::cli {

void add_envs_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("envs", "List the levels (with --stats: their compiled models)");
  auto stats = std::make_shared<bool>(false);
  cmd->add_flag("--stats", *stats, "Compile each level and print its model's size");
  cmd->callback([stats] {
    if (!*stats) {
      for (const auto* level : gridworld::all_levels())
        fmt::print("{:<13} {:<13} {} ({}, {} steps)\n", level->name(), level->title(),
                   level->description(), level->source(), level->max_steps());
      return;
    }
    fmt::print("{:<13} {:<26} {:>7} {:>13} {:>12}\n", "level", "actions", "states", "observations",
               "transitions");
    for (const auto* level : gridworld::all_levels()) {
      for (const auto& [set, set_name] : gridworld::kActionSets) {
        const auto model = mdp::TabularModel::compile(*level, set);
        fmt::print("{:<13} {:<26} {:>7} {:>13} {:>12}\n", level->name(), set_name,
                   model.num_states(), model.num_observations(), model.num_transitions());
      }
    }
  });
}

VAUP_REGISTER_COMMAND(add_envs_command, 10);

}  // namespace vaup::cli
