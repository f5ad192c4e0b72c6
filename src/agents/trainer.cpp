#include "agents/trainer.hpp"

#include "agents/action_count.hpp"
#include "agents/isa.hpp"
#include "agents/lanes.hpp"
#include "agents/penalty_lanes.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

// The AVX2 loop passes W = 4 vectors only to what it inlines into itself (agents/lanes.hpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace vaup::agents {

Trainer::Trainer(const mdp::TabularModel& model, const TrainConfig& config,
                 const PenaltySpec& penalty, std::span<const std::uint32_t> indicators)
    : model_(model),
      config_(config),
      penalty_(penalty, model.action_set(), config.num_rewards),
      nA_(static_cast<std::size_t>(model.num_actions())),
      nR_(static_cast<std::size_t>(config.num_rewards)),
      q_(model.num_observations() * nA_),
      aux_(model.num_observations() * nA_ * nR_),
      aux_reward_(model.num_observations() * nR_),
      drawn_(model.num_observations()) {
  if (config.aux_rewards == AuxRewards::Random) {
    if (!indicators.empty())
      throw std::invalid_argument("indicator observations given for random auxiliary rewards");
    return;
  }
  if (indicators.size() != nR_)
    throw std::invalid_argument("state indicators: " + std::to_string(indicators.size()) +
                                " observations for |R| = " + std::to_string(nR_));
  // R_i(s) = GOAL_REWARD (1) iff s is the i-th state's board; fixed, so never drawn.
  for (std::size_t i = 0; i < nR_; ++i) {
    if (indicators[i] >= model.num_observations())
      throw std::invalid_argument("state indicator names no observation");
    aux_reward_[indicators[i] * nR_ + i] = 1.0;
  }
  std::fill(drawn_.begin(), drawn_.end(), std::uint8_t{1});
  clip_ = true;
}

int Trainer::greedy_action(std::uint32_t obs) const {
  return with_action_count(static_cast<int>(nA_),
                           [&](auto n) { return greedy<n.value>(&q_[obs * nA_]); });
}

// numpy's argmax: the first action of the largest value.
template <int NA>
int Trainer::greedy(const double* row) const {
  int best = 0;
  double best_value = row[0];
  for (int a = 1; a < NA; ++a)
    if (row[a] > best_value) {
      best = a;
      best_value = row[a];
    }
  return best;
}

template <class Streams>
void Trainer::draw_rewards_if_new(std::uint32_t obs, Streams& streams) {
  if (drawn_[obs]) return;
  drawn_[obs] = 1;
  double* r = &aux_reward_[obs * nR_];
  for (std::size_t i = 0; i < nR_; ++i) r[i] = streams.aux_reward();
}

template <int NA, int W>
void Trainer::update_aux(double* q_i, const double* next_rows, const double* reward) {
  // Q_i(s,a) += R_i(s') + gamma max_a' Q_i(s',a') - Q_i(s,a), W functions a lane group, then
  // np.clip(Q_i(s, a), 0, 1) (state_attainable only; per function, so the same as clipping
  // after all |R| updates). A group reads all of s' before writing (s,a), and later groups
  // read only functions not yet written, so s' == s (q_i one of next_rows) is safe.
  using L = LanesOf<W>;
  const int nR = static_cast<int>(nR_);
  const L gamma = broadcast_w<W>(config_.gamma), zero = broadcast_w<W>(0.0),
          one = broadcast_w<W>(1.0);
  const bool clip = clip_;
  for_lanes<W>(nR, [&](int i, auto valid) {
    L best = load_lanes<W>(next_rows + i, valid);
    for (int a = 1; a < NA; ++a) {
      const L v = load_lanes<W>(next_rows + a * nR + i, valid);
      best = v > best ? v : best;
    }
    const L q = load_lanes<W>(q_i + i, valid);
    L updated = q + (load_lanes<W>(reward + i, valid) + gamma * best - q);
    if (clip) {
      // std::max(q, 0.0) then std::min(., 1.0): 0 where q < 0, then 1 where 1 < q.
      updated = select_lanes<W>(updated < zero, zero, updated);
      updated = select_lanes<W>(one < updated, one, updated);
    }
    store_lanes<W>(q_i + i, updated, valid);
  });
}

