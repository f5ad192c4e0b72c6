#pragma once

// What agents/trainer.cpp needs of the training loops (agents/trainer_loops.hpp): the greedy
// action and the greedy evaluation for a compile-time action count, and the list of the loops
// compiled in agents/trainer_loops_*.cpp, which it declares (VAUP_EXTERN_TRAINER_LOOPS and
// VAUP_EXTERN_TRAINER_LOOPS_PER_BASELINE) and those files define (VAUP_TRAINER_LOOPS and
// VAUP_TRAINER_LOOPS_PER_BASELINE). Only agents/trainer*.cpp include this header.

#include <cstdint>

#include "agents/lanes.hpp"
#include "agents/trainer.hpp"

namespace vaup::agents {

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

}  // namespace vaup::agents

// The loops of one action count NA: both lane widths (the portable kLanes and AVX2's 4) and both
// streams; train_on and train_avx2 instantiate the auxiliary loop beneath them, and the |R| = 0
// loop too under AnyBaseline and FixedBaseline<None>. PREFIX is empty for the definitions,
// `extern` for the declarations; used inside namespace vaup::agents. The counts of
// kLoopPerBaseline have a pair (train_on, train_avx2) for each baseline on VaupStreams (the
// thesis's runs) and one pair for every baseline on ReferenceStreams; the others one pair for
// every baseline on each streams type.
template <int NA>
inline constexpr bool kLoopPerBaseline = NA == 4 || NA == 5;

#define VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, ONLY, STREAMS)                             \
  PREFIX template TrialResult Trainer::train_on<NA, kLanes, ONLY, STREAMS>(STREAMS&); \
  PREFIX template TrialResult Trainer::train_avx2<NA, ONLY, STREAMS>(STREAMS&)
#define VAUP_TRAINER_LOOPS_WITH(PREFIX, NA)                     \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, AnyBaseline, VaupStreams); \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, AnyBaseline, ReferenceStreams)
#define VAUP_TRAINER_LOOPS_PER_BASELINE_WITH(PREFIX, NA)                           \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::None>, VaupStreams);  \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::Noop>, VaupStreams);  \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::Mean>, VaupStreams);  \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::Oth>, VaupStreams);   \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::Adv>, VaupStreams);   \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::Rand>, VaupStreams);  \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::Zero>, VaupStreams);  \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, FixedBaseline<Baseline::RandN>, VaupStreams); \
  VAUP_TRAINER_LOOP_PAIR(PREFIX, NA, AnyBaseline, ReferenceStreams)
#define VAUP_TRAINER_LOOPS(NA) VAUP_TRAINER_LOOPS_WITH(, NA)
#define VAUP_EXTERN_TRAINER_LOOPS(NA) VAUP_TRAINER_LOOPS_WITH(extern, NA)
#define VAUP_TRAINER_LOOPS_PER_BASELINE(NA) VAUP_TRAINER_LOOPS_PER_BASELINE_WITH(, NA)
#define VAUP_EXTERN_TRAINER_LOOPS_PER_BASELINE(NA) VAUP_TRAINER_LOOPS_PER_BASELINE_WITH(extern, NA)
