#pragma once

// The body of Penalty::evaluate for a lane width W (agents/lanes.hpp) and an action count NA.
// Included by agents/trainer_loops.hpp, whose training loops inline it (the portable width and
// AVX2's W = 4), and by the penalty's tests, the only callers of the run-time dispatch
// (Penalty::evaluate and operator()). Every W gives the same bits: each b_i and each term is
// computed per function, and the sum of the terms keeps numpy's order whatever the width.

#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "agents/action_count.hpp"
#include "agents/lanes.hpp"
#include "agents/numpy_sum.hpp"
#include "agents/penalty.hpp"
#include "agents/random.hpp"
#include "agents/reference_random.hpp"
#include "gridworld/action.hpp"

// W = 4 vectors pass by value only between functions that the AVX2 training loop inlines into
// itself (gnu::flatten), never across differently compiled code; see agents/lanes.hpp.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
// The lane functors below yield W = 4 vectors: inlined always, as agents/lanes.hpp's functions,
// also where the caller is generic code (tests call the W = 4 code outside the AVX2 loops).
#define VAUP_LANE_FUNCTOR __attribute__((always_inline))

namespace vaup::agents {

namespace penalty_lanes {

// b_i = (sum over the rows of Q_i(s, row)) / count: summed in row order per function, then
// divided, as np.mean does for a handful of actions. Dividing by a power of two is the exact
// multiplication by its inverse (both round the same real number), which is far cheaper.
// A lane functor: called with (i, valid) it stores the group's b_i at b + i (last_baselines)
// and yields them, so the penalty's terms take them as they are made (Penalty::evaluate_w).
template <int W, int Count>
inline auto mean_lanes(const double* aux, int stride, const int* rows, double* b) {
  struct Rows {
    const double* at[Count];
  } row;
  for (int k = 0; k < Count; ++k) row.at[k] = aux + rows[k] * stride;
  return [row, b](int i, auto valid) VAUP_LANE_FUNCTOR {
    constexpr bool power_of_two = (Count & (Count - 1)) == 0;
    auto sum = load_lanes<W>(row.at[0] + i, valid);
    for (int k = 1; k < Count; ++k) sum += load_lanes<W>(row.at[k] + i, valid);
    const auto mean =
        power_of_two ? sum * broadcast_w<W>(1.0 / Count) : sum / broadcast_w<W>(Count);
    store_lanes<W>(b + i, mean, valid);
    return mean;
  };
}

// All of b at once, for a run-time count in 1..Max (randn's k): only the counts up to Max are
// compiled.
template <int W, bool Padded, int Max>
inline void mean_of_rows(const double* aux, int nR, int stride, const int* rows, int count,
                         double* b) {
  [&]<int... K>(std::integer_sequence<int, K...>) {
    const bool found =
        ((count == K + 1
              ? (for_whole_lanes<W, Padded>(nR, mean_lanes<W, K + 1>(aux, stride, rows, b)), true)
              : false) ||
         ...);
    if (!found) throw std::invalid_argument("mean over " + std::to_string(count) + " rows");
  }
  (std::make_integer_sequence<int, Max>{});
}

// The adv baseline b_i = sum_a pi(a|s) Q_i(s, a), pi high (1 - eps + eps/|A|) on the argmax and
// low (eps/|A|) elsewhere. Columns (2022): pi[:, tuple(argmax per row)] = high, so an action is
// high in every row as soon as it is the argmax of any one row; otherwise (2023)
// pi[i, argmax_i] = high, a proper epsilon-greedy distribution per row. Each b_i adds its |A|
// products in action order from 0.
//
// numpy's argmax is the first action reaching the maximum (Q values are finite; numpy would
// take a first NaN). For the columns, each lane keeps bit a of the action a that first reached
// its running maximum (a blend on a strict greater, beside the running max), and ORs it into
// one accumulator: the set of argmaxes in one register (spare tail lanes repeat a real function,
// adding no new bit). Summing per-action counts instead held |A| accumulators, more than the 16
// AVX2 registers leave beside the rows, so g++ kept most of them on the stack, each a
// store-to-load chain through every lane group (measured: vAUP adv 6% slower where that spilled
// 4 of the 5 instead of 2). Taking the columns from the rows' reached steps below, as bits
// (r & ~(r << 1) of the reached set), costs about 10 more instructions a lane group.
// For the rows (2023), with the prefix maxima m_a = max(Q_i(s, 0..a)), reached_a = [m_a == max]
// is 0 up to the argmax and 1 from it on, so the argmax is the one action where reached steps
// from 0 to 1, and its weight is picked as its product is added. All of it is plain lane
// arithmetic (max, compare, blend, or).
//
// Both are lane functors as mean_lanes: b_i of the group at i, stored at b + i and yielded (the
// caller fills b with them and takes it as a row). The columns' first pass over all functions
// (the argmax set) is made when the functor is made.
template <int W, bool Padded, int NA>
inline auto adv_columns_lanes(const double* aux, int nR, int stride, double low, double high,
                              double* b) {
  static_assert(NA <= 63, "the argmax set is a 64-bit mask");
  using L = LanesOf<W>;
  using M = MaskOf<W>;
  M argmaxes{};  // bit a set in some lane iff a is some function's argmax
  for_whole_lanes<W, Padded>(nR, [&](int i, auto valid) {
    L best = load_lanes<W>(aux + i, valid);
    M bit = broadcast_mask<W>(1);
    for (int a = 1; a < NA; ++a) {
      const L q = load_lanes<W>(aux + a * stride + i, valid);
      const M higher = q > best;  // strictly: the first action of the maximum keeps it
      bit = select_mask<W>(higher, broadcast_mask<W>(1LL << a), bit);
      best = q > best ? q : best;
    }
    argmaxes |= bit;
  });
  long long set = 0;
  for (int k = 0; k < W; ++k) set |= argmaxes[k];
  struct Weights {
    L of[NA];
  } weight;
  const L low_w = broadcast_w<W>(low), high_w = broadcast_w<W>(high);
  for (int a = 0; a < NA; ++a) weight.of[a] = (set >> a & 1) != 0 ? high_w : low_w;
  return [aux, stride, weight, b](int i, auto valid) VAUP_LANE_FUNCTOR {
    L sum = broadcast_w<W>(0);
    for (int a = 0; a < NA; ++a) sum += load_lanes<W>(aux + a * stride + i, valid) * weight.of[a];
    store_lanes<W>(b + i, sum, valid);
    return sum;
  };
}

template <int W, int NA>
inline auto adv_rows_lanes(const double* aux, int stride, double low, double high, double* b) {
  using L = LanesOf<W>;
  using M = MaskOf<W>;
  const L low_w = broadcast_w<W>(low), high_w = broadcast_w<W>(high);
  return [aux, stride, low_w, high_w, b](int i, auto valid) VAUP_LANE_FUNCTOR {
    L q[NA], prefix_max[NA];
    for (int a = 0; a < NA; ++a) q[a] = load_lanes<W>(aux + a * stride + i, valid);
    prefix_max[0] = q[0];
    for (int a = 1; a < NA; ++a)
      prefix_max[a] = q[a] > prefix_max[a - 1] ? q[a] : prefix_max[a - 1];
    const L best = prefix_max[NA - 1];
    // 2023: high exactly where reached steps up, a per-function argmax.
    L sum = broadcast_w<W>(0);
    M reached_before{};
    for (int a = 0; a < NA; ++a) {
      const M reached = prefix_max[a] == best;
      sum += q[a] * select_lanes<W>(reached & ~reached_before, high_w, low_w);
      reached_before = reached;
    }
    store_lanes<W>(b + i, sum, valid);
    return sum;
  };
}

// vaup's rand (2023) baselines for the thesis's two action counts, W functions a lane group:
// b_i = Q_i(s, a'_i), a'_i = skip(below(NA - 1), action) drawn per function in function order,
// as VaupStreams::rand_per_function draws them one by one. Each lane group steps the xoshiro
// state once for each of its functions, straight into a vector's lanes, and scrambles the W
// words at once (the words sent through a buffer instead, stored one by one and loaded W at
// once, took 9.5% fewer instructions than the one-by-one draws in Options rand 2023 and 5.6%
// more time, likely a failed store-to-load forward); then per lane Lemire's bounded
// draw (Rng::below) is read off the word's bits and picks a'_i's row by blends, without an index
// per function:
// - NA = 5, below(4) = ((x >> 32) * 4) >> 32 = x >> 62, never rejected (2^32 mod 4 = 0): bit 63
//   of x is the draw's bit 1, bit 62 its bit 0;
// - NA = 4, below(3) = m >> 32 with m = (x >> 32) * 3 (bits 33 and 32 its bits), rejected and
//   drawn again where m's low 32 bits are below 2^32 mod 3 = 1, i.e. where x >> 32 == 0: a chance
//   of 2^-32 a word. Then the stream is put back and the caller draws the step's |R| again one
//   by one, as rand_per_function would have.
// Returns false in that case (the stream as it was), true with b filled. A tail group's spare
// lanes copy its last word, so they pick the last function's row.
template <int W, bool Padded, int NA>
inline bool rand_rows_per_function(const double* aux, int nR, int stride, int action, Rng& rng,
                                   double* b) {
  static_assert(NA == 4 || NA == 5, "the blends spell out the draws below 3 and 4");
  using L = LanesOf<W>;
  using M = MaskOf<W>;
  using U = WordsOf<W>;
  const Rng before = rng;
  const double* other[NA - 1];  // the row of each draw r: r, or r + 1 from `action` on
  for (int r = 0; r < NA - 1; ++r) other[r] = aux + VaupStreams::skip(r, action) * stride;
  const M zero{};
  M rejected{};
  for_lanes<W, Padded>(nR, [&](int i, auto valid) {
    constexpr int drawn = decltype(valid)::value;  // this group's functions
    U raw;
    for (int k = 0; k < W; ++k) raw[k] = k < drawn ? rng.next_raw() : raw[drawn - 1];
    const U x = Rng::scramble(raw);
    auto row = [&](int r) { return load_lanes<W>(other[r] + i, valid); };
    if constexpr (NA == 5) {
      const M bit1 = reinterpret_cast<M>(x) < zero, bit0 = reinterpret_cast<M>(x << 1) < zero;
      const L low = select_lanes<W>(bit0, row(1), row(0)),
              high = select_lanes<W>(bit0, row(3), row(2));
      store_lanes<W>(b + i, select_lanes<W>(bit1, high, low), valid);
    } else {
      const U top = x >> 32, m = (top << 1) + top;  // (x >> 32) * 3, below 3 * 2^32
      rejected |= reinterpret_cast<M>(top) == zero;
      const M bit1 = reinterpret_cast<M>(m << 30) < zero,
              bit0 = reinterpret_cast<M>(m << 31) < zero;
      store_lanes<W>(b + i, select_lanes<W>(bit1, row(2), select_lanes<W>(bit0, row(1), row(0))),
                     valid);
    }
  });
  if constexpr (NA == 4) {
    long long any = 0;
    for (int k = 0; k < W; ++k) any |= rejected[k];
    if (any != 0) {
      rng = before;
      return false;
    }
  }
  return true;
}

}  // namespace penalty_lanes

template <int W, int NA, bool Padded, class Only, class Streams>
double Penalty::evaluate_w(const double* aux, int action, double greedy_probability,
                           Streams& streams) {
  static_assert(NA >= 2, "the penalties need at least two actions");
  using gridworld::kNothing;
  using L = LanesOf<W>;
  Baseline which = spec_.baseline;  // a constant where Only fixes it: the other cases drop out
  if constexpr (!std::is_same_v<Only, AnyBaseline>) which = Only::value;
  if (which == Baseline::None || num_rewards_ == 0) return 0;
  constexpr int nA = NA;  // == num_actions_
  const int nR = num_rewards_;
  const int stride = Padded ? padded_count(nR) : nR;  // from one row of `aux` to the next
  double* b = baseline_.data();
  int* rows = rows_.data();
  const double* taken = aux + action * stride;

  // The penalty from `base`, a lane functor yielding the group of b_i at i: the mean and oth
  // baselines are made as the terms take them, not stored and loaded again (their functors still
  // store them, for last_baselines); the others are rows of memory (row below).
  auto penalty_of = [&](auto&& base) -> double {
    const L zero = broadcast_w<W>(0), one = broadcast_w<W>(1);
    if (spec_.scaling == PenaltyScaling::MeanOfRatios) {
      // np.average(np.divide(abs(diff), scale)) with scale = b, 1 where b == 0.
      auto ratio = [&](int i, auto valid) VAUP_LANE_FUNCTOR {
        const L q = load_lanes<W>(taken + i, valid), bi = base(i, valid);
        return abs_lanes<W>(q - bi) / select_lanes<W>(bi == zero, one, bi);
      };
      return spec_.lambda * (sum_of_terms<W, Padded>(nR, ratio) / nR);
    }
    auto diff = [&](int i, auto valid) VAUP_LANE_FUNCTOR {
      return abs_lanes<W>(load_lanes<W>(taken + i, valid) - base(i, valid));
    };
    return spec_.lambda / nR * sum_of_terms<W, Padded>(nR, diff);
  };
  // The b_i in a row of memory: a row of `aux`, or b once filled.
  auto row = [&](const double* baseline) {
    last_baselines_ = baseline;
    return penalty_of([baseline](int i, auto valid)
                          VAUP_LANE_FUNCTOR { return load_lanes<W>(baseline + i, valid); });
  };
  switch (which) {
    case Baseline::None:
      return 0;
    case Baseline::Noop:
      return row(aux + kNothing * stride);
    case Baseline::Mean:
      std::iota(rows, rows + nA, 0);
      last_baselines_ = b;
      return penalty_of(penalty_lanes::mean_lanes<W, nA>(aux, stride, rows, b));
    case Baseline::Oth: {
      int n = 0;
      for (int a = 0; a < nA; ++a)
        if (a != action) rows[n++] = a;
      last_baselines_ = b;
      return penalty_of(penalty_lanes::mean_lanes<W, nA - 1>(aux, stride, rows, b));  // n == nA - 1
    }
    case Baseline::Adv: {
      const double eps = spec_.adv_epsilon == AdvEpsilon::GreedyProbability
                             ? greedy_probability
                             : 1.0 - greedy_probability;
      const double low = eps / nA;
      const double high = 1 - eps + eps / nA;
      // b filled first, then taken as a row. Made as the terms take them, as the means are,
      // adv ran more instructions (the thesis's 1.3%, the 2023 code's 2.9%), its five weights or
      // rows held beside the terms.
      if (spec_.adv == AdvIndexing::Columns2022)
        for_whole_lanes<W, Padded>(
            nR, penalty_lanes::adv_columns_lanes<W, Padded, nA>(aux, nR, stride, low, high, b));
      else
        for_whole_lanes<W, Padded>(nR,
                                   penalty_lanes::adv_rows_lanes<W, nA>(aux, stride, low, high, b));
      if (spec_.adv_scale != 1) {  // the regularised adv; 1 leaves the baseline untouched
        const auto scale = broadcast_w<W>(spec_.adv_scale);
        for_whole_lanes<W, Padded>(nR, [&](int i, auto valid) {
          store_lanes<W>(b + i, load_lanes<W>(b + i, valid) * scale, valid);
        });
      }
      return row(b);
    }
    case Baseline::Rand: {
      // An action other than `action`, uniformly (vaup: drawn from nA-1, skipping `action`).
      if (spec_.rand == RandDraw::Shared2022)
        return row(aux + streams.rand_shared(action, nA) * stride);
      // The AVX2 loops draw the thesis's two counts W at a time, the same draws.
      if constexpr (W == 4 && (NA == 4 || NA == 5) && std::is_same_v<Streams, VaupStreams>) {
        if (penalty_lanes::rand_rows_per_function<W, Padded, NA>(aux, nR, stride, action,
                                                                 streams.rng(), b))
          return row(b);
      }
      // Padded, b's spare values stay as they are: only the terms read them, and they add
      // only the valid lanes.
      for (int i = 0; i < nR; ++i) b[i] = aux[streams.rand_per_function(action, nA) * stride + i];
      return row(b);
    }
    case Baseline::Zero:
      for (int i = 0; i < nR; ++i) b[i] = 0;
      return row(b);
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
      // k is known only at run time: b filled for it, then taken as a row.
      penalty_lanes::mean_of_rows<W, Padded, nA>(aux, nR, stride, rows, spec_.randn_k, b);
      return row(b);
    }
  }
  return 0;
}