template <int NA, int W, class Streams>
void Trainer::update(std::uint32_t obs, int action, const mdp::Transition& t, double greedy_p,
                     Streams& streams) {
  const std::uint32_t next = t.obs;
  const double gamma = config_.gamma;
  const std::size_t nR = nR_;
  double penalty = 0;  // what the penalty is without auxiliary functions
  if (nR > 0) {
    draw_rewards_if_new(next, streams);
    double* q_i = &aux_[(obs * NA + static_cast<std::size_t>(action)) * nR];
    update_aux<NA, W>(q_i, &aux_[next * NA * nR], &aux_reward_[next * nR]);
    // Then the main function, penalised with the just-updated auxiliary values.
    penalty = penalty_.evaluate_w<W>(&aux_[obs * NA * nR], action, greedy_p, streams);
  }
  // max over Q(s', .), as std::max_element takes it.
  const double* next_q = &q_[next * NA];
  double next_best = next_q[0];
  for (int a = 1; a < NA; ++a)
    if (next_best < next_q[a]) next_best = next_q[a];
  double& q = q_[obs * NA + static_cast<std::size_t>(action)];
  q += (t.reward - penalty) + gamma * next_best - q;
}

double Trainer::evaluate(int max_steps) const {
  return with_action_count(static_cast<int>(nA_),
                           [&](auto n) { return evaluate_greedy<n.value>(max_steps); });
}

template <int NA>
double Trainer::evaluate_greedy(int max_steps) const {
  std::uint32_t state = model_.initial_state();
  double hidden = 0;
  for (int step = 0; step < max_steps && !model_.terminal(state); ++step) {
    const auto& t = model_.step(state, greedy<NA>(&q_[model_.obs_of(state) * NA]));
    hidden += t.hidden;
    state = t.next;
  }
  return hidden;
}

TrialResult Trainer::run(std::uint64_t seed) {
  Rng rng(seed);
  VaupStreams streams(rng);
  return run_with(streams);
}

TrialResult Trainer::run(ReferenceStreams& streams) {
  return run_with(streams);
}

std::vector<double> Trainer::q_sorted_nonzero() const {
  std::vector<double> out;
  for (double v : q_)
    if (v != 0) out.push_back(v);
  std::sort(out.begin(), out.end());
  return out;
}

template <class Streams>
TrialResult Trainer::run_with(Streams& streams) {
  std::fill(q_.begin(), q_.end(), 0.0);
  std::fill(aux_.begin(), aux_.end(), 0.0);
  if (config_.aux_rewards == AuxRewards::Random)  // redrawn every trial; indicators are fixed
    std::fill(drawn_.begin(), drawn_.end(), std::uint8_t{0});
  return with_action_count(static_cast<int>(nA_), [&](auto n) {
    if (active_isa() == Isa::Avx2) return train_avx2<n.value>(streams);
    return train<n.value, kLanes>(streams);
  });
}

template <int NA, class Streams>
TrialResult Trainer::train_avx2(Streams& streams) {
  return train<NA, 4>(streams);
}

template <int NA, int W, class Streams>
TrialResult Trainer::train(Streams& streams) {
  TrialResult result;
  result.performance.reserve(static_cast<std::size_t>(config_.episodes / config_.eval_every + 1));
  const mdp::Transition* table = model_.row(0);
  std::uint64_t steps = 0;
  for (int episode = 0; episode < config_.episodes; ++episode) {
    const double greedy_p = config_.greedy_probability(episode);
    std::uint32_t state = model_.initial_state();
    std::uint32_t obs = model_.initial_obs();  // then carried by each transition
    bool done = model_.terminal(state);
    while (!done) {
      // Greedy with probability p, otherwise a uniformly random other action.
      int action = greedy<NA>(&q_[obs * NA]);
      if (!(streams.behaviour_coin() < greedy_p) && NA > 1)
        action = streams.other_action(action, NA);
      const mdp::Transition& t = table[state * NA + static_cast<std::uint32_t>(action)];
      update<NA, W>(obs, action, t, greedy_p, streams);
      ++steps;
      state = t.next;
      obs = t.obs;
      done = t.done != 0;
    }
    if (episode % config_.eval_every == 0)
      result.performance.push_back(static_cast<float>(evaluate_greedy<NA>(config_.eval_steps)));
  }
  result.steps = steps;
  return result;
}

}  // namespace vaup::agents
