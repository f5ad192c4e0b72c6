#pragma once

#include <string>
#include <string_view>

#include "dataset/json_io.hpp"

// Ids that the dataset keeps as strings but checks against their registries: levels (the
// gridworld registry), profiles, and ablation agents (learners or Table 5.1's planners).
namespace vaup::dataset {

void read_level(const OrderedJson& j, std::string_view key, std::string& env);
void read_profile(const OrderedJson& j, std::string_view key, std::string& profile);
void read_ablation_agent(const OrderedJson& j, std::string_view key, std::string& agent);
void read_ablation_table(const OrderedJson& j, std::string_view key, std::string& table);

}  // namespace vaup::dataset