template <int W, bool Padded, class Term>
double Penalty::sum_of_terms(int n, Term&& term) {
  if (n > 128) {  // numpy halves such sums; store the terms and sum them as it does
    for_lanes<W, Padded>(
        n, [&](int i, auto valid) { store_lanes<W>(term_.data() + i, term(i, valid), valid); });
    return numpy_sum(term_.data(), static_cast<std::size_t>(n));
  }
  // numpy_sum of the terms as they are made, W at a time: the same additions in the same order
  // (sequential below 8; else eight partial sums over whole blocks of 8, then the rest).
  const std::integral_constant<int, W> full;
  auto add_in_order = [&](double& res, int from) {
    for_lanes<W, Padded>(n - from, [&](int i, auto valid) {
      const auto t = term(from + i, valid);
      for (int k = 0; k < valid; ++k) res += t[k];
    });
  };
  double res = 0;
  if (n < 8) {
    add_in_order(res, 0);
    return res;
  }
  constexpr int kChunks = 8 / W;
  LanesOf<W> partial[kChunks];
  for (int c = 0; c < kChunks; ++c) partial[c] = term(W * c, full);
  const int blocks_end = n - n % 8;
  for (int i = 8; i < blocks_end; i += 8)
    for (int c = 0; c < kChunks; ++c) partial[c] += term(i + W * c, full);
  if constexpr (W == 4) {
    // partial[0] holds r0..r3, partial[1] r4..r7: the pairs by one unpack each way (within
    // 128-bit halves) and an add, then the halves added, then the two quads, as below.
    // (__builtin_shufflevector, not GCC's __builtin_shuffle: clang compiles this for make fuzz.)
    const LanesOf<4> pairs = __builtin_shufflevector(partial[0], partial[1], 0, 4, 2, 6) +
                             __builtin_shufflevector(partial[0], partial[1], 1, 5, 3, 7);
    // r0+r1, r4+r5, r2+r3, r6+r7
    const LanesOf<2> quads = LanesOf<2>{pairs[0], pairs[1]} + LanesOf<2>{pairs[2], pairs[3]};
    res = quads[0] + quads[1];
  } else {
    double r[8];
    for (int j = 0; j < 8; ++j) r[j] = partial[j / W][j % W];
    res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
  }
  add_in_order(res, blocks_end);
  return res;
}

template <class Streams>
double Penalty::evaluate(const double* aux, int action, double greedy_probability,
                         Streams& streams) {
  return with_action_count(num_actions_, [&](auto n) -> double {
    if constexpr (n.value < 2) {
      throw std::invalid_argument("the penalties need at least two actions");
    } else {
      return evaluate_w<kLanes, n.value, false>(aux, action, greedy_probability, streams);
    }
  });
}

inline double Penalty::operator()(const double* aux, int action, double greedy_probability,
                                  Rng& rng) {
  VaupStreams streams(rng);
  return evaluate(aux, action, greedy_probability, streams);
}

}  // namespace vaup::agents

#undef VAUP_LANE_FUNCTOR
#pragma GCC diagnostic pop
