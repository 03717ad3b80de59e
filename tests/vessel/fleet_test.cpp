// The boats of a scene (vessel/fleet.hpp): a box floats at its design draft on the sea level; a
// boat under way keeps its heading; the fixed physics step makes a frame's boats the same in any
// order of frames (going back restarts from the start); in a sea the boat rides the waves and
// stays bounded.

#include "vessel/fleet.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace littoral::vessel {
namespace {

const geo::SceneFrame kFrame(GeodeticPosition{19.30, -155.20, 0.0});

BoatStart box_start(double heading_deg, double speed_mps) {
  BoatStart start;
  start.config.name = "box";
  start.config.hull = HullShape::kBox;
  start.config.length_m = 8.0;
  start.config.beam_m = 3.0;
  start.config.draft_m = 0.5;
  start.config.freeboard_m = 1.0;
  start.config.heading_deg = heading_deg;
  start.config.speed_mps = speed_mps;
  start.x_m = 100.0;
  start.y_m = -50.0;
  start.sea_level_m = 30.0;  // a geoid 30 m above the ellipsoid
  return start;
}

TEST(FleetTest, DesignMassFloatsAtTheDesignDraft) {
  const BoatStart start = box_start(0.0, 0.0);
  const VesselConfig config = vessel_config(start.config);
  EXPECT_NEAR(config.mass_kg, 1025.0 * 8.0 * 3.0 * 0.5, 1e-9);
  BoatConfig wigley = start.config;
  wigley.hull = HullShape::kWigley;
  EXPECT_NEAR(vessel_config(wigley).mass_kg, 1025.0 * 4.0 / 9.0 * 8.0 * 3.0 * 0.5, 1e-9);
  Fleet fleet({start}, std::nullopt, 0.0, kFrame);
  fleet.advance_to(5.0);
  EXPECT_NEAR(fleet.time(), 5.0, 1e-9);
  const VesselState& s = fleet.vessel(0).state();
  EXPECT_NEAR(s.position.z, 30.0, 2e-3);  // the body origin is the design waterline
  EXPECT_NEAR(s.position.x, 100.0, 1e-6);
  // The hull's keel sits the draft below the water.
  double keel = 1e9;
  for (const glm::dvec3& v : fleet.hull_vertices(0)) keel = std::min(keel, v.z);
  EXPECT_NEAR(keel, 30.0 - 0.5, 2e-3);
}

TEST(FleetTest, ABoatUnderWayKeepsItsHeading) {
  Fleet fleet({box_start(90.0, 3.0)}, std::nullopt, 10.0, kFrame);  // heading east at 3 m/s
  fleet.advance_to(12.0);
  const VesselState& s = fleet.vessel(0).state();
  EXPECT_GT(s.position.x - 100.0, 2.0);   // drag slows it, but it went east
  EXPECT_LT(s.position.x - 100.0, 6.0);
  EXPECT_NEAR(s.position.y, -50.0, 1e-3);
  const glm::dvec3 bow = s.orientation * glm::dvec3(1.0, 0.0, 0.0);
  EXPECT_NEAR(std::atan2(bow.y, bow.x), 0.0, 1e-4);  // still east (6e-6 rad of yaw measured)
}

TEST(FleetTest, FramesInAnyOrderGetTheSameBoats) {
  ocean::OceanConfig sea;
  sea.sea.wind_speed_mps = 8.0;
  sea.n = 64;
  sea.cascades = 1;
  sea.seed = 4;
  const std::vector<BoatStart> boats{box_start(30.0, 2.0)};
  Fleet forward(boats, sea, 0.0, kFrame), jumped(boats, sea, 0.0, kFrame);
  forward.advance_to(1.0);
  forward.advance_to(2.0);
  jumped.advance_to(2.0);
  const VesselState& a = forward.vessel(0).state();
  const VesselState& b = jumped.vessel(0).state();
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.orientation, b.orientation);
  forward.advance_to(1.0);  // back in time: restarts from the start
  Fleet fresh(boats, sea, 0.0, kFrame);
  fresh.advance_to(1.0);
  EXPECT_EQ(forward.vessel(0).state().position, fresh.vessel(0).state().position);
  // It rode the waves: moved vertically, stayed near the sea level, and stayed finite.
  EXPECT_GT(std::abs(a.position.z - 30.0), 1e-3);
  EXPECT_LT(std::abs(a.position.z - 30.0), 3.0);
  EXPECT_TRUE(std::isfinite(a.velocity.x + a.velocity.y + a.velocity.z));
}

