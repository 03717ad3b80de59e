// The puff cloud (emitters/particle_cloud.hpp): emission times k / rate partition any run of
// steps, a puff thins as its radius squared and cools to the air, spray dies where it falls back
// to its water, the budget drops the oldest and counts them.

#include "emitters/particle_cloud.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace littoral::emitters {
namespace {

TEST(EmissionIndicesTest, StepsOfAnyLengthLaunchEachPuffOnce) {
  for (const double rate : {0.7, 10.0, 33.3, 250.0}) {
    long long expected = 0;
    const double dt = 1.0 / 30.0;
    for (int step = 0; step < 300; ++step) {
      const auto [first, last] = emission_indices(rate, 2.0, 0.0, 2.0 + step * dt, 2.0 + (step + 1) * dt);
      EXPECT_EQ(first, expected) << "rate " << rate << " step " << step;
      expected = last;
    }
    EXPECT_NEAR(static_cast<double>(expected), rate * 10.0, 1.0) << "rate " << rate;
  }
}

TEST(EmissionIndicesTest, AFlareBurnsForItsDurationOnly) {
  const auto [first, last] = emission_indices(4.0, 10.0, 2.5, 0.0, 100.0);
  EXPECT_EQ(first, 0);
  EXPECT_EQ(last, 10);  // 10.0, 10.25, ... 12.25
  EXPECT_EQ(emission_indices(4.0, 10.0, 2.5, 0.0, 10.0), std::pair(0LL, 0LL));  // not yet
  EXPECT_EQ(emission_indices(4.0, 10.0, 2.5, 13.0, 20.0), std::pair(10LL, 10LL));  // burnt out
}

PuffProperties smoke() {
  PuffProperties p;
  p.radius_m = 0.5;
  p.growth_mps = 0.25;
  p.life_s = 40.0;
  p.temperature_k = 600.0;
  p.cooling_s = 5.0;
  p.emissivity = 0.8;
  p.emissivity_decay_s = 10.0;
  p.optical_depth = 2.0;
  return p;
}

TEST(ParticleCloudTest, APuffGrowsThinsAndCoolsToTheAir) {
  ParticleCloud cloud(100, glm::dvec3(5.0, 0.0, 0.0), 290.0);
  const int kind = cloud.add_kind(smoke());
  cloud.emit(kind, 1.0, {10.0, 20.0, 3.0}, {0.0, 0.0, 2.0}, -1e30, 0);
  const std::vector<Puff> at_birth = cloud.puffs(1.0);
  ASSERT_EQ(at_birth.size(), 1u);
  EXPECT_DOUBLE_EQ(at_birth[0].optical_depth, 2.0);
  EXPECT_DOUBLE_EQ(at_birth[0].temperature_k, 600.0);
  const Puff later = cloud.puffs(11.0).at(0);  // 10 s old: radius 3 m
  EXPECT_DOUBLE_EQ(later.radius_m, 3.0);
  EXPECT_NEAR(later.optical_depth, 2.0 * (0.5 / 3.0) * (0.5 / 3.0), 1e-12);
  EXPECT_NEAR(later.temperature_k, 290.0 + 310.0 * std::exp(-2.0), 1e-9);
  EXPECT_NEAR(later.emissivity, 0.8 * std::exp(-1.0), 1e-12);
  EXPECT_GT(later.position_m.z, 3.0 + 20.0);   // rose faster than its launch: buoyant
  EXPECT_GT(later.position_m.x, 10.0 + 30.0);  // and drifted downwind
  EXPECT_TRUE(cloud.puffs(0.5).empty());       // not yet born
  EXPECT_TRUE(cloud.puffs(41.5).empty());      // dead
  cloud.retire(41.5);
  EXPECT_EQ(cloud.size(), 0u);
}

TEST(ParticleCloudTest, APuffFadesOutOverTheLastFifthOfItsLife) {
  ParticleCloud cloud(10, glm::dvec3(0.0), 290.0);
  PuffProperties p = smoke();
  p.growth_mps = 0.0;
  const int kind = cloud.add_kind(p);
  cloud.emit(kind, 0.0, glm::dvec3(0.0), glm::dvec3(0.0), -1e30, -1);
  EXPECT_DOUBLE_EQ(cloud.puffs(30.0).at(0).optical_depth, 2.0);
  EXPECT_NEAR(cloud.puffs(36.0).at(0).optical_depth, 1.0, 1e-9);
}

TEST(ParticleCloudTest, SprayDiesWhereItFallsBackToItsWater) {
  ParticleCloud cloud(10, glm::dvec3(0.0), 290.0);
  PuffProperties p;
  p.kind = PuffKind::kSpray;
  p.life_s = 60.0;
  p.drag_s = 0.3;
  const int kind = cloud.add_kind(p);
  cloud.emit(kind, 0.0, {0.0, 0.0, 0.5}, {0.0, 0.0, 4.0}, 0.5, 2);
  EXPECT_EQ(cloud.count(2, PuffKind::kSpray), 1u);
  EXPECT_EQ(cloud.puffs(0.3).size(), 1u);  // in flight
  EXPECT_TRUE(cloud.puffs(3.0).empty());   // back in the sea long before its life ends
  cloud.retire(3.0);
  EXPECT_EQ(cloud.count(2, PuffKind::kSpray), 0u);
}

TEST(ParticleCloudTest, TheBudgetDropsTheOldestAndCountsThem) {
  ParticleCloud cloud(3, glm::dvec3(0.0), 290.0);
  const int kind = cloud.add_kind(smoke());
  for (int k = 0; k < 5; ++k) cloud.emit(kind, k, glm::dvec3(k, 0.0, 0.0), glm::dvec3(0.0), -1e30, -1);
  EXPECT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.dropped(), 2u);
  EXPECT_TRUE(cloud.budget_bound());
  const std::vector<Puff> puffs = cloud.puffs(10.0);
  ASSERT_EQ(puffs.size(), 3u);
  EXPECT_NEAR(puffs[0].position_m.x, 2.0, 1e-9);  // the two oldest went
}

}  // namespace
}  // namespace littoral::emitters
