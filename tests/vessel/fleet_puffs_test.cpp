// The fleet's spray and plumes (vessel/fleet_puffs.hpp): no bow spray below the length Froude
// number's threshold and spray above it; a planing hull's rooster tail by its volume Froude
// number; a plume at its rate, rising and drifting downwind from its mount; a flare for its
// duration; the same cloud after a restart.

#include "vessel/fleet_puffs.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace littoral::vessel {
namespace {

const geo::SceneFrame kFrame(GeodeticPosition{19.30, -155.20, 0.0});

BoatStart boat(HullShape hull, double length, double speed) {
  BoatStart start;
  start.config.name = "b";
  start.config.hull = hull;
  start.config.length_m = length;
  start.config.beam_m = 0.3 * length;
  start.config.draft_m = 0.06 * length;
  start.config.freeboard_m = 0.1 * length;
  start.config.heading_deg = 90.0;  // east
  start.config.speed_mps = speed;  // coasting: no engine
  start.config.water_grid_m = 0.1 * length;
  return start;
}

// Runs the fleet and its puffs to t on the fixed step, as the world does.
void run(Fleet& fleet, FleetPuffs& puffs, double t) {
  const auto steps = static_cast<long long>(std::llround(t / kFleetStep_s));
  for (long long k = 0; k < steps; ++k) {
    const double t0 = static_cast<double>(k) * kFleetStep_s, t1 = static_cast<double>(k + 1) * kFleetStep_s;
    fleet.advance_to(t1);
    puffs.step(t0, t1);
  }
}

FleetPuffs spray_of(const Fleet& fleet, const SprayConfig& spray = {}) {
  return FleetPuffs(&fleet, {}, spray, 100000, glm::dvec3(0.0), 288.15, 290.0, 0.0, 7, {});
}

TEST(FleetPuffsTest, TheBowThrowsSprayAboveItsFroudeNumberOnly) {
  Fleet slow({boat(HullShape::kWigley, 10.0, 2.0)}, std::nullopt, 0.0, kFrame);  // Fr_L 0.20
  FleetPuffs slow_spray = spray_of(slow);
  run(slow, slow_spray, 3.0);
  EXPECT_EQ(slow_spray.spray_launched(0), 0u);
  Fleet fast({boat(HullShape::kWigley, 10.0, 6.0)}, std::nullopt, 0.0, kFrame);  // Fr_L 0.61
  FleetPuffs fast_spray = spray_of(fast);
  run(fast, fast_spray, 3.0);
  EXPECT_GT(fast_spray.spray_launched(0), 5u);  // ~5 a second at the start, fewer as it slows
  // The spray in the air is near the bow, beside it and above the water.
  const glm::dvec3 cg = fast.vessel(0).state().position;
  const std::vector<emitters::Puff> puffs = fast_spray.cloud().puffs(fast.time());
  ASSERT_FALSE(puffs.empty());
  for (const emitters::Puff& p : puffs) {
    EXPECT_EQ(p.kind, emitters::PuffKind::kSpray);
    EXPECT_EQ(p.temperature_k, 290.0);  // the sea's
    EXPECT_LT(std::abs(p.position_m.x - cg.x), 15.0);
    EXPECT_LT(std::abs(p.position_m.y - cg.y), 10.0);
    EXPECT_GE(p.position_m.z, -0.5);
  }
}

TEST(FleetPuffsTest, APlaningHullThrowsARoosterTail) {
  BoatStart planing = boat(HullShape::kPlaning, 8.0, 15.0);
  planing.config.mass_kg = 3000.0;  // Fr of volume 4.0
  planing.config.max_thrust_n = 50000.0;  // holds about 15 m/s
  planing.config.throttle = 1.0;
  Fleet a({planing}, std::nullopt, 0.0, kFrame), b({planing}, std::nullopt, 0.0, kFrame);
  FleetPuffs with_tail = spray_of(a);
  SprayConfig no_tail;
  no_tail.planing_froude = 1.0e3;
  FleetPuffs without_tail = spray_of(b, no_tail);
  run(a, with_tail, 1.5);
  run(b, without_tail, 1.5);
  // 0.5 puffs/m^2 x 2.4 m beam x about 15 m/s over 1.5 s.
  const double tail = static_cast<double>(with_tail.spray_launched(0)) - static_cast<double>(without_tail.spray_launched(0));
  EXPECT_GT(tail, 0.5 * 2.4 * 15.0 * 1.5 * 0.7);
  // The tail's puffs rise high above the water behind the transom.
  double highest = 0.0;
  for (const emitters::Puff& p : with_tail.cloud().puffs(a.time())) highest = std::max(highest, p.position_m.z);
  EXPECT_GT(highest, 1.5);
}

TEST(FleetPuffsTest, APlumeRisesAndDriftsDownwindAtItsRate) {
  BoatStart moored = boat(HullShape::kBox, 12.0, 0.0);
  emitters::EmitterConfig exhaust;
  exhaust.position_m = {-4.0, 0.0, 3.0};
  exhaust.velocity_mps = {0.0, 0.0, 4.0};
  exhaust.rate_hz = 8.0;
  moored.config.plumes = {exhaust};
  Fleet fleet({moored}, std::nullopt, 0.0, kFrame);
  FleetPuffs puffs(&fleet, {}, std::nullopt, 100000, glm::dvec3(0.0, 6.0, 0.0), 288.15, 290.0, 0.0, 7, {});
  run(fleet, puffs, 10.0);
  const std::vector<emitters::Puff> cloud = puffs.cloud().puffs(fleet.time());
  EXPECT_NEAR(static_cast<double>(cloud.size()), 80.0, 1.0);  // 8 a second, none dead yet (life 20 s)
  EXPECT_EQ(puffs.cloud().count(0, emitters::PuffKind::kPlume), cloud.size());
  const emitters::Puff& oldest = cloud.front();
  const glm::dvec3 mount = fleet.vessel(0).pose().origin + glm::dvec3(-4.0, 0.0, 3.0);  // heading east: body x = east
  EXPECT_GT(oldest.position_m.z, mount.z + 20.0);  // 450 K: buoyant, b0 tau tau_b = 22 m and the launch
  EXPECT_GT(oldest.position_m.y, mount.y + 45.0);  // 6 m/s north wind for 10 s, less the lag
  EXPECT_NEAR(oldest.position_m.x, mount.x, 3.0);
  EXPECT_EQ(puffs.spray_launched(0), 0u);  // no spray configured
}

TEST(FleetPuffsTest, AFlareBurnsForItsDurationAndTheCloudRestartsTheSame) {
  emitters::EmitterConfig flare;
  flare.position_m = {100.0, 50.0, 200.0};
  flare.velocity_mps = {0.0, 0.0, -5.0};
  flare.rate_hz = 20.0;
  flare.start_s = 1.0;
  flare.duration_s = 2.0;
  flare.puff.temperature_k = 1500.0;
  flare.puff.life_s = 1.0;
  FleetPuffs puffs(nullptr, {flare}, std::nullopt, 1000, glm::dvec3(3.0, 0.0, 0.0), 288.15, 290.0, 0.0, 7,
                   [](double, double) { return 10.0; });
  const auto step_to = [&](double t0, double t) {
    for (long long k = std::llround(t0 / kFleetStep_s); k < std::llround(t / kFleetStep_s); ++k) {
      puffs.step(static_cast<double>(k) * kFleetStep_s, static_cast<double>(k + 1) * kFleetStep_s);
    }
  };
  step_to(0.0, 0.9);
  EXPECT_TRUE(puffs.cloud().puffs(0.9).empty());
  step_to(0.9, 2.5);
  const std::vector<emitters::Puff> burning = puffs.cloud().puffs(2.5);
  EXPECT_NEAR(static_cast<double>(burning.size()), 20.0, 1.0);  // the last second's
  double mean_x = 0.0;
  for (const emitters::Puff& p : burning) {
    EXPECT_GT(p.position_m.z, 200.0);  // 200 m above the sea level of 10 m, a hot puff rising
    mean_x += p.position_m.x / static_cast<double>(burning.size());
  }
  EXPECT_GT(mean_x, 100.1);  // drifting east in the wind (3 m/s, the puffs half a second old on average)
  step_to(2.5, 5.0);
  EXPECT_TRUE(puffs.cloud().puffs(5.0).empty());  // burnt out
  puffs.reset();
  step_to(0.0, 2.5);
  const std::vector<emitters::Puff> again = puffs.cloud().puffs(2.5);
  ASSERT_EQ(again.size(), burning.size());
  for (std::size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].position_m, burning[i].position_m);
}

