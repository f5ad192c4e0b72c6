#pragma once

// The training loops of Trainer (agents/trainer.hpp), for the files that compile them: each
// agents/trainer_loops_*.cpp instantiates the loops of its action counts (VAUP_TRAINER_LOOPS or
// VAUP_TRAINER_LOOPS_PER_BASELINE, agents/trainer_greedy.hpp), so the 68 loops (22 for each of the
// four and five actions, which have one for each baseline; 4 for each larger count) compile in
// several small translation units, in parallel, instead of one that took 4-5 minutes. Only those
// files include this header.

#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "agents/lanes.hpp"
#include "agents/penalty_lanes.hpp"
#include "agents/trainer.hpp"
#include "agents/trainer_greedy.hpp"

// The AVX2 loop passes W = 4 vectors only to what it inlines into itself (agents/lanes.hpp), so
// -Wpsabi's ABI note does not apply: off for this header's loops (pushed and popped, so it
// stays on in whatever includes it), and off in each trainer_loops_*.cpp for the explicit
// instantiations, where g++ warns.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace vaup::agents {

namespace trainer_loops {
// Q-learning (|R| = 0) gets a loop without the auxiliary code for the thesis's two sets; the
// larger sets run it through the general loop, whose auxiliary parts then do nothing (the same
// bits: no draws, no updates, penalty 0).
template <int NA>
inline constexpr bool kOwnQLearningLoop = NA <= 5;
}  // namespace trainer_loops

template <class Streams>
void Trainer::draw_rewards_if_new(std::uint32_t obs, Streams& streams) {
  if (drawn_[obs]) return;
  drawn_[obs] = 1;
  double* r = &aux_reward_[obs * stride_];
  for (std::size_t i = 0; i < nR_; ++i) r[i] = streams.aux_reward();
  for (std::size_t i = nR_; i < stride_; ++i) r[i] = r[nR_ - 1];  // the padding's copies
}

template <int NA, int W>
void Trainer::update_aux(double* q_i, const double* next_rows, const double* reward) {
  // Q_i(s,a) += R_i(s') + gamma max_a' Q_i(s',a') - Q_i(s,a), W functions a lane group, then
  // np.clip(Q_i(s, a), 0, 1) (state_attainable only; per function, so the same as clipping
  // after all |R| updates). A group reads all of s' before writing (s,a), and later groups
  // read only functions not yet written, so s' == s (q_i one of next_rows) is safe. The rows
  // are padded: a tail group also updates the padding, from copies, into copies.
  using L = LanesOf<W>;
  const int nR = static_cast<int>(nR_), stride = static_cast<int>(stride_);
  const L gamma = broadcast_w<W>(config_.gamma), zero = broadcast_w<W>(0.0),
          one = broadcast_w<W>(1.0);
  const bool clip = clip_;
  for_whole_lanes<W, true>(nR, [&](int i, auto valid) {
    L best = load_lanes<W>(next_rows + i, valid);
    for (int a = 1; a < NA; ++a) {
      const L v = load_lanes<W>(next_rows + a * stride + i, valid);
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

template <int NA, int W, bool Aux, class Only, class Streams>
void Trainer::update(std::uint32_t obs, int action, std::uint32_t next, double reward,
                     double greedy_p, Streams& streams) {
  const double gamma = config_.gamma;
  double penalty = 0;  // what the penalty is without auxiliary functions
  if constexpr (Aux) {
    const std::size_t stride = stride_;
    draw_rewards_if_new(next, streams);
    double* q_i = &aux_[(obs * NA + static_cast<std::size_t>(action)) * stride];
    update_aux<NA, W>(q_i, &aux_[next * NA * stride], &aux_reward_[next * stride]);
    // Then the main function, penalised with the just-updated auxiliary values.
    penalty =
        penalty_.evaluate_w<W, NA, true, Only>(&aux_[obs * NA * stride], action, greedy_p, streams);
  }
  // max over Q(s', .), as std::max_element takes it.
  const double* next_q = &q_[next * NA];
  double next_best = next_q[0];
  for (int a = 1; a < NA; ++a)
    if (next_best < next_q[a]) next_best = next_q[a];
  double& q = q_[obs * NA + static_cast<std::size_t>(action)];
  q += (reward - penalty) + gamma * next_best - q;
}

template <int NA, class Only, class Streams>
TrialResult Trainer::train_avx2(Streams& streams) {
  return train_on<NA, 4, Only>(streams);
}

template <int NA, int W, class Only, class Streams>
TrialResult Trainer::train_on(Streams& streams) {
  // |R| = 0 runs the loop without auxiliary code (where there is one), under AnyBaseline or
  // Baseline::None, as which the loops fixed for a baseline take it (Trainer::run_with).
  constexpr bool q_learning_loop =
      trainer_loops::kOwnQLearningLoop<NA> &&
      (std::is_same_v<Only, AnyBaseline> || std::is_same_v<Only, FixedBaseline<Baseline::None>>);
  if constexpr (!std::is_same_v<Only, AnyBaseline>) {
    if (Only::value != loop_baseline())
      throw std::logic_error("a training loop compiled for another baseline");
  }
  auto loop = [&](auto& s) {
    if constexpr (q_learning_loop) {
      if (nR_ == 0) return train<NA, W, false, Only>(s);
    }
    return train<NA, W, true, Only>(s);
  };
  if constexpr (std::is_same_v<Streams, VaupStreams>) {
    Rng local = streams.rng();
    VaupStreams own(local);
    TrialResult result = loop(own);
    streams.rng() = local;
    return result;
  } else {
    return loop(streams);
  }
}

template <int NA, int W, bool Aux, class Only, class Streams>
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
      update<NA, W, Aux, Only>(obs, action, t.obs, static_cast<double>(t.reward), greedy_p,
                               streams);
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

#pragma GCC diagnostic pop
