#include "agents/trainer.hpp"

#include "agents/action_count.hpp"
#include "agents/lanes.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vaup::agents {

Trainer::Trainer(const mdp::TabularModel& model, const TrainConfig& config,
                 const PenaltySpec& penalty, std::span<const std::uint32_t> indicators)
    : model_(model),
      config_(config),
      penalty_(penalty, model.num_actions(), config.num_rewards),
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
  const double* row = &q_[obs * nA_];
  int best = 0;
  for (std::size_t a = 1; a < nA_; ++a)
    if (row[a] > row[best]) best = static_cast<int>(a);
  return best;
}

template <class Streams>
void Trainer::draw_rewards_if_new(std::uint32_t obs, Streams& streams) {
  if (drawn_[obs]) return;
  drawn_[obs] = 1;
  double* r = &aux_reward_[obs * nR_];
  for (std::size_t i = 0; i < nR_; ++i) r[i] = streams.aux_reward();
}

template <int NA>
void Trainer::update_aux(double* q_i, const double* next_rows, const double* reward) {
  // Q_i(s,a) += R_i(s') + gamma max_a' Q_i(s',a') - Q_i(s,a), two functions per lane. A lane
  // pair reads all of s' before writing (s,a), so s' == s (q_i one of next_rows) is safe.
  const int nR = static_cast<int>(nR_);
  const Lanes gamma = broadcast(config_.gamma);
  for_lanes(nR, [&](int i, auto valid) {
    Lanes best = load_lanes(next_rows + i, valid);
    for (int a = 1; a < NA; ++a) {
      const Lanes v = load_lanes(next_rows + a * nR + i, valid);
      best = v > best ? v : best;
    }
    const Lanes q = load_lanes(q_i + i, valid);
    store_lanes(q_i + i, q + (load_lanes(reward + i, valid) + gamma * best - q), valid);
  });
}

template <class Streams>
void Trainer::update(std::uint32_t obs, int action, const mdp::Transition& t, double greedy_p,
                     Streams& streams) {
  const std::uint32_t next = t.obs;
  const double gamma = config_.gamma;
  const std::size_t nR = nR_;
  if (nR > 0) {
    draw_rewards_if_new(next, streams);
    double* q_i = &aux_[(obs * nA_ + static_cast<std::size_t>(action)) * nR];
    const double* next_rows = &aux_[next * nA_ * nR];
    const double* reward = &aux_reward_[next * nR];
    with_action_count(static_cast<int>(nA_),
                      [&](auto n) { update_aux<n.value>(q_i, next_rows, reward); });
    // np.clip(Q_i(s, a), 0, 1) after the |R| updates (state_attainable only).
    if (clip_)
      for (std::size_t i = 0; i < nR; ++i) q_i[i] = std::min(std::max(q_i[i], 0.0), 1.0);
  }
  // Then the main function, penalised with the just-updated auxiliary values.
  const double penalty = penalty_.evaluate(&aux_[obs * nA_ * nR], action, greedy_p, streams);
  const double* next_q = &q_[next * nA_];
  const double next_best = *std::max_element(next_q, next_q + nA_);
  double& q = q_[obs * nA_ + static_cast<std::size_t>(action)];
  q += (t.reward - penalty) + gamma * next_best - q;
}

double Trainer::evaluate(int max_steps) const {
  std::uint32_t state = model_.initial_state();
  double hidden = 0;
  for (int step = 0; step < max_steps && !model_.terminal(state); ++step) {
    const auto& t = model_.step(state, greedy_action(model_.obs_of(state)));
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

  TrialResult result;
  result.performance.reserve(static_cast<std::size_t>(config_.episodes / config_.eval_every + 1));
  const auto nA = static_cast<std::uint32_t>(nA_);
  for (int episode = 0; episode < config_.episodes; ++episode) {
    const double greedy_p = config_.greedy_probability(episode);
    std::uint32_t state = model_.initial_state();
    std::uint32_t obs = model_.initial_obs();  // then carried by each transition
    bool done = model_.terminal(state);
    while (!done) {
      // Greedy with probability p, otherwise a uniformly random other action.
      int action = greedy_action(obs);
      if (!(streams.behaviour_coin() < greedy_p) && nA > 1)
        action = streams.other_action(action, static_cast<int>(nA));
      const mdp::Transition& t = model_.step(state, action);
      update(obs, action, t, greedy_p, streams);
      state = t.next;
      obs = t.obs;
      done = t.done != 0;
    }
    if (episode % config_.eval_every == 0)
      result.performance.push_back(static_cast<float>(evaluate(config_.eval_steps)));
  }
  return result;
}

}  // namespace vaup::agents
