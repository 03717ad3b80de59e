// The world without GL on the real Kilauea coast (the 30 m DEM with the ETOPO5 bathymetry): one
// ocean that the fleet samples and the frame draws, evaluated at the frame's time; the same
// ground truth whatever frames came before (any order, any shard); a sensor on a boat's mount
// where the mount is; the still water's depth and the sea level from the package; only what
// the plan asks for is built.

#include "data-prep/prep_fixtures.hpp"
#include "scene/plan.hpp"
#include "support/patrol_boat.hpp"
#include "support/test_paths.hpp"
#include "terrain/geoid.hpp"
#include "world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::world {
namespace {

const GeodeticPosition kAnchor = prep::test::kilauea_anchor();

class WorldTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { package_ = new std::string(prep::test::prepare_kilauea_coast("world_package")); }
  static void TearDownTestSuite() { delete package_; }

  // A patrol boat under way west over 690 m of water, a barge, a camera on the patrol boat.
  static Scene scene() {
    Scene s;
    s.name = "world";
    s.seed = 3;
    s.anchor = kAnchor;
    s.terrain.package = *package_;
    s.ocean = OceanSceneConfig{};
    s.ocean->wind_speed_mps = 9.0;
    const BoatConfig patrol = test::patrol_boat();
    BoatConfig barge = patrol;
    barge.name = "barge";
    barge.hull = HullShape::kBox;
    barge.speed_mps = 0.0;
    barge.position = LocalPosition{9000.0, -4300.0, 0.0};
    s.boats = {patrol, barge};
    SensorConfig mounted;
    mounted.name = "mast";
    mounted.follow = SensorFollow{"patrol", -30.0, 0.0, 12.0, 0};
    mounted.attitude = {0.0, -20.0, 0.0};
    mounted.position = LocalPosition{9500.0, -5200.0, 12.0};
    s.sensors = {mounted};
    return s;
  }

  static std::string* package_;
};
std::string* WorldTest::package_ = nullptr;

TEST_F(WorldTest, OneOceanForTheFleetAndTheFrame) {
  const Scene s = scene();
  const Plan plan = make_plan(s, probe_package(*s.terrain.package));
  World world(s, plan);
  ASSERT_NE(world.ocean(), nullptr);
  ASSERT_NE(world.fleet(), nullptr);
  EXPECT_TRUE(world.ocean()->config().velocities);  // the fleet's drag needs them
  world.advance_to(1.25);
  // Every band at the frame's time (the fleet's steps evaluated only the bands under the boats).
  EXPECT_TRUE(world.ocean()->complete());
  EXPECT_EQ(world.ocean()->time(), 1.25);
  EXPECT_EQ(world.time_s(), 1.25);
  EXPECT_NEAR(world.fleet()->time(), 1.2333333, 1e-6);  // the physics step at or before it
  EXPECT_EQ(world.foam(0).size(), static_cast<std::size_t>(world.ocean()->config().n * world.ocean()->config().n));
}

