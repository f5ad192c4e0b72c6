#pragma once

#include <cstring>
#include <type_traits>

namespace vaup::agents {

// Two doubles processed together, through GCC vector extensions: g++ will not auto-vectorise
// a compare-and-select on doubles, nor keep a column of |A| values in registers across a row
// loop. Two lanes are one SSE2 register, which every x86-64 has (four lanes, built for AVX2,
// measured 8-17% faster here, but would need a second build per ISA). Every lane operation is
// the IEEE operation on each double, so lane code gives the bits of scalar code.
inline constexpr int kLanes = 2;
using Lanes = double __attribute__((vector_size(16)));
using LaneMask = long long __attribute__((vector_size(16)));

// The `valid` (1 or 2) values at p; a single tail value fills both lanes, so the spare lane
// computes a copy of a real one (harmless to maxima and argmax counts) and the store keeps
// only the valid lane. Odd counts thus need no scalar copy of the code.
inline Lanes load_lanes(const double* p, int valid) {
  if (valid == 1) return Lanes{p[0], p[0]};
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store_lanes(double* p, Lanes v, int valid) {
  if (valid == 1)
    p[0] = v[0];
  else
    std::memcpy(p, &v, sizeof v);
}

inline Lanes broadcast(double x) {
  return Lanes{x, x};
}

// |x| per lane: the sign bit cleared, as std::abs does.
inline Lanes abs_lanes(Lanes x) {
  constexpr long long kNoSign = 0x7fffffffffffffffLL;
  return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(x) & LaneMask{kNoSign, kNoSign});
}

// Per lane, `if_set` where the mask is all ones, `if_clear` where it is zero. Spelled with bit
// operations: g++ may lower `mask ? a : b` lane by lane, through general registers.
inline Lanes select_lanes(LaneMask mask, Lanes if_set, Lanes if_clear) {
  return reinterpret_cast<Lanes>((mask & reinterpret_cast<LaneMask>(if_set)) |
                                 (~mask & reinterpret_cast<LaneMask>(if_clear)));
}

// Calls body(i, valid) for i = 0, 2, 4, ... < n, valid the number of values left (2, or 1 at
// an odd tail). `valid` is a compile-time constant, so the full pairs carry no tail test.
template <class Body>
inline void for_lanes(int n, Body&& body) {
  int i = 0;
  for (; i + 2 <= n; i += 2) body(i, std::integral_constant<int, 2>{});
  if (i < n) body(i, std::integral_constant<int, 1>{});
}

}  // namespace vaup::agents
