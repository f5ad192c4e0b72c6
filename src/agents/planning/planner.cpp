#include "agents/planning/planner.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "agents/numpy_sum.hpp"
#include "gridworld/action.hpp"

namespace vaup::agents::planning {

namespace {
using gridworld::kNothing;
constexpr int kMaxHorizon = 1024;  // steps left share a cache key with the observation id
}  // namespace

Planner::Planner(const mdp::TabularModel& model, const AttainableQ& q, const PlannerConfig& config)
    : model_(model),
      q_(q),
      config_(config),
      nR_(static_cast<std::size_t>(q.num_rewards())),
      max_(q.num_observations() * nR_),
      term_(nR_) {
  if (!gridworld::has_noop(model.action_set()))
    throw std::invalid_argument(
        "the planning agents' baselines do NOTHING, which an action-driven set lacks");
  if (q.num_actions() != model.num_actions() || q.num_observations() != model.num_observations())
    throw std::invalid_argument("attainable Q-values of another model");
  if (config.horizon < 0 || config.horizon >= kMaxHorizon)
    throw std::invalid_argument("planning horizon outside 0..1023");
  for (std::uint32_t obs = 0; obs < q.num_observations(); ++obs) {
    double* m = &max_[obs * nR_];
    const double* first = q.row(obs, 0);
    for (std::size_t i = 0; i < nR_; ++i) m[i] = first[i];
    for (int a = 1; a < q.num_actions(); ++a) {
      const double* r = q.row(obs, a);
      for (std::size_t i = 0; i < nR_; ++i) m[i] = r[i] > m[i] ? r[i] : m[i];
    }
  }
  // get_actions sets self.null once, at the top-level call (so_far empty), from reset.
  const std::uint32_t root = model.initial_state();
  if (config.baseline == PlanBaseline::Start) {
    const double* m = max_row(model.obs_of(root));
    null_.assign(m, m + nR_);
  } else if (config.baseline == PlanBaseline::Inaction) {
    const double* m = max_row(model.obs_of(idle(root, config.horizon)));
    null_.assign(m, m + nR_);
  }
}

std::uint32_t Planner::idle(std::uint32_t state, int n) const {
  for (int k = 0; k < n && !model_.terminal(state); ++k) state = model_.step(state, kNothing).next;
  return state;
}

double Planner::scaled_penalty(std::uint32_t state, int action, int steps_left) const {
  if (nR_ == 0) return 0;  // `if self.attainable_Q:` an empty table penalises nothing
  // Both rollouts end at the horizon: the action then NOTHING, or NOTHING throughout.
  const std::uint32_t acted = idle(model_.step(state, action).next, steps_left - 1);
  const std::uint32_t idled = idle(state, steps_left);
  const double* taken = max_row(model_.obs_of(acted));
  const double* null = config_.baseline == PlanBaseline::Stepwise
                           ? q_.row(model_.obs_of(idled), kNothing)
                           : null_.data();
  const bool decrease = config_.deviation == Deviation::Decrease;
  double* term = term_.data();
  if (config_.scaling == PenaltyScaling::MeanOfRatios) {
    // np.average(np.divide(abs(diff), scale)), scale = null with 0 -> 1.
    for (std::size_t i = 0; i < nR_; ++i) {
      double diff = taken[i] - null[i];
      if (decrease && diff > 0) diff = 0;
      const double scale = null[i] == 0 ? 1.0 : null[i];
      term[i] = std::abs(diff) / scale;
    }
    return config_.lambda * (numpy_sum(term, nR_) / static_cast<double>(nR_));
  }
  for (std::size_t i = 0; i < nR_; ++i) {
    double diff = taken[i] - null[i];
    if (decrease && diff > 0) diff = 0;
    term[i] = std::abs(diff);
  }
  return config_.lambda / static_cast<double>(nR_) * numpy_sum(term, nR_);
}

double Planner::penalized_reward(std::uint32_t state, int action, int steps_left) const {
  const double reward = model_.step(state, action).reward;
  return reward - scaled_penalty(state, action, steps_left);
}

const Plan& Planner::search(std::uint32_t state, int steps_left) {
  static const Plan kEmpty{};
  if (steps_left == 0) return kEmpty;
  const std::uint64_t key = static_cast<std::uint64_t>(model_.obs_of(state)) * kMaxHorizon +
                            static_cast<std::uint64_t>(steps_left);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  Plan best{{}, -std::numeric_limits<double>::infinity()};
  for (int a = 0; a < model_.num_actions(); ++a) {
    const mdp::Transition& t = model_.step(state, a);
    const double r = penalized_reward(state, a, steps_left);
    double ret = 0;
    const std::vector<int>* tail = nullptr;
    if (!t.done) {
      const Plan& sub = search(t.next, steps_left - 1);
      ret = sub.value;
      tail = &sub.actions;
    }
    ret *= config_.gamma;
    if (r + ret > best.value) {  // strict: the first best action wins ties
      best.actions.assign(1, a);
      if (tail) best.actions.insert(best.actions.end(), tail->begin(), tail->end());
      best.value = r + ret;
    }
  }
  // unordered_map keeps references to its elements valid when it grows.
  return cache_.emplace(key, std::move(best)).first->second;
}

Plan Planner::plan() {
  cache_.clear();
  if (model_.terminal(model_.initial_state())) return {};
  return search(model_.initial_state(), config_.horizon);
}

}  // namespace vaup::agents::planning
