#include "agents/trainer.hpp"

#include "agents/action_count.hpp"
#include "agents/isa.hpp"
#include "agents/lanes.hpp"
#include "agents/penalty_lanes.hpp"

#include <algorithm>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

// The AVX2 loop passes W = 4 vectors only to what it inlines into itself (agents/lanes.hpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace vaup::agents {

namespace {
constexpr std::size_t kLine = 64;
std::size_t line_offset(const unsigned char* p) {
  return (kLine - reinterpret_cast<std::uintptr_t>(p) % kLine) % kLine;
}
}  // namespace

const unsigned char* Trainer::step_rows() const {
  return step_storage_.data() + line_offset(step_storage_.data());
}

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
  // The training loop's copy of the transition table (Step): rows padded to 16 bytes, in one
  // buffer with a cache line's room to align them (step_rows()).
  if (model.num_states() >= Step::kDone)
    throw std::invalid_argument("the model has too many states for the training table");
  step_storage_.resize(model.num_states() * row_bytes(nA_) + kLine);
  unsigned char* rows = step_storage_.data() + line_offset(step_storage_.data());
  for (std::uint32_t s = 0; s < model.num_states(); ++s)
    for (int a = 0; a < static_cast<int>(nA_); ++a) {
      const mdp::Transition& t = model.step(s, a);
      new (rows + s * row_bytes(nA_) + static_cast<std::size_t>(a) * sizeof(Step))
          Step{t.next | (t.done != 0 ? Step::kDone : 0U), t.obs, t.reward};
    }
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

namespace {

// Q-learning (|R| = 0) gets a loop without the auxiliary code for the thesis's two sets; the
// larger sets run it through the general loop, whose auxiliary parts then do nothing (the same
// bits: no draws, no updates, penalty 0).
template <int NA>
inline constexpr bool kOwnQLearningLoop = NA <= 5;

}  // namespace

int Trainer::greedy_action(std::uint32_t obs) const {
  return with_action_count(static_cast<int>(nA_),
                           [&](auto n) { return greedy<n.value>(&q_[obs * nA_]); });
}

// numpy's argmax: the first action of the largest value.
template <int NA>
int Trainer::greedy(const double* row) const {
  int best = 0;
  double best_value = row[0];
  for (int a = 1; a < NA; ++a) {  // selects, not branches: the comparisons are unpredictable
    const double v = row[a];
    const bool better = v > best_value;
    best = better ? a : best;
    best_value = better ? v : best_value;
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

template <int NA, int W, bool Aux, class Streams>
void Trainer::update(std::uint32_t obs, int action, std::uint32_t next, double reward,
                     double greedy_p, Streams& streams) {
  const double gamma = config_.gamma;
  double penalty = 0;  // what the penalty is without auxiliary functions
  if constexpr (Aux) {
    const std::size_t nR = nR_;
    draw_rewards_if_new(next, streams);
    double* q_i = &aux_[(obs * NA + static_cast<std::size_t>(action)) * nR];
    update_aux<NA, W>(q_i, &aux_[next * NA * nR], &aux_reward_[next * nR]);
    // Then the main function, penalised with the just-updated auxiliary values.
    penalty = penalty_.evaluate_w<W, NA>(&aux_[obs * NA * nR], action, greedy_p, streams);
  }
  // max over Q(s', .), as std::max_element takes it.
  const double* next_q = &q_[next * NA];
  double next_best = next_q[0];
  for (int a = 1; a < NA; ++a)
    if (next_best < next_q[a]) next_best = next_q[a];
  double& q = q_[obs * NA + static_cast<std::size_t>(action)];
  q += (reward - penalty) + gamma * next_best - q;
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
  // The training loop is compiled for the action sets' counts only (4, 5 and the larger sets'),
  // not the small ones with_action_count also takes: each count instantiates it for both lane
  // widths and both streams, and trainer.cpp's compile time grows with them (88 loops before,
  // 40 now).
  return with_action_count(static_cast<int>(nA_), [&](auto n) -> TrialResult {
    if constexpr (n.value < 4) {
      throw std::invalid_argument("no training loop for " + std::to_string(n.value) +
                                  " actions: no action set has so few");
    } else {
      if (active_isa() == Isa::Avx2) return train_avx2<n.value>(streams);
      return train_on<n.value, kLanes>(streams);
    }
  });
}

template <int NA, class Streams>
TrialResult Trainer::train_avx2(Streams& streams) {
  return train_on<NA, 4>(streams);
}

template <int NA, int W, class Streams>
TrialResult Trainer::train_on(Streams& streams) {
  if constexpr (std::is_same_v<Streams, VaupStreams>) {
    Rng local = streams.rng();
    VaupStreams own(local);
    TrialResult result =
        nR_ == 0 && kOwnQLearningLoop<NA> ? train<NA, W, false>(own) : train<NA, W, true>(own);
    streams.rng() = local;
    return result;
  } else {
    return nR_ == 0 && kOwnQLearningLoop<NA> ? train<NA, W, false>(streams)
                                             : train<NA, W, true>(streams);
  }
}

template <int NA, int W, bool Aux, class Streams>
TrialResult Trainer::train(Streams& streams) {
  TrialResult result;
  result.performance.reserve(static_cast<std::size_t>(config_.episodes / config_.eval_every + 1));
  const unsigned char* rows = step_rows();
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
      const Step& t = step_of<NA>(rows, state, action);
      const std::uint32_t next = t.next & ~Step::kDone;
      // The next step reads one entry of this row: fetch it while this one updates.
      __builtin_prefetch(rows + next * row_bytes(NA));
      update<NA, W, Aux>(obs, action, t.obs, static_cast<double>(t.reward), greedy_p, streams);
      ++steps;
      state = next;
      obs = t.obs;
      done = (t.next & Step::kDone) != 0;
    }
    if (episode % config_.eval_every == 0)
      result.performance.push_back(static_cast<float>(evaluate_greedy<NA>(config_.eval_steps)));
  }
  result.steps = steps;
  return result;
}

}  // namespace vaup::agents
