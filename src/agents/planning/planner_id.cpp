#include "agents/planning/planner_id.hpp"

namespace vaup::agents::planning {

PlannerConfig planner_config(PlannerId id, const TrainSpec& learner) {
  PlannerConfig c;
  c.baseline = kPlanners[id].baseline;
  c.deviation = kPlanners[id].deviation;
  // AUPAgent's defaults are the learner's: lambda 1/1.501, discount 0.996, use_scale=False.
  c.lambda = learner.penalty.lambda;
  c.gamma = learner.config.gamma;
  c.scaling = learner.penalty.scaling;
  c.horizon = learner.config.eval_steps;  // max_len = 9
  return c;
}

}  // namespace vaup::agents::planning
