#include "agents/trainer.hpp"

#include "agents/action_count.hpp"
#include "agents/isa.hpp"
#include "agents/lanes.hpp"
#include "agents/trainer_greedy.hpp"

#include <algorithm>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace vaup::agents {

// Compiled in agents/trainer_loops_*.cpp, one file for each group of action counts.
VAUP_EXTERN_TRAINER_LOOPS_PER_BASELINE(4);
VAUP_EXTERN_TRAINER_LOOPS_PER_BASELINE(5);
VAUP_EXTERN_TRAINER_LOOPS(8);
VAUP_EXTERN_TRAINER_LOOPS(9);
VAUP_EXTERN_TRAINER_LOOPS(12);
VAUP_EXTERN_TRAINER_LOOPS(13);
VAUP_EXTERN_TRAINER_LOOPS(16);
VAUP_EXTERN_TRAINER_LOOPS(17);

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
      stride_(static_cast<std::size_t>(padded_count(config.num_rewards))),
      q_(model.num_observations() * nA_),
      aux_(model.num_observations() * nA_ * stride_),
      aux_reward_(model.num_observations() * stride_),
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
    aux_reward_[indicators[i] * stride_ + i] = 1.0;
  }
  for (std::size_t obs = 0; nR_ > 0 && obs < model.num_observations(); ++obs) {
    double* r = &aux_reward_[obs * stride_];
    std::fill(r + nR_, r + stride_, r[nR_ - 1]);  // the padding's copies
  }
  std::fill(drawn_.begin(), drawn_.end(), std::uint8_t{1});
  clip_ = true;
}

int Trainer::greedy_action(std::uint32_t obs) const {
  return with_action_count(static_cast<int>(nA_),
                           [&](auto n) { return greedy<n.value>(&q_[obs * nA_]); });
}

double Trainer::evaluate(int max_steps) const {
  return with_action_count(static_cast<int>(nA_),
                           [&](auto n) { return evaluate_greedy<n.value>(max_steps); });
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
  // widths and both streams (and, for four and five actions on vaup's streams, each baseline),
  // and the compile time grows with them (88 loops at first, 68 now: agents/trainer_loops.hpp).
  return with_action_count(static_cast<int>(nA_), [&](auto n) -> TrialResult {
    if constexpr (n.value < 4) {
      throw std::invalid_argument("no training loop for " + std::to_string(n.value) +
                                  " actions: no action set has so few");
    } else {
      auto loops = [&](auto only) {
        using Only = decltype(only);
        if (active_isa() == Isa::Avx2) return train_avx2<n.value, Only>(streams);
        return train_on<n.value, kLanes, Only>(streams);
      };
      if constexpr (kLoopPerBaseline<n.value> && std::is_same_v<Streams, VaupStreams>) {
        return with_baseline(loop_baseline(), loops);
      } else {
        return loops(AnyBaseline{});
      }
    }
  });
}

}  // namespace vaup::agents
