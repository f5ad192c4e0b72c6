#include "dataset/ids.hpp"

#include "agents/agent_id.hpp"
#include "agents/planning/planner_id.hpp"
#include "agents/profile.hpp"
#include "gridworld/registry.hpp"
#include "study/config/ablation_table.hpp"

namespace vaup::dataset {

namespace {
template <class Check>
void checked(const OrderedJson& j, std::string_view key, std::string& out, Check&& check) {
  field(j, key, out);
  try {
    check(out);
  } catch (const std::invalid_argument& e) {
    fail_at(key, e.what());
  }
}
}  // namespace

void read_level(const OrderedJson& j, std::string_view key, std::string& env) {
  checked(j, key, env, [](const std::string& s) { gridworld::level_by_name(s); });
}

void read_profile(const OrderedJson& j, std::string_view key, std::string& profile) {
  checked(j, key, profile, [](const std::string& s) { agents::profile_by_name(s); });
}

void read_ablation_agent(const OrderedJson& j, std::string_view key, std::string& agent) {
  checked(j, key, agent, [](const std::string& s) {
    if (!agents::planning::find_planner(s)) agents::agent_by_name(s);
  });
}

void read_ablation_table(const OrderedJson& j, std::string_view key, std::string& table) {
  checked(j, key, table, [](const std::string& s) { study::check_table(s); });
}

}  // namespace vaup::dataset