// Any frame order, shard or rerun sees the same world at a time, its boats and their wakes.
TEST_F(WorldTest, GroundTruthDependsOnTheTimeAlone) {
  Scene s = scene();
  emitters::EmitterConfig exhaust;
  exhaust.position_m = {-8.0, 0.0, 3.0};
  exhaust.rate_hz = 15.0;
  s.boats.front().plumes = {exhaust};
  const Plan plan = make_plan(s, probe_package(*s.terrain.package));
  World stepped(s, plan), direct(s, plan), back(s, plan);
  for (const double t : {0.5, 1.0, 1.7, 2.0}) stepped.advance_to(t);
  direct.advance_to(2.0);
  back.advance_to(3.0);
  back.advance_to(2.0);  // back in time: from the start again
  const GroundTruth a = stepped.ground_truth(), b = direct.ground_truth(), c = back.ground_truth();
  ASSERT_EQ(a.boats.size(), 2u);
  for (std::size_t i = 0; i < a.boats.size(); ++i) {
    EXPECT_EQ(a.boats[i].local_m, b.boats[i].local_m) << i;
    EXPECT_EQ(a.boats[i].local_m, c.boats[i].local_m) << i;
    EXPECT_EQ(a.boats[i].velocity_mps, b.boats[i].velocity_mps) << i;
    EXPECT_EQ(a.boats[i].heading_deg, c.boats[i].heading_deg) << i;
    EXPECT_EQ(a.boats[i].wake_particles, b.boats[i].wake_particles) << i;
    EXPECT_EQ(a.boats[i].wake_particles, c.boats[i].wake_particles) << i;
    EXPECT_EQ(a.boats[i].foam_area_m2, b.boats[i].foam_area_m2) << i;
    EXPECT_EQ(a.boats[i].foam_area_m2, c.boats[i].foam_area_m2) << i;
    EXPECT_EQ(a.boats[i].spray_launched, b.boats[i].spray_launched) << i;
    EXPECT_EQ(a.boats[i].spray_launched, c.boats[i].spray_launched) << i;
    EXPECT_EQ(a.boats[i].plume_puffs, c.boats[i].plume_puffs) << i;
  }
  // The puffs (the patrol boat's exhaust and its bow spray) too, to the bit.
  ASSERT_TRUE(a.puffs && b.puffs && c.puffs);
  EXPECT_EQ(*a.boats[0].plume_puffs, 30u);  // 15 a second for 2 s
  EXPECT_EQ(a.puffs->alive, c.puffs->alive);
  const std::vector<emitters::Puff> pa = stepped.puffs()->puffs(2.0), pc = back.puffs()->puffs(2.0);
  ASSERT_EQ(pa.size(), pc.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].position_m, pc[i].position_m) << i;
    EXPECT_EQ(pa[i].temperature_k, pc[i].temperature_k) << i;
  }
  ASSERT_TRUE(a.boats[0].foam_area_m2.has_value());
  EXPECT_GT(*a.boats[0].foam_area_m2, 0.0);  // the patrol boat's trail
  // The wake (on by default: the patrol boat is under way) is the same whatever came before.
  ASSERT_TRUE(a.wakes && b.wakes && c.wakes);
  EXPECT_GT(a.wakes->particles, 0u);
  EXPECT_EQ(a.wakes->volume_m3, b.wakes->volume_m3);
  EXPECT_EQ(a.wakes->volume_m3, c.wakes->volume_m3);
  EXPECT_EQ(a.wakes->split, c.wakes->split);
  // The patrol boat went west about 12 m in 2 s; the barge stayed within a metre.
  EXPECT_LT(a.boats[0].local_m.x, 9500.0 - 8.0);
  EXPECT_GT(a.boats[0].local_m.x, 9500.0 - 13.0);
  EXPECT_LT(std::hypot(a.boats[1].local_m.x - 9000.0, a.boats[1].local_m.y + 4300.0), 1.0);
  EXPECT_EQ(a.time_s, 2.0);
}

// The mount: 30 m astern (east of a boat heading west) and 12 m above its waterline, the
// sensor's heading turned by the boat's.
TEST_F(WorldTest, ASensorOnItsBoatsMount) {
  const Scene s = scene();
  const Plan plan = make_plan(s, probe_package(*s.terrain.package));
  World world(s, plan);
  world.advance_to(2.0);
  const BoatTruth boat = world.ground_truth().boats.front();
  const SensorConfig posed = world.posed(s.sensors.front());
  const auto& at = std::get<LocalPosition>(posed.position);
  const double yaw = (90.0 - boat.heading_deg) * std::numbers::pi / 180.0;
  EXPECT_NEAR(at.x_m, boat.local_m.x - 30.0 * std::cos(yaw), 1e-9);
  EXPECT_NEAR(at.y_m, boat.local_m.y - 30.0 * std::sin(yaw), 1e-9);
  EXPECT_NEAR(at.z_m, boat.local_m.z + 12.0, 1e-9);
  EXPECT_NEAR(posed.attitude.heading_deg, std::fmod(boat.heading_deg + 360.0, 360.0), 1e-9);
  EXPECT_NEAR(posed.attitude.pitch_deg, -20.0, 1e-12);
}

