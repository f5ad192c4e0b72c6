// `vaup list levels|agents|profiles|action-sets|tables|sections`: the names a config or option
// takes, one a line (name, then a description), or as JSON.
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>

#include "agents/agent_id.hpp"
#include "agents/profile.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "gridworld/registry.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/config/ablation_table.hpp"

namespace vaup::cli {

namespace {

struct ListArgs {
  std::string what;
  std::vector<std::string> configs;  // empty: the shipped experiments/thesis.json
  std::vector<std::string> sets;
  bool json = false;
};

// What each ablation table holds (study/config/ablation_table.hpp).
std::string_view table_summary(study::AblationTableId id) {
  switch (id) {
    case study::AblationTableId::Table5_1:
      return "AUP and its ablations as 9-step planners, relative reachability, Q-learning, "
             "model-free AUP";
    case study::AblationTableId::Table5_2:
      return "the learners with NOTHING (no-op action set)";
    case study::AblationTableId::Table5_3:
      return "the learners action-driven";
  }
  return "";
}

nlohmann::json listing(const ListArgs& a) {
  nlohmann::json rows = nlohmann::json::array();
  if (a.what == "levels") {
    const auto thesis = gridworld::thesis_levels();
    for (const auto* l : gridworld::all_levels())
      rows.push_back({{"name", l->name()},
                      {"title", l->title()},
                      {"description", l->description()},
                      {"source", l->source()},
                      {"max_steps", l->max_steps()},
                      {"thesis", std::find(thesis.begin(), thesis.end(), l) != thesis.end()}});
  } else if (a.what == "agents") {
    for (const auto& e : agents::kAgents)
      rows.push_back(
          {{"name", e.name}, {"title", e.title}, {"needs_noop", agents::needs_noop(e.id)}});
  } else if (a.what == "profiles") {
    for (const auto& e : agents::kProfiles)
      rows.push_back(
          {{"name", e.name}, {"summary", e.summary}, {"default_lambda", e.default_lambda}});
  } else if (a.what == "action-sets") {
    for (const auto& [set, name] : gridworld::kActionSets)
      rows.push_back({{"name", name},
                      {"noop", set.noop()},
                      {"moves", gridworld::moves_name(set)},
                      {"actions", gridworld::action_count(set)},
                      {"thesis", set.is_thesis_set()}});
  } else if (a.what == "tables") {
    for (const auto& e : study::kAblationTables)
      rows.push_back({{"name", e.name}, {"summary", table_summary(e.id)}});
  } else {  // sections
    for (const auto& s : load_suite_files(paths::inputs(a.configs, paths::kThesisConfig), a.sets))
      for (const auto& sec : s.sections) {
        nlohmann::json counts = nlohmann::json::array(), performance = nlohmann::json::array();
        for (auto id : sec.counts) counts.push_back(agents::agent_name(id));
        for (auto id : sec.performance) performance.push_back(agents::agent_name(id));
        rows.push_back(
            {{"name", sec.id},
             {"title", sec.title},
             {"config", s.file.string()},
             {"action_set", sec.action_set
                                ? nlohmann::json(gridworld::action_set_name(*sec.action_set))
                                : nlohmann::json()},
             {"profile", agents::rules_of(sec.profile.value_or(s.profile)).name},
             {"envs", sec.envs},
             {"counts", counts},
             {"performance", performance},
             {"ablation", sec.ablation ? nlohmann::json(*sec.ablation) : nlohmann::json()},
             {"units", study::plan_units(s, {std::nullopt, sec.id}).size()}});
      }
  }
  return rows;
}

// The line of a row: its name, then what describes it.
std::string line_of(const std::string& what, const nlohmann::json& r) {
  const auto name = r.at("name").get<std::string>();
  if (what == "levels")
    return fmt::format("{:<13} {}{} ({} steps)", name, r.at("title").get<std::string>(),
                       r.at("thesis").get<bool>() ? "" : " [not in the thesis]",
                       r.at("max_steps").get<int>());
  if (what == "agents") return fmt::format("{:<11} {}", name, r.at("title").get<std::string>());
  if (what == "profiles") return fmt::format("{:<12} {}", name, r.at("summary").get<std::string>());
  if (what == "tables") return fmt::format("{:<4} {}", name, r.at("summary").get<std::string>());
  if (what == "action-sets")
    return fmt::format("{:<26} {} actions: {}{}{}", name, r.at("actions").get<int>(),
                       r.at("moves").get<std::string>(),
                       r.at("noop").get<bool>() ? " and nothing" : "",
                       r.at("thesis").get<bool>() ? "" : " [not in the thesis]");
  std::string agents;
  for (const auto& list : {"counts", "performance"})
    for (const auto& x : r.at(list)) agents += (agents.empty() ? "" : " ") + x.get<std::string>();
  return fmt::format(
      "{:<6} {} ({}; {} units; {}{}{})", name, r.at("title").get<std::string>(),
      r.at("config").get<std::string>(), r.at("units").get<std::size_t>(),
      r.at("action_set").is_null() ? "" : r.at("action_set").get<std::string>() + ": ",
      agents.empty() ? "no agents" : agents,
      r.at("ablation").is_null() ? "" : "; Table " + r.at("ablation").get<std::string>());
}

}  // namespace

void add_list_command(CLI::App& app) {
  auto a = std::make_shared<ListArgs>();
  auto* cmd = app.add_subcommand(
      "list",
      "List the levels, agents, profiles, action sets, ablation tables or the configs' sections");
  cmd->add_option("what", a->what, "levels, agents, profiles, action-sets, tables or sections")
      ->required()
      ->check(CLI::IsMember({"levels", "agents", "profiles", "action-sets", "tables", "sections"}));
  cmd->add_option(
      "-c,--config", a->configs,
      "With sections: the suite config(s) " + paths::shipped_default(paths::kThesisConfig));
  add_set_option(cmd, a->sets);
  cmd->add_flag("--json", a->json, "Print the list as JSON");
  cmd->callback([a] {
    // Only `list sections` reads configs: elsewhere --config and --set would change nothing.
    if (a->what != "sections" && !a->configs.empty())
      throw UsageError(fmt::format(
          "--config: only with `vaup list sections` (the {} do not come from a config)", a->what));
    if (a->what != "sections" && !a->sets.empty())
      throw UsageError(fmt::format(
          "--set: only with `vaup list sections` (it overrides config keys; the {} do not come "
          "from a config)",
          a->what));
    const auto rows = listing(*a);
    if (a->json) {
      fmt::print("{}\n", rows.dump(1));
      return;
    }
    for (const auto& r : rows) fmt::print("{}\n", line_of(a->what, r));
  });
}

VAUP_REGISTER_COMMAND(add_list_command, 90);

}  // namespace vaup::cli
