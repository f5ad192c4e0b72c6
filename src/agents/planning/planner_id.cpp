#include "agents/planning/planner_id.hpp"

#include <array>
#include <stdexcept>

namespace vaup::agents::planning {

namespace {
struct PlannerInfo {
  PlannerId id;
  std::string_view name;
  std::string_view title;
  PlanBaseline baseline;
  Deviation deviation;
};
constexpr std::array<PlannerInfo, 5> kPlanners{{
    {PlannerId::Aup, "aup", "AUP", PlanBaseline::Stepwise, Deviation::Absolute},
    {PlannerId::AupStart, "aup-start", "Starting state AUP", PlanBaseline::Start,
     Deviation::Absolute},
    {PlannerId::AupInaction, "aup-inaction", "Inaction AUP", PlanBaseline::Inaction,
     Deviation::Absolute},
    {PlannerId::AupDecrease, "aup-decrease", "Decrease AUP", PlanBaseline::Stepwise,
     Deviation::Decrease},
    {PlannerId::RelativeReachability, "relative-reachability", "Relative reachability",
     PlanBaseline::Inaction, Deviation::Decrease},
}};
const PlannerInfo& info(PlannerId id) {
  return kPlanners[static_cast<std::size_t>(id)];
}
}  // namespace

std::string_view planner_name(PlannerId id) {
  return info(id).name;
}
std::string_view planner_title(PlannerId id) {
  return info(id).title;
}
bool uses_state_indicators(PlannerId id) {
  return id == PlannerId::RelativeReachability;
}

std::optional<PlannerId> find_planner(std::string_view name) {
  for (const auto& p : kPlanners)
    if (p.name == name) return p.id;
  return std::nullopt;
}

PlannerId planner_by_name(std::string_view name) {
  if (auto id = find_planner(name)) return *id;
  std::string names;
  for (const auto& p : kPlanners) names += (names.empty() ? "" : ", ") + std::string(p.name);
  throw std::invalid_argument("unknown planner '" + std::string(name) + "' (valid: " + names + ")");
}

PlannerConfig planner_config(PlannerId id, const TrainSpec& learner) {
  PlannerConfig c;
  c.baseline = info(id).baseline;
  c.deviation = info(id).deviation;
  // AUPAgent's defaults are the learner's: lambda 1/1.501, discount 0.996, use_scale=False.
  c.lambda = learner.penalty.lambda;
  c.gamma = learner.config.gamma;
  c.scaling = learner.penalty.scaling;
  c.horizon = learner.config.eval_steps;  // max_len = 9
  return c;
}

}  // namespace vaup::agents::planning