// Depth and sea level come from the package through the world: the ETOPO5 sea 5 km off the
// coast is about 690 m deep, the sea level is the EGM96 geoid there, and the boats felt it.
TEST_F(WorldTest, StillWaterFromThePackage) {
  const Scene s = scene();
  const Plan plan = make_plan(s, probe_package(*s.terrain.package));
  World world(s, plan);
  ASSERT_NE(world.still_water(), nullptr);
  const double depth = world.still_water()->depth_m(9500.0, -5200.0);
  EXPECT_GT(depth, 500.0);
  EXPECT_LT(depth, 2000.0);
  EXPECT_EQ(world.still_water()->depth_m(0.0, 0.0), 0.0);  // the anchor is on land
  const GeodeticPosition p = world.frame().to_geodetic(LocalPosition{9500.0, -5200.0, 0.0});
  EXPECT_NEAR(world.sea_level_m(9500.0, -5200.0),
              terrain::Egm96Geoid::load().undulation_m(p.lat_deg, p.lon_deg), 1e-9);
  world.advance_to(0.5);
  ASSERT_TRUE(world.ground_truth().boats.front().water_depth_m.has_value());
  EXPECT_NEAR(*world.ground_truth().boats.front().water_depth_m, depth, 50.0);
}

// Every field of every cascade and band, and the foam planes, of the world's sea at its time.
std::vector<std::vector<float>> sea_of(const World& world) {
  std::vector<std::vector<float>> planes;
  const ocean::OceanSurface& sea = *world.ocean();
  const std::size_t texels = static_cast<std::size_t>(sea.config().n) * sea.config().n;
  for (int b = 0; b < static_cast<int>(sea.bands().size()); ++b) {
    for (int c = 0; c < sea.config().cascades; ++c) {
      for (int f = 0; f < ocean::kFieldCount; ++f) {
        if (!sea.cascade(b, c).has(static_cast<ocean::Field>(f))) continue;
        const float* field = sea.cascade(b, c).field(static_cast<ocean::Field>(f));
        planes.emplace_back(field, field + texels);
      }
    }
  }
  for (int c = 0; c < sea.config().cascades; ++c) planes.push_back(world.foam(c));
  return planes;
}

// The world's field texels (what the water pass uploads), every plane of every layer.
std::vector<std::vector<float>> texels_of(World& world) {
  std::vector<std::vector<float>> planes;
  for (const ocean::FieldTexels& t : world.field_texels()) {
    planes.push_back(t.displacement);
    planes.push_back(t.slopes);
  }
  return planes;
}

// The next frame's sea evaluated on its own thread while this one draws is the sea evaluated in
// place, to the byte; a frame other than the one expected is evaluated in place.
TEST_F(WorldTest, TheSeaEvaluatedAheadIsTheSeaEvaluatedInPlace) {
  Scene s = scene();
  s.boats.clear();
  s.sensors.front().follow.reset();
  const Plan plan = make_plan(s, probe_package(*s.terrain.package));
  World ahead(s, plan), in_place(s, plan);
  const std::vector<double> times = {0.0, 0.1, 0.2, 0.45, 0.6};
  for (std::size_t k = 0; k < times.size(); ++k) {
    ahead.advance_to(times[k]);
    in_place.advance_to(times[k]);
    EXPECT_EQ(ahead.last_ocean_ahead_ms() > 0.0, k > 0) << "frame " << k;
    EXPECT_TRUE(ahead.ocean()->complete());
    EXPECT_EQ(ahead.ocean()->time(), times[k]);
    EXPECT_TRUE(sea_of(ahead) == sea_of(in_place)) << "frame " << k;
    // The texels too (built ahead once asked for: from frame 1 on), and their mip chains.
    EXPECT_EQ(ahead.field_texels_current(), k > 0) << "frame " << k;
    EXPECT_FALSE(in_place.field_texels_current()) << "frame " << k;
    const std::vector<std::vector<float>> texels = texels_of(ahead);
    ASSERT_EQ(texels.size(), 2 * ahead.ocean()->bands().size() * ahead.ocean()->specs().size());
    EXPECT_TRUE(texels == texels_of(in_place)) << "frame " << k;
    if (k + 1 < times.size()) ahead.evaluate_ahead(times[k + 1]);
  }
  ahead.evaluate_ahead(9.0);  // expected, but another frame comes
  ahead.advance_to(1.5);
  in_place.advance_to(1.5);
  EXPECT_EQ(ahead.last_ocean_ahead_ms(), 0.0);
  EXPECT_FALSE(ahead.field_texels_current());
  EXPECT_TRUE(sea_of(ahead) == sea_of(in_place));
  EXPECT_TRUE(texels_of(ahead) == texels_of(in_place));
}

