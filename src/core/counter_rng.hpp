#pragma once
// Counter-based random numbers: a value is a pure function of its key (seed, stream, and up to
// three counters such as frame, row, column), so results do not depend on the order in which
// they are drawn, the thread count or the shard. The mixer is SplitMix64's finaliser (Steele,
// Lea & Flood 2014, "Fast splittable pseudorandom number generators"), applied once per key word.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace littoral {

struct RandomKey {
  std::uint64_t seed = 0;
  std::uint64_t stream = 0;  // which kind of draw: one constant per use
  std::uint64_t a = 0, b = 0, c = 0;
};

constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The draws of one key with its five words hashed once, so that each draw costs one more mix:
// bits(n) is random_bits(key, n), uniform(n) random_uniform(key, n), normal_pair(n)
// random_normal_pair(key, n).
class RandomDraws {
 public:
  constexpr explicit RandomDraws(const RandomKey& key);
  constexpr std::uint64_t bits(std::uint64_t n = 0) const { return mix64(key_hash_ ^ n); }
  // Uniform in the open interval (0, 1): never 0, so log() is always finite.
  constexpr double uniform(std::uint64_t n = 0) const {
    return (static_cast<double>(bits(n) >> 11) + 0.5) * 0x1.0p-53;
  }
  // Two independent standard normal deviates (Box-Muller) from draws 2n and 2n + 1.
  std::pair<double, double> normal_pair(std::uint64_t n = 0) const {
    const double u1 = uniform(2 * n), u2 = uniform(2 * n + 1);
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double phase = 2.0 * std::numbers::pi * u2;
    return {r * std::cos(phase), r * std::sin(phase)};
  }

 private:
  friend class RandomKeyPrefix;
  constexpr RandomDraws(std::uint64_t prefix, std::uint64_t c) : key_hash_(mix64(prefix ^ c)) {}
  std::uint64_t key_hash_;
};

// The keys that differ only in their last counter c (a detector's returns): seed, stream, a and
// b hashed once; draws(c) is RandomDraws of the key with that c.
class RandomKeyPrefix {
 public:
  constexpr explicit RandomKeyPrefix(const RandomKey& key) : hash_(mix64(key.seed)) {
    for (const std::uint64_t word : {key.stream, key.a, key.b}) hash_ = mix64(hash_ ^ word);
  }
  constexpr RandomDraws draws(std::uint64_t c) const { return RandomDraws(hash_, c); }

 private:
  std::uint64_t hash_;
};

constexpr RandomDraws::RandomDraws(const RandomKey& key)
    : RandomDraws(RandomKeyPrefix(key).draws(key.c)) {}

// 64 random bits of key and draw index `n` (several draws per key).
constexpr std::uint64_t random_bits(const RandomKey& key, std::uint64_t n = 0) {
  return RandomDraws(key).bits(n);
}

// Uniform in the open interval (0, 1): never 0, so log() is always finite.
constexpr double random_uniform(const RandomKey& key, std::uint64_t n = 0) {
  return RandomDraws(key).uniform(n);
}

// Two independent standard normal deviates (Box-Muller) from draws 2n and 2n + 1.
inline std::pair<double, double> random_normal_pair(const RandomKey& key, std::uint64_t n = 0) {
  return RandomDraws(key).normal_pair(n);
}

}  // namespace littoral
