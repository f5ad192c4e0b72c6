#pragma once

#include <cstring>
#include <type_traits>

// The lane functions pass W = 4 vectors by value; they are always inlined into their callers (the
// AVX2 ones into functions compiled for AVX2), so no call between differently compiled code ever
// passes one, which is all -Wpsabi warns about.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#define VAUP_LANE_INLINE [[gnu::always_inline]] inline

namespace vaup::agents {

// W doubles processed together, through GCC vector extensions: g++ will not auto-vectorise a
// compare-and-select on doubles, nor keep a column of |A| values in registers across a row
// loop. W = 2 is one SSE2 register, which every x86-64 has (the portable path); W = 4 is one
// AVX2 register, used only inside functions compiled for AVX2 and chosen at run time
// (agents/isa.hpp). Every lane operation is the IEEE operation on each double (no FMA: AVX2
// does not imply it and -ffp-contract=off), so lane code of any width gives the bits of scalar
// code as long as sums keep their order, which the callers spell out.
template <int W>
struct LaneTypes;
template <>
struct LaneTypes<2> {
  using Lanes = double __attribute__((vector_size(16)));
  using Mask = long long __attribute__((vector_size(16)));
  using Words = unsigned long long __attribute__((vector_size(16)));
};
template <>
struct LaneTypes<4> {
  using Lanes = double __attribute__((vector_size(32)));
  using Mask = long long __attribute__((vector_size(32)));
  using Words = unsigned long long __attribute__((vector_size(32)));
};
template <int W>
using LanesOf = typename LaneTypes<W>::Lanes;
template <int W>
using MaskOf = typename LaneTypes<W>::Mask;
template <int W>
using WordsOf = typename LaneTypes<W>::Words;  // random words, shifted logically

// The portable width, and the names the portable-only code uses.
inline constexpr int kLanes = 2;
using Lanes = LanesOf<kLanes>;
using LaneMask = MaskOf<kLanes>;

template <int W>
VAUP_LANE_INLINE LanesOf<W> broadcast_w(double x) {
  LanesOf<W> v;
  for (int k = 0; k < W; ++k) v[k] = x;
  return v;
}
VAUP_LANE_INLINE Lanes broadcast(double x) {
  return broadcast_w<kLanes>(x);
}

// x in every integer lane.
template <int W>
VAUP_LANE_INLINE MaskOf<W> broadcast_mask(long long x) {
  MaskOf<W> v;
  for (int k = 0; k < W; ++k) v[k] = x;
  return v;
}

// The `valid` (1..W) values at p; the spare lanes repeat the last valid value, so they compute
// a copy of a real one (harmless to maxima and argmax counts) and the store keeps only the
// valid lanes. Tails thus need no scalar copy of the code, and nothing past p[valid-1] is read.
template <int W, int Valid>
VAUP_LANE_INLINE LanesOf<W> load_lanes(const double* p, std::integral_constant<int, Valid>) {
  LanesOf<W> v;
  if constexpr (Valid == W) {
    std::memcpy(&v, p, sizeof v);
  } else {
    for (int k = 0; k < W; ++k) v[k] = p[k < Valid ? k : Valid - 1];
  }
  return v;
}

template <int W, int Valid>
VAUP_LANE_INLINE void store_lanes(double* p, LanesOf<W> v, std::integral_constant<int, Valid>) {
  if constexpr (Valid == W) {
    std::memcpy(p, &v, sizeof v);
  } else {
    for (int k = 0; k < Valid; ++k) p[k] = v[k];
  }
}

// The rows of a padded layout hold padded_count(n) values for n functions, the spare ones
// copies of the last function as far as a width-W loop reads, round_up(n, W) (agents/
// trainer.hpp keeps them so: a tail group updates them from copies of the last function's
// inputs, so they stay copies; at W = 2 the values from round_up(n, 2) on are neither read nor
// updated). A tail of `Valid` values there is loaded and stored whole: the spare lanes read and
// write those copies, which are what load_lanes would have put in them, and no lane is gathered
// one by one. Its value is still the number of values that count (the sums add only those).
inline constexpr int kMaxLanes = 4;
constexpr int padded_count(int n) {
  return (n + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
}
template <int Valid>
struct PaddedTail : std::integral_constant<int, Valid> {};

template <int W, int Valid>
VAUP_LANE_INLINE LanesOf<W> load_lanes(const double* p, PaddedTail<Valid>) {
  LanesOf<W> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <int W, int Valid>
VAUP_LANE_INLINE void store_lanes(double* p, LanesOf<W> v, PaddedTail<Valid>) {
  std::memcpy(p, &v, sizeof v);
}

// |x| per lane: the sign bit cleared, as std::abs does.
template <int W>
VAUP_LANE_INLINE LanesOf<W> abs_lanes(LanesOf<W> x) {
  return reinterpret_cast<LanesOf<W>>(reinterpret_cast<MaskOf<W>>(x) &
                                      broadcast_mask<W>(0x7fffffffffffffffLL));
}

// Per lane, `if_set` where the mask is all ones, `if_clear` where it is zero. Spelled with bit
// operations: g++ may lower `mask ? a : b` lane by lane, through general registers.
template <int W>
VAUP_LANE_INLINE LanesOf<W> select_lanes(MaskOf<W> mask, LanesOf<W> if_set, LanesOf<W> if_clear) {
  return reinterpret_cast<LanesOf<W>>((mask & reinterpret_cast<MaskOf<W>>(if_set)) |
                                      (~mask & reinterpret_cast<MaskOf<W>>(if_clear)));
}

// select_lanes for integer lanes: `if_set` where the mask is all ones, `if_clear` where it is
// zero.
template <int W>
VAUP_LANE_INLINE MaskOf<W> select_mask(MaskOf<W> mask, MaskOf<W> if_set, MaskOf<W> if_clear) {
  return (mask & if_set) | (~mask & if_clear);
}

// Calls body(i, valid) for i = 0, W, 2W, ... < n, valid the number of values left (W, or
// 1..W-1 at the tail) as a compile-time constant, so the full chunks carry no tail test.
// Padded: rows in the padded layout (padded_count above), the tail's valid a PaddedTail.
template <int W, bool Padded = false, class Body>
VAUP_LANE_INLINE void for_lanes(int n, Body&& body) {
  static_assert(kMaxLanes % W == 0, "a padded row must hold whole lane groups of every width");
  auto tail = [&]<int Valid>(int at, std::integral_constant<int, Valid>) {
    if constexpr (Padded)
      body(at, PaddedTail<Valid>{});
    else
      body(at, std::integral_constant<int, Valid>{});
  };
  int i = 0;
  for (; i + W <= n; i += W) body(i, std::integral_constant<int, W>{});
  const int left = n - i;
  if constexpr (W == 4) {
    if (left == 3)
      tail(i, std::integral_constant<int, 3>{});
    else if (left == 2)
      tail(i, std::integral_constant<int, 2>{});
  }
  if (left == 1) tail(i, std::integral_constant<int, 1>{});
}

// for_lanes for a body that does to a padded tail what it does to a whole group (loads and
// stores it whole, never reads the count of valid values): over padded rows (Padded), every
// group up to round_up(n, W) is whole, in one loop without a tail's own code and its tests.
// The same operations on the same values as for_lanes. Else for_lanes.
template <int W, bool Padded, class Body>
VAUP_LANE_INLINE void for_whole_lanes(int n, Body&& body) {
  static_assert(kMaxLanes % W == 0, "a padded row must hold whole lane groups of every width");
  if constexpr (Padded) {
    for (int i = 0; i < n; i += W) body(i, std::integral_constant<int, W>{});
  } else {
    for_lanes<W, false>(n, body);
  }
}

}  // namespace vaup::agents

#undef VAUP_LANE_INLINE
#pragma GCC diagnostic pop