// With boats, which step the bands under them between the frames, the sea evaluated ahead and
// swapped in is the sea in place, and the boats feel the same sea: their states to the bit.
TEST_F(WorldTest, TheSeaEvaluatedAheadUnderBoatsIsTheSeaInPlace) {
  const Scene s = scene();  // the worlds keep the scene and the plan they are given
  const Plan plan = make_plan(s, probe_package(*s.terrain.package));
  World ahead(s, plan), in_place(s, plan);
  const std::vector<double> times = {0.0, 0.1, 0.2, 0.5, 0.6};
  for (std::size_t k = 0; k < times.size(); ++k) {
    ahead.advance_to(times[k]);
    in_place.advance_to(times[k]);
    EXPECT_EQ(ahead.last_ocean_ahead_ms() > 0.0, k > 0) << "frame " << k;
    EXPECT_TRUE(ahead.ocean()->complete());
    EXPECT_TRUE(sea_of(ahead) == sea_of(in_place)) << "frame " << k;
    const GroundTruth a = ahead.ground_truth(), b = in_place.ground_truth();
    ASSERT_EQ(a.boats.size(), 2u);
    for (std::size_t i = 0; i < a.boats.size(); ++i) {
      EXPECT_EQ(a.boats[i].local_m, b.boats[i].local_m) << "frame " << k << ", boat " << i;
      EXPECT_EQ(a.boats[i].velocity_mps, b.boats[i].velocity_mps)
          << "frame " << k << ", boat " << i;
      EXPECT_EQ(a.boats[i].roll_deg, b.boats[i].roll_deg) << "frame " << k << ", boat " << i;
      EXPECT_EQ(a.boats[i].swept_volume_m3, b.boats[i].swept_volume_m3)
          << "frame " << k << ", boat " << i;
    }
    EXPECT_EQ(ahead.field_texels_current(), k > 0) << "frame " << k;
    EXPECT_TRUE(texels_of(ahead) == texels_of(in_place)) << "frame " << k;
    if (k + 1 < times.size()) ahead.evaluate_ahead(times[k + 1]);
  }
}

// Only what the plan asks for: no [ocean] table, no ocean; no boats, no fleet; the reference
// renderer's mesh only for it.
TEST_F(WorldTest, BuildsOnlyWhatThePlanAsks) {
  Scene s = scene();
  s.ocean.reset();
  s.boats.clear();
  s.sensors.front().follow.reset();
  const Plan plan = make_plan(s, probe_package(*s.terrain.package));
  World world(s, plan);
  EXPECT_EQ(world.ocean(), nullptr);
  EXPECT_EQ(world.fleet(), nullptr);
  EXPECT_EQ(world.reference_mesh(), nullptr);
  EXPECT_TRUE(world.ground_truth().boats.empty());
  world.advance_to(1.0);  // nothing to step
  EXPECT_EQ(world.time_s(), 1.0);
}

}  // namespace
}  // namespace littoral::world
