#pragma once

#include <stdexcept>
#include <type_traits>
#include <vector>

#include "agents/agent_id.hpp"
#include "agents/profile.hpp"
#include "agents/random.hpp"
#include "agents/reference_random.hpp"
#include "gridworld/action.hpp"

namespace vaup::agents {

// The baselines a compiled penalty handles: every one (AnyBaseline: the spec's, chosen at run
// time) or one fixed at compile time (FixedBaseline: the training loops of the thesis's action
// counts are compiled once for each baseline, so each holds only its own penalty's code and g++
// allocates its registers for that code alone).
struct AnyBaseline {};
template <Baseline B>
using FixedBaseline = std::integral_constant<Baseline, B>;

// Calls f(FixedBaseline<b>{}).
template <class F>
decltype(auto) with_baseline(Baseline b, F&& f) {
  switch (b) {
    case Baseline::None:
      return f(FixedBaseline<Baseline::None>{});
    case Baseline::Noop:
      return f(FixedBaseline<Baseline::Noop>{});
    case Baseline::Mean:
      return f(FixedBaseline<Baseline::Mean>{});
    case Baseline::Oth:
      return f(FixedBaseline<Baseline::Oth>{});
    case Baseline::Adv:
      return f(FixedBaseline<Baseline::Adv>{});
    case Baseline::Rand:
      return f(FixedBaseline<Baseline::Rand>{});
    case Baseline::Zero:
      return f(FixedBaseline<Baseline::Zero>{});
    case Baseline::RandN:
      return f(FixedBaseline<Baseline::RandN>{});
  }
  throw std::invalid_argument("unknown baseline");
}

struct PenaltySpec {
  Baseline baseline = Baseline::None;
  double lambda = kCodeLambda;
  AdvIndexing adv = AdvIndexing::Columns2022;
  AdvEpsilon adv_epsilon = AdvEpsilon::GreedyProbability;
  RandDraw rand = RandDraw::Shared2022;
  PenaltyScaling scaling = PenaltyScaling::MeanOfRatios;
  int randn_k = 2;                    // size of randn's random subset A'
  bool randn_include_chosen = false;  // whether A' may contain the chosen action
  // vAUP (adv)'s regularisation (thesis section 6: "artificially lowering the advantage value
  // to raise the penalty"): the baseline b_i = sum_a pi(a|s) Q_i(s, a) is multiplied by this
  // factor in [0, 1] before the deviation |Q_i(s, a) - b_i| is taken. 1 is the thesis's adv,
  // computed without the multiplication, so its bits are those of the unregularised code.
  double adv_scale = 1;
};

// The AUP/vAUP penalty of taking `action` where the auxiliary Q-values are `aux` (get_penalty in
// agents/model_free_aup.py). Holds its scratch space, so evaluating it never allocates.
class Penalty {
 public:
  // Throws std::invalid_argument for a spec that cannot work with these sizes (the Noop
  // baseline: fewer than kNothing + 1 actions, as the thesis's action-driven set).
  Penalty(const PenaltySpec& spec, int num_actions, int num_rewards);
  // The same for the ids of `actions`; the Noop baseline also needs the set to have NOTHING.
  Penalty(const PenaltySpec& spec, gridworld::ActionSet actions, int num_rewards);

  // `aux` holds num_actions rows of num_rewards values: row a is Q_i(s, a) for every i.
  // `greedy_probability` is the behaviour policy's current chance of the greedy action.
  // This and evaluate() dispatch on the run-time action count to evaluate_w, once for every
  // count the sets have; the training loops call evaluate_w for their own count instead. Both
  // are defined in agents/penalty_lanes.hpp, so only a file that calls them (the penalty's
  // tests) compiles the eleven counts' code.
  double operator()(const double* aux, int action, double greedy_probability, Rng& rng);
  // The same with the random calls made on `streams` (VaupStreams or ReferenceStreams).
  template <class Streams>
  double evaluate(const double* aux, int action, double greedy_probability, Streams& streams);
  // The same computed W doubles at a time (agents/lanes.hpp) for NA == num_actions actions, a
  // compile-time count: each training loop inlines only its own count's baselines, not every
  // count's through a run-time switch. Every W gives the same bits. Defined in
  // agents/penalty_lanes.hpp, for the trainer's loops to inline. Padded: `aux`'s rows are in
  // the padded layout of agents/lanes.hpp (padded_count(num_rewards) values, the spare ones
  // copies of the last function), as the trainer keeps them; else num_rewards values a row.
  // Only: AnyBaseline, or FixedBaseline<B> where the spec's baseline is B (or None where
  // num_rewards is 0); not checked here: a fixed Only computes B's penalty whatever the spec
  // says (Trainer::train_on checks it once a trial).
  template <int W, int NA, bool Padded, class Only = AnyBaseline, class Streams>
  double evaluate_w(const double* aux, int action, double greedy_probability, Streams& streams);

  const PenaltySpec& spec() const { return spec_; }
  // The baselines b_i of the last evaluation (for tests and inspection).
  const double* last_baselines() const { return last_baselines_; }

 private:
  // The numpy-ordered sum of the n penalty terms term(i, valid) yields W at a time.
  template <int W, bool Padded, class Term>
  double sum_of_terms(int n, Term&& term);

  PenaltySpec spec_;
  int num_actions_;
  int num_rewards_;
  const double* last_baselines_ = nullptr;
  std::vector<double> baseline_;
  std::vector<double> term_;
  std::vector<int> rows_;
};

}  // namespace vaup::agents
