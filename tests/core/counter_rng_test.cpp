#include "core/counter_rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace littoral {
namespace {

// SplitMix64's finaliser folded over the key's words and the draw index, written out here as
// the stream's definition: the hashed-once forms must give these bits exactly.
std::uint64_t folded_bits(const RandomKey& key, std::uint64_t n) {
  const auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(key.seed);
  for (const std::uint64_t word : {key.stream, key.a, key.b, key.c, n}) h = mix(h ^ word);
  return h;
}

TEST(CounterRngTest, SplitMixFinaliserOfZeroIsTheKnownFirstOutput) {
  // SplitMix64 seeded with 0 first returns 0xe220a8397b1dcdaf (Steele, Lea & Flood 2014).
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
}

TEST(CounterRngTest, HashedOnceDrawsAreTheFoldedStream) {
  for (std::uint64_t i = 0; i < 200; ++i) {
    const RandomKey key{i * 7919, 0x5eed ^ i, i % 3, i * i, i % 5};
    const RandomDraws draws(key);
    const RandomDraws from_prefix = RandomKeyPrefix(key).draws(key.c);
    for (std::uint64_t n = 0; n < 6; ++n) {
      ASSERT_EQ(random_bits(key, n), folded_bits(key, n)) << i << " " << n;
      ASSERT_EQ(draws.bits(n), folded_bits(key, n));
      ASSERT_EQ(from_prefix.bits(n), folded_bits(key, n));
      ASSERT_EQ(draws.uniform(n), random_uniform(key, n));
    }
    EXPECT_EQ(draws.normal_pair(1), random_normal_pair(key, 1));
  }
}

TEST(CounterRngTest, AKeysLastCounterChangesItsDraws) {
  const RandomKeyPrefix prefix(RandomKey{1, 2, 3, 4, 0});
  EXPECT_NE(prefix.draws(0).bits(0), prefix.draws(1).bits(0));
  EXPECT_NE(prefix.draws(0).bits(0), prefix.draws(0).bits(1));
}

TEST(CounterRngTest, UniformsStayInsideTheOpenIntervalWithTheRightMean) {
  double sum = 0.0;
  constexpr int kDraws = 100000;
  const RandomDraws draws(RandomKey{42, 1, 0, 0, 0});
  for (int n = 0; n < kDraws; ++n) {
    const double u = draws.uniform(static_cast<std::uint64_t>(n));
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / kDraws, 0.5, 4.0 * 0.2887 / std::sqrt(double{kDraws}));  // 4 sigma
}

}  // namespace
}  // namespace littoral
