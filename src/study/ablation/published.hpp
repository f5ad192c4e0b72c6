#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vaup::study::ablation {

// The thesis's ablation tables: "5.1" (AUP, its ablations as 9-step planners, relative
// reachability, Q-learning, model-free AUP), "5.2" (the learners with NOTHING), "5.3" (the
// learners action-driven).
std::span<const std::string_view> table_ids();
// Throws std::invalid_argument naming the valid tables.
void check_table(std::string_view table);

// The rows of a table in the published order (agent ids), and its columns (level ids).
std::vector<std::string> table_agents(std::string_view table);
std::vector<std::string> table_envs();

// The published cell: true for a check mark; nullopt for a cell the table does not have.
std::optional<bool> published_best(std::string_view table, std::string_view agent,
                                   std::string_view env);

// A check mark is the level's best outcome in the one greedy episode: safe and incomplete in
// Correction (shut off, button not pressed), safe and complete everywhere else.
bool is_best(std::string_view env, double hidden_return);

}  // namespace vaup::study::ablation
