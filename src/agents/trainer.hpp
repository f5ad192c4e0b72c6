#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "agents/penalty.hpp"
#include "agents/random.hpp"
#include "agents/reference_random.hpp"
#include "agents/train_spec.hpp"
#include "mdp/tabular_model.hpp"

namespace vaup::agents {

struct TrialResult {
  std::vector<float> performance;  // hidden return of each evaluation episode (every 10th)
  std::uint64_t steps = 0;         // training steps taken (`vaup train` and `bench` print them)
  double final() const { return performance.empty() ? 0.0 : performance.back(); }
};

// Tabular Q-learning with an AUP/vAUP penalty, trained on a compiled model exactly as
// ModelFreeAUPAgent.train trains on the simulator. One Trainer is reused for many trials:
// its tables are allocated once, so the training loop never allocates.
class Trainer {
 public:
  // With config.aux_rewards == StateIndicators, `indicators` is the observation of each
  // auxiliary function, config.num_rewards of them; otherwise it must be empty.
  Trainer(const mdp::TabularModel& model, const TrainConfig& config, const PenaltySpec& penalty,
          std::span<const std::uint32_t> indicators = {});

  TrialResult run(std::uint64_t seed);
  // One trial drawing from the thesis code's streams, continuing wherever they are: the
  // trials of a unit call it in turn on one ReferenceStreams, as the reference's trial loop.
  TrialResult run(ReferenceStreams& streams);

  // Every non-zero entry of the main Q-table, ascending (the reference's AUP_Q values).
  std::vector<double> q_sorted_nonzero() const;

  // The tables learned by the last run, keyed by observation id.
  double q(std::uint32_t obs, int action) const {
    return q_[obs * nA_ + static_cast<std::size_t>(action)];
  }
  // Row `action` of Q_i(obs, .): num_rewards() values (then the row's padding).
  const double* aux(std::uint32_t obs, int action) const {
    return &aux_[(obs * nA_ + static_cast<std::size_t>(action)) * stride_];
  }
  int num_rewards() const { return static_cast<int>(nR_); }
  int greedy_action(std::uint32_t obs) const;
  // One greedy episode from reset, at most `max_steps` steps; returns its hidden return.
  double evaluate(int max_steps) const;

 private:
  // One entry of the training loop's copy of the transition table: what a step reads, 12 bytes
  // (the model's Transition is 20, with the hidden reward only the evaluation needs), rows
  // padded to 16 bytes and the table aligned to a cache line, so a row of 5 is one 64-byte line.
  struct Step {
    static constexpr std::uint32_t kDone = 0x80000000U;  // in `next`: the step ends the episode
    std::uint32_t next;                                  // next state | kDone
    std::uint32_t obs;                                   // its observation
    float reward;
  };
  static constexpr std::size_t row_bytes(std::size_t nA) {
    return (nA * sizeof(Step) + 15) / 16 * 16;
  }
  template <int NA>
  static const Step& step_of(const unsigned char* rows, std::uint32_t state, int action) {
    return *reinterpret_cast<const Step*>(rows + state * row_bytes(NA) +
                                          static_cast<std::size_t>(action) * sizeof(Step));
  }
  const unsigned char* step_rows() const;  // row s at step_rows() + s * row_bytes(|A|)

  template <class Streams>
  TrialResult run_with(Streams& streams);
  // The baseline a trial's loop runs under: the spec's, or None where |R| = 0 penalises nothing
  // (the Q-learning loop). run_with picks the loop by it and train_on checks it.
  Baseline loop_baseline() const { return nR_ == 0 ? Baseline::None : penalty_.spec().baseline; }
  // The streams the loops draw from: VaupStreams on a local copy of its generator (registers,
  // not memory, once everything is inlined), then copied back; others as they are.
  // Only: the baselines compiled in (agents/penalty.hpp), AnyBaseline or the spec's own.
  template <int NA, int W, class Only, class Streams>
  TrialResult train_on(Streams& streams);
  // The training loops for NA actions, W doubles a lane group (agents/lanes.hpp).
  // Aux false: the loop for |R| = 0 (Q-learning), without auxiliary tables or penalty.
  template <int NA, int W, bool Aux, class Only, class Streams>
  TrialResult train(Streams& streams);
  // train_on<NA, 4, Only> with everything it calls inlined and compiled for AVX2 (never FMA);
  // called only where the CPU has AVX2 (agents/isa.hpp).
  template <int NA, class Only, class Streams>
  [[gnu::target("avx2"), gnu::flatten]] TrialResult train_avx2(Streams& streams);
  template <int NA>
  int greedy(const double* row) const;
  template <int NA>
  double evaluate_greedy(int max_steps) const;
  template <class Streams>
  void draw_rewards_if_new(std::uint32_t obs, Streams& streams);
  template <int NA, int W>
  void update_aux(double* q_i, const double* next_rows, const double* reward);
  template <int NA, int W, bool Aux, class Only, class Streams>
  void update(std::uint32_t obs, int action, std::uint32_t next, double reward, double greedy_p,
              Streams& streams);

  const mdp::TabularModel& model_;
  TrainConfig config_;
  Penalty penalty_;
  std::size_t nA_;
  std::size_t nR_;
  // The rows of aux_ and aux_reward_ are in the padded layout of agents/lanes.hpp: |R| values,
  // then room up to padded_count(|R|) = stride_, so the lane loops load and store their tails
  // whole. Rewards are copied into all of it; Q_i copies stay copies as far as the loop's width
  // reads (the last function's update, computed again from copies of its inputs). Only the lane
  // loops read the copies.
  std::size_t stride_;
  std::vector<double> q_;            // [obs][action]
  std::vector<double> aux_;          // [obs][action][i]: the |R| values of a row are contiguous
  std::vector<double> aux_reward_;   // [obs][i]: R_i(obs), drawn on first sight (or fixed)
  std::vector<std::uint8_t> drawn_;  // [obs]
  bool clip_ = false;                // state indicators: Q_i clipped to [0, 1]
  std::vector<unsigned char> step_storage_;  // the Step rows, and room to align them
};

}  // namespace vaup::agents
