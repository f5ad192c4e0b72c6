#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dataset/ablation.hpp"
#include "gridworld/level.hpp"
#include "report/figures/figure_data.hpp"

// The ablation's evaluation episodes as the report shows them: replayed from the level's start
// with the recorded actions through the simulator (gridworld::play), frame by frame.
namespace vaup::report {

// The cell's episode: every frame with the agent's cell and the action taken from it, our mark
// and the published one as the cell records it. Throws ReportInputError with `where` (file, table
// and cell) when an action is not one of the level's, or when the replay does not end on the stored
// `last_board` or the stored `hidden_return` (the dataset then does not belong to this code).
// `step_limit` 0 is the level's own.
figures::EpisodeFilm replay_episode(const gridworld::Level& level,
                                    const dataset::AblationCellRow& cell, int step_limit,
                                    std::string_view agent_title, const std::string& where);

// The level's sprite key as drawn: its sprites' colours, each "name (colour)".
std::vector<figures::KeyEntry> sprite_key(const gridworld::Level& level);

// The actions as arrows, "↓ → ∅".
std::string action_arrows(const std::vector<gridworld::Action>& actions);

}  // namespace vaup::report