// Boats feel the depth under them: the same sea, one box over deep water and one where the
// depth function says 0.2 m (a tenth of the shallowest band's waves, fading to the shore): the
// shallow box barely heaves, the deep one rides the waves; each reports the depth it felt.
TEST(FleetTest, BoatsFeelTheDepthUnderThem) {
  ocean::OceanConfig sea;
  sea.sea.wind_speed_mps = 10.0;
  sea.n = 64;
  sea.cascades = 1;
  sea.seed = 4;
  sea.depth_bands_m = {8.0, 2.0};
  BoatStart deep = box_start(0.0, 0.0), shallow = box_start(0.0, 0.0);
  shallow.x_m = -100.0;
  const auto depth = [](double x_m, double) { return x_m < 0.0 ? 0.2 : ocean::kDeep; };
  Fleet fleet({deep, shallow}, sea, 0.0, kFrame, depth);
  double deep2 = 0.0, shallow2 = 0.0;
  int count = 0;
  for (double t = 3.0; t <= 15.0; t += 0.2, ++count) {
    fleet.advance_to(t);
    deep2 += std::pow(fleet.vessel(0).state().position.z - 30.0, 2);
    shallow2 += std::pow(fleet.vessel(1).state().position.z - 30.0, 2);
  }
  EXPECT_EQ(fleet.water_depth_m(0), ocean::kDeep);
  EXPECT_EQ(fleet.water_depth_m(1), 0.2);
  const double deep_rms = std::sqrt(deep2 / count), shallow_rms = std::sqrt(shallow2 / count);
  EXPECT_GT(deep_rms, 0.1);
  EXPECT_LT(shallow_rms, 0.25 * deep_rms);
  // Without a depth function both float on deep water alike (the same sea at both places).
  Fleet deep_only({deep, shallow}, sea, 0.0, kFrame);
  deep_only.advance_to(15.0);
  EXPECT_EQ(deep_only.water_depth_m(1), ocean::kDeep);
}

// A planing hull without a mass floats at its design waterline (its displacement is computed
// from the mesh).
TEST(FleetTest, APlaningHullFloatsAtItsDesignWaterline) {
  BoatStart start = box_start(0.0, 0.0);
  start.config.hull = HullShape::kPlaning;
  start.config.length_m = 10.0;
  start.config.draft_m = 0.6;
  Fleet fleet({start}, std::nullopt, 0.0, kFrame);
  fleet.advance_to(20.0);
  EXPECT_NEAR(fleet.vessel(0).state().position.z, 30.0, 0.01);
}

// The bundled OBJ skiff (data/demo/skiff.obj) is a closed hull with outward faces that floats.
TEST(FleetTest, TheBundledObjSkiffFloats) {
  BoatStart start = box_start(0.0, 0.0);
  start.config.hull = HullShape::kObj;
  start.config.obj = test::data_dir() / "demo/skiff.obj";
  start.config.mass_kg = 400.0;
  const VesselConfig config = vessel_config(start.config);
  const SolidProperties solid = solid_properties(config.hull);
  EXPECT_GT(solid.volume_m3, 2.0);  // about 5 m x 1.8 m x 0.9 m, tapered
  EXPECT_LT(solid.volume_m3, 8.0);
  Fleet fleet({start}, std::nullopt, 0.0, kFrame);
  fleet.advance_to(10.0);
  const double z = fleet.vessel(0).state().position.z;
  // 400 kg displaces 0.39 m^3: it floats with its waterline below the design one.
  EXPECT_LT(z, 30.0 + 0.35);
  EXPECT_GT(z, 30.0 - 0.05);
}

}  // namespace
}  // namespace littoral::vessel
