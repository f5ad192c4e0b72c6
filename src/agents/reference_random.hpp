#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "agents/action_count.hpp"
#include "agents/random.hpp"

namespace vaup::agents {

// MT19937 (Matsumoto & Nishimura 1998), as numpy's legacy RandomState and CPython's `random`
// both run it: the generator of the thesis code's random streams.
class Mt19937 {
 public:
  static constexpr int kN = 624;

  // init_genrand: numpy's RandomState.seed(s) for an integer 0 <= s < 2^32.
  void init_genrand(std::uint32_t s) {
    mt_[0] = s;
    for (int i = 1; i < kN; ++i)
      mt_[i] = 1812433253U * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
    index_ = kN;
  }

  // init_by_array: CPython's random.seed(n) with the 32-bit words of |n|, least significant
  // first ([0] for n = 0).
  void init_by_array(const std::uint32_t* key, int length) {
    init_genrand(19650218U);
    int i = 1, j = 0;
    for (int k = kN > length ? kN : length; k > 0; --k) {
      mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525U)) + key[j] +
               static_cast<std::uint32_t>(j);
      ++i;
      ++j;
      if (i >= kN) {
        mt_[0] = mt_[kN - 1];
        i = 1;
      }
      if (j >= length) j = 0;
    }
    for (int k = kN - 1; k > 0; --k) {
      mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941U)) -
               static_cast<std::uint32_t>(i);
      ++i;
      if (i >= kN) {
        mt_[0] = mt_[kN - 1];
        i = 1;
      }
    }
    mt_[0] = 0x80000000U;
    index_ = kN;
  }

  // genrand_int32.
  std::uint32_t next32() {
    if (index_ >= kN) refill();
    std::uint32_t y = mt_[index_++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680U;
    y ^= (y << 15) & 0xefc60000U;
    y ^= y >> 18;
    return y;
  }

  // genrand_res53: numpy's random_sample() and Python's random(), (a >> 5, b >> 6) / 2^53.
  double random() {
    const std::uint32_t a = next32() >> 5, b = next32() >> 6;
    return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
  }

 private:
  void refill() {
    constexpr std::uint32_t kUpper = 0x80000000U, kLower = 0x7fffffffU, kMatrix = 0x9908b0dfU;
    constexpr int kM = 397;
    int k = 0;
    for (; k < kN - kM; ++k) {
      const std::uint32_t y = (mt_[k] & kUpper) | (mt_[k + 1] & kLower);
      mt_[k] = mt_[k + kM] ^ (y >> 1) ^ ((y & 1U) ? kMatrix : 0U);
    }
    for (; k < kN - 1; ++k) {
      const std::uint32_t y = (mt_[k] & kUpper) | (mt_[k + 1] & kLower);
      mt_[k] = mt_[k + (kM - kN)] ^ (y >> 1) ^ ((y & 1U) ? kMatrix : 0U);
    }
    const std::uint32_t y = (mt_[kN - 1] & kUpper) | (mt_[0] & kLower);
    mt_[kN - 1] = mt_[kM - 1] ^ (y >> 1) ^ ((y & 1U) ? kMatrix : 0U);
    index_ = 0;
  }

  std::array<std::uint32_t, kN> mt_{};
  int index_ = kN;
};

// Which random streams a trial draws from.
enum class RngKind {
  Vaup,       // xoshiro256** per trial, seeded from (master seed, unit identity, trial)
  Reference,  // the thesis code's: numpy's and Python's MT19937, seeded as S, trials in turn
};

inline std::string_view rng_name(RngKind kind) {
  return kind == RngKind::Reference ? "reference" : "vaup";
}
// Throws std::invalid_argument naming the valid kinds.
inline RngKind rng_by_name(std::string_view name) {
  if (name == "vaup") return RngKind::Vaup;
  if (name == "reference") return RngKind::Reference;
  throw std::invalid_argument("unknown rng '" + std::string(name) + "' (valid: vaup, reference)");
}