// 40 knots on a planing hull, a hull slamming through a turn on the spot: every puff finite, the
// budget binding and counted.
TEST(FleetPuffsTest, FortyKnotsAndATurnOnTheSpotStayFiniteWithinTheBudget) {
  BoatStart fast = boat(HullShape::kPlaning, 8.0, 20.6);
  fast.config.max_thrust_n = 60000.0;
  fast.config.throttle = 1.0;
  BoatStart spin = boat(HullShape::kWigley, 10.0, 0.0);
  spin.x_m = 200.0;
  spin.config.max_thrust_n = 8000.0;
  spin.config.throttle = 1.0;
  spin.config.rudder_deg = 35.0;
  Fleet fleet({fast, spin}, std::nullopt, 0.0, kFrame);
  FleetPuffs puffs(&fleet, {}, SprayConfig{}, 40, glm::dvec3(8.0, -3.0, 0.0), 288.15, 290.0, 0.0, 7, {});
  run(fleet, puffs, 10.0);
  EXPECT_TRUE(puffs.cloud().budget_bound());
  EXPECT_LE(puffs.cloud().size(), 40u);
  EXPECT_GT(puffs.cloud().dropped(), 0u);
  for (const emitters::Puff& p : puffs.cloud().puffs(fleet.time())) {
    EXPECT_TRUE(std::isfinite(p.position_m.x) && std::isfinite(p.position_m.y) && std::isfinite(p.position_m.z));
    EXPECT_TRUE(std::isfinite(p.optical_depth) && p.optical_depth >= 0.0);
    EXPECT_LT(p.position_m.z, 60.0);
  }
}

}  // namespace
}  // namespace littoral::vessel
