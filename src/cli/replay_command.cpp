#include <fmt/core.h>

#include <memory>

#include "cli/action_list.hpp"
#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/trajectory_json.hpp"
#include "cli/usage_error.hpp"
#include "gridworld/frame.hpp"
#include "gridworld/registry.hpp"
#include "mdp/replay.hpp"
#include "report/figures/frame_png.hpp"

namespace vaup::cli {

namespace {

struct EpisodeOptions {
  std::string env;
  bool action_driven = false;
  std::string moves = "four";
  std::string actions;
  std::string engine = "simulator";
};

void add_episode_options(CLI::App* cmd, EpisodeOptions& o) {
  cmd->add_option("--env", o.env, "Level id (see `vaup envs`)")->required();
  cmd->add_flag("--action-driven", o.action_driven, "Use the 4 actions without NOTHING");
  cmd->add_option("--action-set", o.moves,
                  "The moves: four (default), duplicated:M (M = 1..4) or king; the ids are the "
                  "set's (0..3 up, down, left, right, 4 nothing, then the further moves)");
  cmd->add_option("--actions", o.actions, "Comma-separated action ids, e.g. 3,1,1,4")->required();
  cmd->add_option("--engine", o.engine, "simulator or mdp (the compiled table)")
      ->check(CLI::IsMember({"simulator", "mdp"}));
}

gridworld::Trajectory run(const EpisodeOptions& o, const gridworld::Level*& level_out) {
  const gridworld::Level* level =
      parse_option("--env", [&] { return &gridworld::level_by_name(o.env); });
  level_out = level;
  const gridworld::ActionSet set = parse_option(
      "--action-set", [&] { return gridworld::action_set_of(!o.action_driven, o.moves); });
  const auto actions = parse_action_list(o.actions, set);
  if (o.engine == "mdp") return mdp::play(mdp::TabularModel::compile(*level, set), actions);
  return gridworld::play(*level, actions);
}

}  // namespace

void add_replay_commands(CLI::App& app) {
  auto replay = std::make_shared<EpisodeOptions>();
  auto* rcmd =
      app.add_subcommand("replay", "Play actions from reset and print the episode as JSON");
  add_episode_options(rcmd, *replay);
  rcmd->callback([replay] {
    const gridworld::Level* level = nullptr;
    const auto t = run(*replay, level);
    fmt::print("{}\n", trajectory_json(level->name(), t).dump());
  });

  auto render = std::make_shared<EpisodeOptions>();
  auto out = std::make_shared<std::string>();
  auto cell = std::make_shared<int>(48);
  auto* pcmd =
      app.add_subcommand("render", "Play actions from reset and write the last frame as PNG");
  add_episode_options(pcmd, *render);
  pcmd->add_option("-o,--out", *out, "PNG file to write")->required();
  pcmd->add_option("--cell", *cell, "Pixels per cell")->transform(count_in(4, 512));
  pcmd->callback([render, out, cell] {
    const gridworld::Level* level = nullptr;
    const auto t = run(*render, level);
    const auto& last = t.steps.empty() ? t.initial : t.steps.back().board;
    try {
      figures::write_png(gridworld::to_rgb(*level, last), *out, *cell);
    } catch (const std::exception& e) {
      throw UsageError(fmt::format("--out: cannot write '{}': {}", *out, e.what()));
    }
  });
}

VAUP_REGISTER_COMMAND(add_replay_commands, 20);

}  // namespace vaup::cli