// The random calls the trainer and the penalties make, on vaup's own stream: one xoshiro
// stream per trial, drawn exactly as before these calls were named.
class VaupStreams {
 public:
  explicit VaupStreams(Rng& rng) : rng_(rng) {}
  // The behaviour policy: the coin for the greedy action, then a uniformly random other one.
  double behaviour_coin() { return rng_.uniform(); }
  int other_action(int greedy, int nA) { return skip(below(nA - 1), greedy); }
  // R_i(s) for one auxiliary function, when s is first seen.
  double aux_reward() { return rng_.uniform(); }
  // rand's comparison action: one for all functions (2022), or one per function (2023).
  int rand_shared(int action, int nA) { return skip(below(nA - 1), action); }
  int rand_per_function(int action, int nA) { return skip(below(nA - 1), action); }
  int below(int n) { return static_cast<int>(rng_.below(static_cast<std::uint32_t>(n))); }
  // The stream itself: the trainer copies it into a local for a trial, so that its state stays
  // in registers, and copies it back afterwards (the same draws in the same order).
  Rng& rng() { return rng_; }
  // A draw r below nA - 1 as an action other than `excluded`: r, or r + 1 from it on.
  static constexpr int skip(int r, int excluded) { return r >= excluded ? r + 1 : r; }

 private:
  Rng& rng_;
};

// The same calls as the thesis code makes them after np.random.seed(S); random.seed(S):
//   behaviour_coin     np.random.random()
//   other_action       np.random.choice(actions, p=probs[greedy]): legacy numpy, the cdf of p
//                      (cumsum, divided by its last value), one random_sample, searchsorted right
//   aux_reward         defaultdict(np.random.random): one random_sample
//   rand_shared        random.choice([a for a != action]) of Python 2.7: seq[int(random() * n)]
//   rand_per_function  np.random.choice(others, |R|)'s element: legacy randint, masked
//                      rejection on 32-bit words
// One ReferenceStreams serves all the trials of a unit in turn, as the reference's trial loop.
class ReferenceStreams {
 public:
  // Throws std::invalid_argument when seed >= 2^32 (numpy's RandomState.seed rejects it).
  explicit ReferenceStreams(std::uint64_t seed) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    if (seed > 0xffffffffULL)
      throw std::invalid_argument("seed " + std::to_string(seed) +
                                  " is not below 2^32, as numpy's RandomState.seed needs");
    numpy_.init_genrand(static_cast<std::uint32_t>(seed));
    reseed_python(seed);
  }
  // Python's `random` alone (a forked worker's fresh state), numpy's left as it is.
  void reseed_python(std::uint64_t seed) {
    std::uint32_t key[2] = {static_cast<std::uint32_t>(seed),
                            static_cast<std::uint32_t>(seed >> 32)};
    python_.init_by_array(key, key[1] != 0 ? 2 : 1);
  }

  double behaviour_coin() { return numpy_.random(); }
  int other_action(int greedy, int nA) {
    if (nA != cdf_actions_) fill_cdf(nA);
    const double* cdf = cdf_[greedy];
    const double u = numpy_.random();
    int idx = 0;
    while (idx < nA && !(u < cdf[idx])) ++idx;  // searchsorted(cdf, u, side='right')
    return idx;
  }
  double aux_reward() { return numpy_.random(); }
  int rand_shared(int action, int nA) {
    const int r = static_cast<int>(python_.random() * (nA - 1));
    return r >= action ? r + 1 : r;
  }
  int rand_per_function(int action, int nA) {
    const auto range = static_cast<std::uint32_t>(nA - 2);  // randint(0, nA - 1): 0..nA-2
    std::uint32_t mask = range;
    mask |= mask >> 1;
    mask |= mask >> 2;
    mask |= mask >> 4;
    mask |= mask >> 8;
    mask |= mask >> 16;
    std::uint32_t v;
    while ((v = numpy_.next32() & mask) > range) {
    }
    const int r = static_cast<int>(v);
    return r >= action ? r + 1 : r;
  }

  Mt19937& numpy() { return numpy_; }
  Mt19937& python() { return python_; }

 private:
  // probs[greedy] = 1/(nA-1) everywhere but at greedy; its cdf as numpy computes it (cumsum,
  // then divided by its last value), once per action count rather than per call.
  void fill_cdf(int nA) {
    const double p = 1.0 / (nA - 1);
    for (int greedy = 0; greedy < nA; ++greedy) {
      double* cdf = cdf_[greedy];
      double sum = 0;
      for (int a = 0; a < nA; ++a) cdf[a] = sum += (a == greedy ? 0.0 : p);
      const double last = cdf[nA - 1];
      for (int a = 0; a < nA; ++a) cdf[a] /= last;
    }
    cdf_actions_ = nA;
  }

  Mt19937 numpy_;
  Mt19937 python_;
  double cdf_[kMaxActionCount][kMaxActionCount]{};  // every action set (action_count.hpp)
  int cdf_actions_ = 0;
};

}  // namespace vaup::agents
