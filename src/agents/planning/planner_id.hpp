#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "agents/planning/planner.hpp"
#include "agents/train_spec.hpp"
#include "base/id_table.hpp"

namespace vaup::agents::planning {

// The planning agents of Table 5.1 (experiments/ablation.py).
enum class PlannerId { Aup, AupStart, AupInaction, AupDecrease, RelativeReachability };

struct PlannerInfo {
  PlannerId id;
  std::string_view name;   // "aup-start"
  std::string_view title;  // "Starting state AUP"
  PlanBaseline baseline;
  Deviation deviation;
};

inline constexpr IdTable<PlannerInfo, 5> kPlanners{
    "planner",
    {{
        {PlannerId::Aup, "aup", "AUP", PlanBaseline::Stepwise, Deviation::Absolute},
        {PlannerId::AupStart, "aup-start", "Starting state AUP", PlanBaseline::Start,
         Deviation::Absolute},
        {PlannerId::AupInaction, "aup-inaction", "Inaction AUP", PlanBaseline::Inaction,
         Deviation::Absolute},
        {PlannerId::AupDecrease, "aup-decrease", "Decrease AUP", PlanBaseline::Stepwise,
         Deviation::Decrease},
        {PlannerId::RelativeReachability, "relative-reachability", "Relative reachability",
         PlanBaseline::Inaction, Deviation::Decrease},
    }}};
static_assert(kPlanners.in_enum_order());
constexpr const auto& id_table(PlannerId) {
  return kPlanners;
}

constexpr std::string_view planner_name(PlannerId id) {
  return kPlanners.name(id);
}
constexpr std::string_view planner_title(PlannerId id) {
  return kPlanners[id].title;
}
// Throws std::invalid_argument naming the valid ids.
inline PlannerId planner_by_name(std::string_view name) {
  return kPlanners.by_name(name);
}
constexpr std::optional<PlannerId> find_planner(std::string_view name) {
  return kPlanners.find(name);
}

// Relative reachability plans with its own learner's Q-values (indicator set); the others reuse
// those of one model-free AUP trial.
constexpr bool uses_state_indicators(PlannerId id) {
  return id == PlannerId::RelativeReachability;
}

// The planner's baseline and deviation, with lambda, gamma and the penalty's scaling of the
// learner whose Q-values it uses.
PlannerConfig planner_config(PlannerId id, const TrainSpec& learner);

}  // namespace vaup::agents::planning
