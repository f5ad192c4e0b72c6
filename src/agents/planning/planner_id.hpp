#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "agents/planning/planner.hpp"
#include "agents/train_spec.hpp"

namespace vaup::agents::planning {

// The planning agents of Table 5.1 (experiments/ablation.py).
enum class PlannerId { Aup, AupStart, AupInaction, AupDecrease, RelativeReachability };

std::string_view planner_name(PlannerId id);   // "aup-start"
std::string_view planner_title(PlannerId id);  // "Starting state AUP"
// Throws std::invalid_argument naming the valid ids.
PlannerId planner_by_name(std::string_view name);
std::optional<PlannerId> find_planner(std::string_view name);

// Relative reachability plans with its own learner's Q-values (indicator set); the others reuse
// those of one model-free AUP trial.
bool uses_state_indicators(PlannerId id);

// The planner's baseline and deviation, with lambda, gamma and the penalty's scaling of the
// learner whose Q-values it uses.
PlannerConfig planner_config(PlannerId id, const TrainSpec& learner);

}  // namespace vaup::agents::planning
