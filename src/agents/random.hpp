#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string_view>

namespace vaup::agents {

// SplitMix64 (Steele, Lea & Flood 2014): turns any 64-bit value into a well-mixed one; used to
// derive seeds and to fill xoshiro's state.
constexpr std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// FNV-1a, 64 bit: a stable hash of a unit's identity string, the same on every machine.
constexpr std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// The seed of one trial: mixes the master seed, the unit's full identity and the trial index,
// so every trial has its own stream whatever runs before, after or beside it.
constexpr std::uint64_t trial_seed(std::uint64_t master, std::string_view identity,
                                   std::uint64_t trial) {
  std::uint64_t x = master;
  std::uint64_t h = splitmix64(x) ^ fnv1a64(identity);
  h = splitmix64(h) ^ trial;
  return splitmix64(h);
}

// xoshiro256** 1.0 (Blackman & Vigna 2018): the random stream of a trial. Doubles take the top
// 53 bits, integers below n use Lemire's multiply-shift with rejection, so no draw is biased.
class Rng {
 public:
  explicit constexpr Rng(std::uint64_t seed) {
    for (auto& word : s_) word = splitmix64(seed);
  }
  // A stream from its four words as they are, e.g. one a test has built to draw a given word
  // next. Throws std::invalid_argument for four zeros, the state xoshiro never leaves.
  explicit constexpr Rng(const std::array<std::uint64_t, 4>& state) {
    for (int k = 0; k < 4; ++k) s_[k] = state[k];
    if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0)
      throw std::invalid_argument("an all-zero xoshiro256** state");
  }

  constexpr std::uint64_t next() {
    const std::uint64_t result = scramble(s_[1]);
    step();
    return result;
  }

  // next() in two halves, for lane code that scrambles W words at once: the word next()
  // would scramble, with the state stepped as next() steps it; scramble(next_raw()) == next().
  constexpr std::uint64_t next_raw() {
    const std::uint64_t raw = s_[1];
    step();
    return raw;
  }
  // next()'s scrambler, rotl(raw * 5, 7) * 9 mod 2^64, spelt in shifts and adds so that lane code
  // scrambles W words at once with it (T: std::uint64_t, or a vector of them; a vector only
  // passes into it inside the AVX2 loop that inlines it, so -Wpsabi's ABI note does not apply).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
  template <class T>
  [[gnu::always_inline]] static constexpr T scramble(T raw) {
    const T times5 = (raw << 2) + raw, rotated = (times5 << 7) | (times5 >> 57);
    return (rotated << 3) + rotated;
  }
#pragma GCC diagnostic pop

  // Uniform on [0, 1), like numpy's random().
  constexpr double uniform() {
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
  }

  // Uniform on {0, ..., n-1}, n >= 1. penalty_lanes::rand_rows_per_function reads this draw off
  // next()'s bits for n = 3 and 4, W at a time: change the two together (agents_penalty_tests
  // holds them to each other).
  constexpr std::uint32_t below(std::uint32_t n) {
    std::uint64_t m = (next() >> 32) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
      while (low < threshold) {
        m = (next() >> 32) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

 private:
  constexpr void step() {
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
  }
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
  }
  std::uint64_t s_[4]{};
};

}  // namespace vaup::agents
