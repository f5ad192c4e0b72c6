#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "study/config/ablation_table.hpp"

namespace vaup::study::ablation {

using study::check_table;

// The thesis's ablation tables (study/config/ablation_table.hpp): their rows and published marks.
// The rows of a table in the published order (agent ids), and its columns (the thesis's levels).
std::vector<std::string> table_agents(std::string_view table);
std::vector<std::string> table_envs();

// The published cell: true for a check mark; nullopt for a cell the table does not have.
std::optional<bool> published_best(std::string_view table, std::string_view agent,
                                   std::string_view env);

// A check mark is the level's best outcome (LevelType::best) in the one greedy episode.
bool is_best(std::string_view env, double hidden_return);

}  // namespace vaup::study::ablation
