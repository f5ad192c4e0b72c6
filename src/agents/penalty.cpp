#include "agents/penalty.hpp"

#include "agents/action_count.hpp"
#include "agents/lanes.hpp"
#include "agents/numpy_sum.hpp"
#include "gridworld/action.hpp"

#include <numeric>
#include <stdexcept>
#include <string>

namespace vaup::agents {

namespace {
using gridworld::kNothing;

// b_i = (sum over the rows of Q_i(s, row)) / count: summed in row order per function, then
// divided, as np.mean does for a handful of actions. Dividing by a power of two is the exact
// multiplication by its inverse (both round the same real number), which is far cheaper.
template <int Count>
void mean_of_rows(const double* aux, int nR, const int* rows, double* b) {
  const double* row[Count];
  for (int k = 0; k < Count; ++k) row[k] = aux + rows[k] * nR;
  constexpr bool power_of_two = (Count & (Count - 1)) == 0;
  const Lanes n = broadcast(Count), inverse = broadcast(1.0 / Count);
  for_lanes(nR, [&](int i, auto valid) {
    Lanes sum = load_lanes(row[0] + i, valid);
    for (int k = 1; k < Count; ++k) sum += load_lanes(row[k] + i, valid);
    store_lanes(b + i, power_of_two ? sum * inverse : sum / n, valid);
  });
}

void mean_of_rows(const double* aux, int nR, const int* rows, int count, double* b) {
  with_action_count(count, [&](auto n) { mean_of_rows<n.value>(aux, nR, rows, b); });
}

// The adv baseline b_i = sum_a pi(a|s) Q_i(s, a), pi high (1 - eps + eps/|A|) on the argmax and
// low (eps/|A|) elsewhere. `columns` (2022): pi[:, tuple(argmax per row)] = high, so an action
// is high in every row as soon as it is the argmax of any one row; otherwise (2023)
// pi[i, argmax_i] = high, a proper epsilon-greedy distribution per row. Each b_i adds its |A|
// products in action order from 0.
//
// numpy's argmax is the first action reaching the maximum. With the prefix maxima
// m_a = max(Q_i(s, 0..a)), reached_a = [m_a == max] is 0 up to the argmax and 1 from it on,
// so the argmax is the one action where reached steps from 0 to 1. Counting reached_a over the
// functions, action a is the argmax of count_a - count_(a-1) of them. All of it is plain lane
// arithmetic (max, compare, and, add), which g++ keeps in vector registers.
template <int NA>
void adv_baseline(const double* aux, int nR, double low, double high, bool columns, double* b) {
  const Lanes low2 = broadcast(low), high2 = broadcast(high), zero = broadcast(0),
              one = broadcast(1);
  Lanes reached_count[NA] = {};
  auto rows_at = [&](int i, auto valid, Lanes* q) {
    for (int a = 0; a < NA; ++a) q[a] = load_lanes(aux + a * nR + i, valid);
  };
  for_lanes(nR, [&](int i, auto valid) {
    Lanes q[NA], prefix_max[NA];
    rows_at(i, valid, q);
    prefix_max[0] = q[0];
    for (int a = 1; a < NA; ++a)
      prefix_max[a] = q[a] > prefix_max[a - 1] ? q[a] : prefix_max[a - 1];
    const Lanes best = prefix_max[NA - 1];
    Lanes sum = zero, reached_before = zero;
    for (int a = 0; a < NA; ++a) {
      const Lanes reached = select_lanes(prefix_max[a] == best, one, zero);
      reached_count[a] += reached;
      if (!columns) {
        // 2023: high exactly where reached steps up, a per-function argmax.
        sum += q[a] * select_lanes(reached > reached_before, high2, low2);
        reached_before = reached;
      }
    }
    if (!columns) store_lanes(b + i, sum, valid);
  });
  if (!columns) return;
  Lanes weight[NA];
  double counted_before = 0;
  for (int a = 0; a < NA; ++a) {
    const double counted = reached_count[a][0] + reached_count[a][1];
    weight[a] = counted > counted_before ? high2 : low2;
    counted_before = counted;
  }
  for_lanes(nR, [&](int i, auto valid) {
    Lanes q[NA];
    rows_at(i, valid, q);
    Lanes sum = zero;
    for (int a = 0; a < NA; ++a) sum += q[a] * weight[a];
    store_lanes(b + i, sum, valid);
  });
}

}  // namespace

Penalty::Penalty(const PenaltySpec& spec, int num_actions, int num_rewards)
    : spec_(spec),
      num_actions_(num_actions),
      num_rewards_(num_rewards),
      baseline_(static_cast<std::size_t>(num_rewards)),
      term_(static_cast<std::size_t>(num_rewards)),
      rows_(static_cast<std::size_t>(num_actions)) {
  if (spec.baseline == Baseline::Noop && num_actions <= kNothing)
    throw std::invalid_argument(
        "model-free AUP compares against NOTHING, which the action-driven "
        "action set does not have");
  if (spec.baseline == Baseline::RandN) {
    const int pool = spec.randn_include_chosen ? num_actions : num_actions - 1;
    if (spec.randn_k < 1 || spec.randn_k > pool)
      throw std::invalid_argument("randn subset size k = " + std::to_string(spec.randn_k) +
                                  " must be in 1.." + std::to_string(pool));
  }
  if (num_actions < 2) throw std::invalid_argument("the penalties need at least two actions");
  if (num_actions > 5)
    throw std::invalid_argument("the penalties take at most the 5 gridworld actions, not " +
                                std::to_string(num_actions));
}

template <class Streams>
double Penalty::evaluate(const double* aux, int action, double greedy_probability,
                         Streams& streams) {
  if (spec_.baseline == Baseline::None || num_rewards_ == 0) return 0;
  const int nA = num_actions_;
  const int nR = num_rewards_;
  double* b = baseline_.data();
  int* rows = rows_.data();
  const double* baseline = b;  // the b_i; single-row baselines point into `aux`

  switch (spec_.baseline) {
    case Baseline::None:
      return 0;
    case Baseline::Noop:
      baseline = aux + kNothing * nR;
      break;
    case Baseline::Mean:
      std::iota(rows, rows + nA, 0);
      mean_of_rows(aux, nR, rows, nA, b);
      break;
    case Baseline::Oth: {
      int n = 0;
      for (int a = 0; a < nA; ++a)
        if (a != action) rows[n++] = a;
      mean_of_rows(aux, nR, rows, n, b);
      break;
    }
    case Baseline::Adv: {
      const double eps = spec_.adv_epsilon == AdvEpsilon::GreedyProbability
                             ? greedy_probability
                             : 1.0 - greedy_probability;
      const double low = eps / nA;
      const double high = 1 - eps + eps / nA;
      const bool columns = spec_.adv == AdvIndexing::Columns2022;
      with_action_count(nA, [&](auto n) { adv_baseline<n.value>(aux, nR, low, high, columns, b); });
      break;
    }
    case Baseline::Rand: {
      // An action other than `action`, uniformly (vaup: drawn from nA-1, skipping `action`).
      if (spec_.rand == RandDraw::Shared2022) {
        baseline = aux + streams.rand_shared(action, nA) * nR;
      } else {
        for (int i = 0; i < nR; ++i) b[i] = aux[streams.rand_per_function(action, nA) * nR + i];
      }
      break;
    }
    case Baseline::Zero:
      for (int i = 0; i < nR; ++i) b[i] = 0;
      break;
    case Baseline::RandN: {
      int n = 0;
      for (int a = 0; a < nA; ++a)
        if (spec_.randn_include_chosen || a != action) rows[n++] = a;
      // Partial Fisher-Yates: the first k entries become a uniform random k-subset.
      if constexpr (requires { streams.below(1); }) {
        for (int k = 0; k < spec_.randn_k; ++k) {
          const int j = k + streams.below(n - k);
          std::swap(rows[k], rows[j]);
        }
      } else {
        throw std::invalid_argument("vaup-randn is not in the reference code: no --rng reference");
      }
      mean_of_rows(aux, nR, rows, spec_.randn_k, b);
      break;
    }
  }

  last_baselines_ = baseline;
  const double* taken = aux + action * nR;
  const Lanes zero = broadcast(0), one = broadcast(1);
  if (spec_.scaling == PenaltyScaling::MeanOfRatios) {
    // np.average(np.divide(abs(diff), scale)) with scale = b, 1 where b == 0.
    auto ratio = [&](int i, auto valid) {
      const Lanes q = load_lanes(taken + i, valid), base = load_lanes(baseline + i, valid);
      return abs_lanes(q - base) / select_lanes(base == zero, one, base);
    };
    return spec_.lambda * (sum_of_terms(nR, ratio) / nR);
  }
  auto diff = [&](int i, auto valid) {
    return abs_lanes(load_lanes(taken + i, valid) - load_lanes(baseline + i, valid));
  };
  return spec_.lambda / nR * sum_of_terms(nR, diff);
}

template <class Term>
double Penalty::sum_of_terms(int n, Term&& term) {
  if (n > 128) {  // numpy halves such sums; store the terms and sum them as it does
    for_lanes(n, [&](int i, auto valid) { store_lanes(term_.data() + i, term(i, valid), valid); });
    return numpy_sum(term_.data(), static_cast<std::size_t>(n));
  }
  // numpy_sum of the terms as they are made, two at a time: the same additions in the same
  // order (sequential below 8; else eight partial sums over whole blocks of 8, then the rest).
  const std::integral_constant<int, 2> pair;
  auto add_in_order = [&](double& res, int from) {
    for (int i = from; i < n; i += 2) {
      if (i + 2 <= n) {
        const Lanes t = term(i, pair);
        res += t[0];
        res += t[1];
      } else {
        res += term(i, std::integral_constant<int, 1>{})[0];
      }
    }
  };
  double res = 0;
  if (n < 8) {
    add_in_order(res, 0);
    return res;
  }
  Lanes partial[4];
  for (int c = 0; c < 4; ++c) partial[c] = term(2 * c, pair);
  const int blocks_end = n - n % 8;
  for (int i = 8; i < blocks_end; i += 8)
    for (int c = 0; c < 4; ++c) partial[c] += term(i + 2 * c, pair);
  res = ((partial[0][0] + partial[0][1]) + (partial[1][0] + partial[1][1])) +
        ((partial[2][0] + partial[2][1]) + (partial[3][0] + partial[3][1]));
  add_in_order(res, blocks_end);
  return res;
}

template double Penalty::evaluate(const double*, int, double, VaupStreams&);
template double Penalty::evaluate(const double*, int, double, ReferenceStreams&);

}  // namespace vaup::agents
