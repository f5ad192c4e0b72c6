#pragma once

#include <cstddef>

namespace vaup::agents {

// The sum numpy's add.reduce computes for a contiguous float64 array (pairwise_sum in
// numpy/core/src/umath/loops.c.src): sequential below 8 values, eight interleaved partial sums
// up to 128, halving above. The reference averages its |R| penalty terms this way; matching it
// keeps the rounding of the code and lets the compiler vectorise the eight partial sums.

// One block of at most 128 values; split out so the common case inlines (the recursion
// below would stop g++ from inlining it).
inline double numpy_sum_block(const double* a, std::size_t n) {
  if (n < 8) {
    double res = 0.;
    for (std::size_t i = 0; i < n; ++i) res += a[i];
    return res;
  }
  double r[8];
  for (std::size_t j = 0; j < 8; ++j) r[j] = a[j];
  std::size_t i = 8;
  for (; i < n - (n % 8); i += 8)
    for (std::size_t j = 0; j < 8; ++j) r[j] += a[i + j];
  double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
  for (; i < n; ++i) res += a[i];
  return res;
}

inline double numpy_sum_halving(const double* a, std::size_t n) {
  if (n <= 128) return numpy_sum_block(a, n);
  std::size_t n2 = n / 2;
  n2 -= n2 % 8;
  return numpy_sum_halving(a, n2) + numpy_sum_halving(a + n2, n - n2);
}

inline double numpy_sum(const double* a, std::size_t n) {
  return n <= 128 ? numpy_sum_block(a, n) : numpy_sum_halving(a, n);
}

}  // namespace vaup::agents
