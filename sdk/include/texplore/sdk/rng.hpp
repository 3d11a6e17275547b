// The random streams shared by host and plugins: xoshiro256** over tx_rng,
// seeded through splitmix64. The host's rng_init uses the same functions, so
// a seed means the same stream on both sides of the ABI.
#pragma once

#include <cmath>
#include <cstdint>

#include "texplore/abi.h"

namespace tx {

inline uint64_t splitmix64(uint64_t& x) noexcept {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Derive a seed for sub-stream `stream` of `seed` (e.g. trial i of a run).
inline uint64_t derive_seed(uint64_t seed, uint64_t stream) noexcept {
  uint64_t x = seed ^ (0xD1B54A32D192ED03ull * (stream + 1));
  splitmix64(x);
  return splitmix64(x);
}

inline void rng_init(uint64_t seed, uint64_t stream, tx_rng* out) noexcept {
  uint64_t x = derive_seed(seed, stream);
  for (auto& word : out->s) word = splitmix64(x);
}

// A generator; layout-compatible with tx_rng so a tx_rng* from the ABI can be
// used in place (Rng::from).
class Rng {
 public:
  Rng() noexcept { rng_init(0, 0, &state_); }
  explicit Rng(uint64_t seed, uint64_t stream = 0) noexcept {
    rng_init(seed, stream, &state_);
  }
  explicit Rng(const tx_rng& state) noexcept : state_(state) {}

  static Rng& from(tx_rng* p) noexcept { return *reinterpret_cast<Rng*>(p); }
  tx_rng* c() noexcept { return &state_; }
  const tx_rng& state() const noexcept { return state_; }

  uint64_t next() noexcept {
    uint64_t* s = state_.s;
    const uint64_t result = rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
  // Uniform on [0, 1).
  double uniform() noexcept { return (next() >> 11) * 0x1.0p-53; }
  // Uniform on [a, b).
  double uniform(double a, double b) noexcept { return a + (b - a) * uniform(); }
  // Uniform integer on [lo, hi], both inclusive.
  int64_t uniform_int(int64_t lo, int64_t hi) noexcept {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    if (span == 0) return static_cast<int64_t>(next());
    // Lemire's nearly-divisionless bounded integer.
    __uint128_t m = static_cast<__uint128_t>(next()) * span;
    uint64_t low = static_cast<uint64_t>(m);
    if (low < span) {
      const uint64_t threshold = (0 - span) % span;
      while (low < threshold) {
        m = static_cast<__uint128_t>(next()) * span;
        low = static_cast<uint64_t>(m);
      }
    }
    return lo + static_cast<int64_t>(m >> 64);
  }
  // Uniform index on [0, n).
  uint32_t index(uint32_t n) noexcept {
    return static_cast<uint32_t>(uniform_int(0, static_cast<int64_t>(n) - 1));
  }
  bool bernoulli(double p) noexcept { return uniform() < p; }
  double normal(double mean = 0.0, double stddev = 1.0) noexcept {
    // Box-Muller; one value per call keeps the stream simple to reason about.
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    return mean + stddev * std::sqrt(-2.0 * std::log(u1)) *
                      std::cos(6.283185307179586 * u2);
  }

 private:
  static uint64_t rotl(uint64_t x, int k) noexcept {
    return (x << k) | (x >> (64 - k));
  }
  tx_rng state_;
};

}  // namespace tx
