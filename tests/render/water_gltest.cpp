// The water pass on a real coast, and boats on it: the Kilauea 30 m DEM with the ETOPO5 bathymetry.
// The drawn sea is the physics query's surface (a nadir view's ranges against rays traced on the
// CPU through OceanSurface::sample); the G-buffer holds the sea-water class and the waves' normals
// for the ladar and IR passes; the same seed and time give the same bytes and time moves the
// waves; an oblique view across the shore has no gap between land and sea; a scene without sea
// or without an [ocean] table builds no ocean.

#include "data-prep/prep_fixtures.hpp"
#include "gl/context.hpp"
#include "lcc/material_table.hpp"
#include "lcc/material_class.hpp"
#include "clipmap/sea_levels.hpp"
#include "render/frame_renderer.hpp"
#include "render/support/flat_package.hpp"
#include "support/patrol_boat.hpp"
#include "support/test_paths.hpp"

#include <glm/geometric.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace littoral::render {
namespace {

const GeodeticPosition kAnchor = prep::test::kilauea_anchor();

class WaterGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { package_ = new std::string(prep::test::prepare_kilauea_coast("water_package")); }
  static void TearDownTestSuite() { delete package_; }
  void SetUp() override { context_ = gl::create_headless_context(); }

  // A sensor `height_m` above the sea at map (x, y), looking down (pitch -90) or obliquely.
  static Scene scene(double x_m, double y_m, double height_m, double pitch_deg, int size_px,
                     double fov_deg) {
    Scene s;
    s.name = "water";
    s.seed = 11;
    s.anchor = kAnchor;
    s.terrain.package = *package_;
    s.output.images = {ImageKind::kRange, ImageKind::kVisual};
    s.ocean = OceanSceneConfig{};
    s.ocean->wind_speed_mps = 9.0;
    s.ocean->finest_cell_m = 0.25;
    SensorConfig sensor;
    sensor.name = "sea";
    sensor.width_px = sensor.height_px = size_px;
    sensor.fov_x_deg = fov_deg;
    sensor.position = LocalPosition{x_m, y_m, height_m};
    sensor.attitude = {170.0, pitch_deg, 0.0};
    s.sensors = {sensor};
    return s;
  }

  static std::string* package_;
  std::unique_ptr<gl::Context> context_;
};
std::string* WaterGLTest::package_ = nullptr;

// The frame's sidecar as `littoral render` writes it (the world is at the frame's time).
nlohmann::json sidecar_of(const FrameRenderer& renderer, const SensorFrame& f) {
  return world::frame_sidecar(renderer.world(), renderer.frame_record(f));
}

// The range along a pixel's ray to the sea surface of the CPU query: the still-water point (the
// geoid, placed in ENU by the scene frame) of the undisplaced grid point the query finds, raised
// by the wave height there (the water pass moves that point by the displacement and the height)
// and by the wakes' height at that grid point when there are wakes.
double traced_range(const ocean::OceanSurface& ocean, const geo::SceneFrame& frame,
                    const clipmap::LevelStore& store, const glm::dvec3& origin,
                    const glm::dvec3& ray, double depth_m, const wake::WaveParticles* wakes = nullptr) {
  double t = 0.0;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const glm::dvec3 at = origin + t * ray;
    const LocalPosition map = frame.to_local(frame.enu_to_geodetic(at));
    const ocean::SurfaceSample s = ocean.sample({map.x_m, map.y_m, depth_m});
    const auto [px, py] = s.undisplaced;
    const glm::dvec3 still = frame.local_to_enu({px, py, store.sea_level_m(px, py)});
    const double wake = wakes ? wakes->at(px, py).height_m : 0.0;
    const double gap = at.z - (still.z + s.height_m + wake);  // height of the ray's point above the sea
    if (std::abs(gap) < 1e-5) break;
    t += gap / -ray.z;
  }
  return t;
}

// |drawn - traced| range over every third pixel of a 64 x 64 frame of open sea, sorted.
std::vector<double> drawn_against_queried(const Scene& s, const SensorFrame& f, const WaterPass& water,
                                          const wake::WaveParticles* wakes = nullptr) {
  const geo::SceneFrame frame(s.anchor);
  const geo::PinholeIntrinsics intrinsics = geo::intrinsics_of(s.sensors.front());
  std::vector<double> errors;
  for (int y = 0; y < 64; y += 3) {
    for (int x = 0; x < 64; x += 3) {
      const float range = f.images.range_m[static_cast<std::size_t>(y) * 64 + x];
      EXPECT_FALSE(std::isnan(range)) << x << ", " << y;
      const glm::dvec3 ray = geo::pixel_ray(intrinsics, f.pose, glm::dvec2(x + 0.5, y + 0.5));
      const double traced = traced_range(water.ocean(), frame, water.store(), f.pose.position_enu, ray,
                                         clipmap::kDeepWater_m, wakes);
      errors.push_back(std::abs(range - traced));
    }
  }
  std::sort(errors.begin(), errors.end());
  return errors;
}

TEST_F(WaterGLTest, TheDrawnSeaIsThePhysicsQuerySurface) {
  // 60 m over open water 4.5 km south-east of the anchor (the bathymetry is ~500 m deep there).
  const Scene s = scene(9500.0, -5200.0, 60.0, -90.0, 64, 20.0);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  ASSERT_NE(renderer.water(), nullptr);
  const SensorFrame f = renderer.render(s.sensors.front());
  const WaterPass& water = *renderer.water();
  EXPECT_LE(water.store().cell_size_m(0), 0.25);
  const std::vector<double> errors = drawn_against_queried(s, f, water);
  const double median = errors[errors.size() / 2], worst = errors.back();
  RecordProperty("median_error_mm", std::to_string(median * 1e3));
  RecordProperty("worst_error_mm", std::to_string(worst * 1e3));
  std::printf("drawn vs queried sea surface over %zu rays: median %.2f mm, worst %.2f mm\n",
              errors.size(), median * 1e3, worst * 1e3);
  // Measured on llvmpipe: median 0.94 mm, worst 10 mm (triangles between 0.23 m vertices
  // against the query's bilinear fields); a sea drawn without its waves would be off by metres.
  EXPECT_LT(median, 0.003);
  EXPECT_LT(worst, 0.025);
}

// With render.clipmap_streaming the water levels come from I/O threads as the land's do: once
// the caches have filled, a streamed frame is the synchronous one, byte for byte.
TEST_F(WaterGLTest, StreamedWaterLevelsSettleToTheSynchronousImage) {
  Scene s = scene(9500.0, -5200.0, 60.0, -40.0, 48, 40.0);
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer synchronous(world);
  const SensorFrame expected = synchronous.render(s.sensors.front());
  s.render.clipmap_streaming = true;
  const Plan streamed_plan = plan_of(s);
  world::World streamed_world(s, streamed_plan);
  FrameRenderer streamed(streamed_world);
  ASSERT_NE(streamed.water(), nullptr);
  ASSERT_NE(streamed.water()->streamer(), nullptr);
  SensorFrame got = streamed.render(s.sensors.front());
  for (int k = 0; k < 200 && (got.clipmap.detail_lowered || got.clipmap.water.detail_lowered); ++k) {
    ASSERT_TRUE(streamed.water()->streamer()->wait_idle(std::chrono::seconds(30)));
    got = streamed.render(s.sensors.front());
  }
  EXPECT_FALSE(got.clipmap.water.detail_lowered);
  EXPECT_EQ(got.clipmap.water.first_level, expected.clipmap.water.first_level);
  EXPECT_GE(streamed.water()->streamer()->counters().blocking_fills, 1u);  // its coarsest, first
  ASSERT_EQ(got.images.range_m.size(), expected.images.range_m.size());
  EXPECT_EQ(0, std::memcmp(got.images.range_m.data(), expected.images.range_m.data(),
                           got.images.range_m.size() * sizeof(float)));
  EXPECT_EQ(got.images.visual_rgb, expected.images.visual_rgb);
}

TEST_F(WaterGLTest, TheGBufferSeesSeaWaterAndItsWaves) {
  Scene s = scene(9500.0, -5200.0, 200.0, -90.0, 48, 30.0);
  s.output.images = {ImageKind::kRange, ImageKind::kLwir};
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  renderer.keep_surface(true);
  const SensorFrame f = renderer.render(s.sensors.front());
  double tilt_sum = 0.0;
  for (std::size_t p = 0; p < f.images.pixel_count(); ++p) {
    EXPECT_EQ(std::lround(f.images.surface[4 * p + 3]), static_cast<long>(lcc::Material::kSeaWater));
    const glm::dvec3 n(f.images.surface[4 * p], f.images.surface[4 * p + 1], f.images.surface[4 * p + 2]);
    EXPECT_NEAR(glm::length(n), 1.0, 1e-3);
    EXPECT_GT(n.z, 0.5);
    tilt_sum += 1.0 - n.z;
  }
  // The waves tilt the normals (a flat sea would give n = up everywhere).
  EXPECT_GT(tilt_sum / static_cast<double>(f.images.pixel_count()), 1e-4);
  ASSERT_EQ(f.images.lwir.size(), f.images.pixel_count());
  for (const float radiance : f.images.lwir) EXPECT_TRUE(std::isfinite(radiance) && radiance > 0.0f);
}

TEST_F(WaterGLTest, SameSeedSameBytesAndTimeMovesTheWaves) {
  Scene s = scene(9500.0, -5200.0, 60.0, -90.0, 32, 20.0);
  s.frames = {1.0, 2};
  const Plan plan = plan_of(s);
  std::vector<float> first, again, later;
  {
    world::World world(s, plan);
    FrameRenderer renderer(world);
    first = renderer.render(s.sensors.front(), 0).images.range_m;
    later = renderer.render(s.sensors.front(), 1).images.range_m;
  }
  {
    world::World world(s, plan);
    FrameRenderer renderer(world);
    again = renderer.render(s.sensors.front(), 0).images.range_m;
  }
  ASSERT_EQ(first.size(), again.size());
  EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(float)), 0);
  double moved = 0.0;
  for (std::size_t p = 0; p < first.size(); ++p) moved = std::max(moved, double{std::abs(first[p] - later[p])});
  EXPECT_GT(moved, 0.05);  // a 9 m/s sea moves by more than 5 cm in one second
}

bool same_bytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// The fly window's clock: each frame names the next one's time (FrameRenderer::set_next_time),
// whose sea is then evaluated while this frame draws. The frames are those of the sea evaluated
// in place, to the bit, at uneven steps; a time other than the one named is evaluated in place.
TEST_F(WaterGLTest, TheSeaEvaluatedAheadOfAnExplicitClockIsTheSeaInPlace) {
  const Scene s = scene(9500.0, -5200.0, 60.0, -90.0, 32, 20.0);
  const Plan plan = plan_of(s);
  const std::vector<double> times{0.0, 0.04, 0.1, 0.13, 0.5};
  world::World ahead_world(s, plan), in_place_world(s, plan);
  FrameRenderer ahead(ahead_world), in_place(in_place_world);
  for (std::size_t k = 0; k < times.size(); ++k) {
    // The last frame names a time it is not rendered at: that sea is discarded.
    ahead.set_next_time(k + 1 < times.size() ? times[k + 1] : 0.6);
    const SensorFrame got = ahead.render(s.sensors.front(), static_cast<int>(k), times[k]);
    const SensorFrame expected = in_place.render(s.sensors.front(), static_cast<int>(k), times[k]);
    EXPECT_TRUE(same_bytes(got.images.range_m, expected.images.range_m)) << "frame " << k;
    EXPECT_TRUE(same_bytes(got.images.visual_rgb, expected.images.visual_rgb)) << "frame " << k;
    EXPECT_EQ(expected.ocean_ahead_ms, 0.0) << "frame " << k;
    if (k > 0) {
      EXPECT_GT(got.ocean_ahead_ms, 0.0) << "frame " << k << ": the sea evaluated ahead swapped in";
    }
  }
  ahead.set_next_time(std::nullopt);
  const SensorFrame later = ahead.render(s.sensors.front(), 5, 0.7);
  EXPECT_EQ(later.ocean_ahead_ms, 0.0) << "0.6 was named, 0.7 rendered: the sea evaluated in place";
  EXPECT_TRUE(
      same_bytes(later.images.range_m, in_place.render(s.sensors.front(), 5, 0.7).images.range_m));
}

// Looking along the coast from 300 m: every ray that points below the horizon meets land or sea.
TEST_F(WaterGLTest, LandAndSeaMeetWithoutAGap) {
  Scene s = scene(9000.0, -1500.0, 300.0, -8.0, 160, 50.0);
  s.sensors.front().height_px = 120;
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  const SensorFrame f = renderer.render(s.sensors.front());
  const geo::PinholeIntrinsics intrinsics = geo::intrinsics_of(s.sensors.front());
  const double dip = std::sqrt(2.0 * 300.0 / 6.371e6);
  int below = 0, holes = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      const glm::dvec3 ray = geo::pixel_ray(intrinsics, f.pose, glm::dvec2(x + 0.5, y + 0.5));
      if (ray.z > -2.0 * dip) continue;
      ++below;
      holes += std::isnan(f.images.range_m[static_cast<std::size_t>(y) * 160 + x]);
    }
  }
  EXPECT_GT(below, 10000);
  EXPECT_EQ(holes, 0);
}

TEST_F(WaterGLTest, NoSeaOrNoOceanTableBuildsNoOcean) {
  {  // an [ocean] table over a package without sea (flat land at 100 m)
    const package::TerrainPackage land = test::flat_package(
        "water_no_sea", {36.958, -3.459, 0.0}, 12, 12, std::vector<double>(144, 100.0), -3.465, 36.964);
    Scene s = scene(0.0, 0.0, 500.0, -90.0, 16, 20.0);
    s.anchor = {36.958, -3.459, 0.0};
    s.terrain.package = land.location();
    const geo::SceneFrame frame(s.anchor);
    const Plan plan = plan_of(s);
    world::World world(s, plan);
    FrameRenderer renderer(world);
    EXPECT_EQ(renderer.water(), nullptr);
    EXPECT_EQ(clipmap::count_sea_cells(land), 0u);
  }
  {  // sea in the package but no [ocean] table
    Scene s = scene(9500.0, -5200.0, 60.0, -90.0, 16, 20.0);
    s.ocean.reset();
    const geo::SceneFrame frame(s.anchor);
    const Plan plan = plan_of(s);
    world::World world(s, plan);
    FrameRenderer renderer(world);
    EXPECT_EQ(renderer.water(), nullptr);
    EXPECT_GT(clipmap::count_sea_cells(*world.package()), 1000u);
  }
}

using test::patrol_boat;  // a 24 m Wigley hull at 6 m/s heading west, on the open water of the first test

// Boats: a Wigley hull under a nadir camera is drawn with its deck at the
// freeboard above the sea level and the vessel_hull class in the G-buffer, radiates as that class
// in the LWIR, and moves ahead in later frames; the sidecar's ground truth follows it.
TEST_F(WaterGLTest, BoatsAreDrawnInEveryPassAndMove) {
  Scene s = scene(9500.0, -5200.0, 80.0, -90.0, 64, 30.0);
  s.sensors.front().attitude = {0.0, -90.0, 0.0};
  s.output.images = {ImageKind::kRange, ImageKind::kVisual, ImageKind::kLwir};
  s.frames = {1.0, 3};
  s.boats = {patrol_boat()};
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  renderer.keep_surface(true);
  ASSERT_NE(world.fleet(), nullptr);
  const SensorFrame first = renderer.render(s.sensors.front(), 0);
  const nlohmann::json boats = sidecar_of(renderer, first)["boats"];
  const std::size_t centre = 32 * 64 + 32;
  // The deck, 2 m above the sea level, under a camera 80 m above it (the frame at t = 0: the boat
  // as placed, on its design waterline).
  const double sea_level = renderer.water()->store().sea_level_m(9500.0, -5200.0);
  const double camera_above_sea = first.pose.geodetic.height_m - sea_level;
  EXPECT_NEAR(first.images.range_m[centre], camera_above_sea - 2.0, 0.05);
  // The deck's own material code (the vessel_hull row, as no [[boat.part]] replaces it).
  EXPECT_EQ(std::lround(first.images.surface[4 * centre + 3]),
            boats[0]["part_material_codes"]["deck"].get<long>());
  EXPECT_EQ(boats[0]["part_material_codes"]["hull"].get<int>(), lcc::kFirstExtraMaterial);
  EXPECT_EQ(std::lround(first.images.surface[3]), static_cast<long>(lcc::Material::kSeaWater));
  EXPECT_NE(first.images.lwir[centre], first.images.lwir[0]);
  ASSERT_TRUE(boats.is_array());
  EXPECT_EQ(boats[0]["name"], "patrol");
  // The depth it feels, from the package's ETOPO5 bathymetry 5 km off the coast: about 690 m,
  // deep water for the waves.
  const nlohmann::json& depth = boats[0]["water_depth_m"];
  ASSERT_TRUE(depth.is_number()) << depth;
  EXPECT_GT(depth.get<double>(), 500.0);
  EXPECT_LT(depth.get<double>(), 2000.0);
  EXPECT_EQ(world.fleet()->water_depth_m(0), depth.get<double>());
  // Two seconds later it has gone west about 12 m (slowed a little by drag) and the centre pixel
  // sees the sea behind it or its stern.
  const SensorFrame later = renderer.render(s.sensors.front(), 2);
  const nlohmann::json later_boats = sidecar_of(renderer, later)["boats"];
  const double x = later_boats[0]["local_m"][0].get<double>();
  EXPECT_LT(x, 9500.0 - 8.0);
  EXPECT_GT(x, 9500.0 - 13.0);
  EXPECT_LT(std::abs(later_boats[0]["local_m"][1].get<double>() + 5200.0), 0.5);
  EXPECT_NE(later.images.range_m[centre], first.images.range_m[centre]);
}

// Boats' parts and hot spots: the patrol boat's deck painted red with its own
// laser reflectance and LWIR emissivity, and an engine hot spot of 420 K and 1.5 m on the deck
// amidships, under a nadir camera 80 m up (0.66 m pixels): deck pixels carry the deck's code
// and, away from the spot, exactly its row's temperature at the sun's elevation; the hottest
// pixel sits over the spot and reads the closed form's temperature for its distance; the LWIR
// sees it hotter by the Planck integral; the visual deck is red.
TEST_F(WaterGLTest, BoatPartsAndHotSpotsReachEverySensor) {
  Scene s = scene(9500.0, -5200.0, 80.0, -90.0, 64, 30.0);
  s.sensors.front().attitude = {0.0, -90.0, 0.0};
  s.output.images = {ImageKind::kRange, ImageKind::kVisual, ImageKind::kLwir};
  BoatConfig boat = patrol_boat();
  BoatPartConfig deck;
  deck.part = "deck";
  deck.albedo = std::array<double, 3>{0.6, 0.05, 0.05};
  deck.emissivity_lwir = 0.8;
  deck.reflectance_1064 = 0.7;
  boat.parts = {deck};
  boat.hot_spots = {HotSpotConfig{0.0, 0.0, 2.0, 1.5, 420.0}};
  s.boats = {boat};
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  renderer.keep_surface(true);
  const SensorFrame f = renderer.render(s.sensors.front(), 0);
  const long deck_code = sidecar_of(renderer, f)["boats"][0]["part_material_codes"]["deck"].get<long>();
  const lcc::MaterialProperties vessel = lcc::MaterialTable::builtin()[lcc::Material::kVesselHull];
  const double part_t = vessel.temperature(s.sun.elevation_deg);
  std::size_t deck_pixels = 0, hottest = 0, cool = 0;
  double hottest_t = 0.0;
  for (std::size_t p = 0; p < f.images.pixel_count(); ++p) {
    if (std::lround(f.images.surface[4 * p + 3]) != deck_code) continue;
    ++deck_pixels;
    const double t = f.images.blend[4 * p + 2];
    EXPECT_GE(t, part_t - 1e-3);
    EXPECT_LE(t, 420.0 + 1e-3);
    if (t > hottest_t) hottest_t = t, hottest = p;
    const long dx = static_cast<long>(p % 64) - 32, dy = static_cast<long>(p / 64) - 32;
    if (dx * dx + dy * dy > 12 * 12) {  // more than 7.9 m from the spot: the part's temperature
      EXPECT_NEAR(t, part_t, 1e-3) << p;
      cool = p;
    }
  }
  ASSERT_GT(deck_pixels, 150u);
  ASSERT_GT(cool, 0u);
  // The hottest pixel is within two pixels of the image centre (the spot under the camera) and
  // as hot as the closed form at its distance from the spot allows (at most 1.4 m off centre).
  const long hx = static_cast<long>(hottest % 64) - 32, hy = static_cast<long>(hottest / 64) - 32;
  EXPECT_LE(hx * hx + hy * hy, 8);
  EXPECT_GT(hottest_t, part_t + (420.0 - part_t) * std::exp(-1.4 * 1.4 / 2.25));
  EXPECT_GT(f.images.lwir[hottest], 1.5 * f.images.lwir[cool]);
  // The red deck in the visual.
  const std::size_t c = cool * 3;
  EXPECT_GT(f.images.visual_rgb[c], 4.0f * f.images.visual_rgb[c + 1]);
  // The deck's row has the scene's values and the rest of vessel_hull's (the ladar's and IR's).
  const vessel::FleetAppearance& look = world.appearance();
  const lcc::MaterialProperties& row = *look.materials.find(static_cast<int>(deck_code));
  EXPECT_EQ(row.reflectance_1064, 0.7);
  EXPECT_EQ(row.emissivity_lwir, 0.8);
  EXPECT_EQ(row.emissivity_mwir, vessel.emissivity_mwir);
}

// A sensor on the boat's mount, 30 m astern and 12 m up, looking ahead and down: the boat stays
// where it was in the image while it moves 12 m; the sensor's pose follows it.
TEST_F(WaterGLTest, ASensorFollowsItsBoat) {
  Scene s = scene(0.0, 0.0, 0.0, -20.0, 64, 40.0);
  s.output.images = {ImageKind::kRange};
  s.frames = {1.0, 3};
  s.boats = {patrol_boat()};
  SensorConfig& sensor = s.sensors.front();
  sensor.follow = SensorFollow{"patrol", -30.0, 0.0, 12.0, 0};
  sensor.attitude = {0.0, -20.0, 0.0};  // relative to the boat's heading
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  renderer.keep_surface(true);
  auto boat_pixels = [](const SensorFrame& f) {
    std::vector<std::size_t> pixels;
    for (std::size_t p = 0; p < f.images.pixel_count(); ++p) {
      if (std::lround(f.images.surface[4 * p + 3]) >= lcc::kFirstExtraMaterial) {
        pixels.push_back(p);
      }
    }
    return pixels;
  };
  const SensorFrame first = renderer.render(sensor, 0), later = renderer.render(sensor, 2);
  const std::vector<std::size_t> a = boat_pixels(first), b = boat_pixels(later);
  ASSERT_GT(a.size(), 100u);
  // The sensor moved with the boat (west, about 12 m) and kept its station astern of it.
  const LocalPosition p0 = frame.to_local(first.pose.geodetic), p2 = frame.to_local(later.pose.geodetic);
  EXPECT_LT(p2.x_m - p0.x_m, -8.0);
  EXPECT_NEAR(p0.x_m, 9500.0 + 30.0, 0.5);  // astern of a boat heading west is east of it
  EXPECT_NEAR(first.pose.forward().x, -std::cos(20.0 * std::numbers::pi / 180.0), 0.01);
  // The boat covers about the same pixels (it heaves and pitches a little in the waves).
  const auto count = static_cast<double>(a.size());
  EXPECT_NEAR(static_cast<double>(b.size()), count, 0.2 * count);
}

TEST_F(WaterGLTest, NoBoatsBuildNoDynamics) {
  const Scene s = scene(9500.0, -5200.0, 60.0, -90.0, 16, 20.0);
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  EXPECT_EQ(world.fleet(), nullptr);
  EXPECT_FALSE(sidecar_of(renderer, renderer.render(s.sensors.front())).contains("boats"));
}

// The reference renderer draws the sea and the boats too (the water and boat passes are the
// frame's, whatever draws the land): a view along the coast and a view of the patrol boat,
// through the clipmap and through the package's full-resolution mesh. Where both see the sea,
// the ranges agree: the same water levels and waves, the level decision differing only by the
// land under the viewer (the clipmap's coarsest level, or none under the mesh); both see the
// boat on the same pixels.
TEST_F(WaterGLTest, TheReferenceRendererDrawsTheSeaAndTheBoats) {
  Scene s = scene(9000.0, -1500.0, 300.0, -6.0, 160, 60.0);
  s.sensors.front().height_px = 90;
  s.sensors.front().attitude = {200.0, -6.0, 0.0};
  SensorConfig boat_view = s.sensors.front();
  boat_view.name = "boat";
  boat_view.width_px = boat_view.height_px = 64;
  boat_view.fov_x_deg = 30.0;
  boat_view.position = LocalPosition{9500.0, -5260.0, 20.0};  // 60 m abeam, to port
  boat_view.attitude = {0.0, -18.0, 0.0};
  s.sensors.push_back(boat_view);
  s.boats = {patrol_boat()};
  const auto render_with = [&](TerrainRenderer terrain) {
    Scene t = s;
    t.render.terrain = terrain;
    const Plan plan = plan_of(t);
    EXPECT_TRUE(plan.has_subsystem("pass.water"));
    EXPECT_TRUE(plan.has_subsystem("pass.boats"));
    world::World world(t, plan);
    FrameRenderer renderer(world);
    renderer.keep_surface(true);
    return renderer.render_all(0);
  };
  const std::vector<SensorFrame> clipmap = render_with(TerrainRenderer::kClipmap);
  const std::vector<SensorFrame> reference = render_with(TerrainRenderer::kReference);
  const auto code = [](const SensorFrame& f, std::size_t p) { return std::lround(f.images.surface[4 * p + 3]); };
  const long sea = static_cast<long>(lcc::Material::kSeaWater);
  for (std::size_t v = 0; v < 2; ++v) {
    const SensorFrame& a = clipmap[v];
    const SensorFrame& b = reference[v];
    // The patrol boat is under way: its bow spray is drawn last.
    EXPECT_THAT(b.passes, ::testing::ElementsAre(PassKind::kSky, PassKind::kLand, PassKind::kWater,
                                                 PassKind::kBoats, PassKind::kPuffs));
    std::vector<double> errors;
    std::size_t boat_a = 0, boat_b = 0, boat_both = 0;
    for (std::size_t p = 0; p < a.images.pixel_count(); ++p) {
      const auto is_boat = [&](const SensorFrame& f) {
        return code(f, p) >= lcc::kFirstExtraMaterial && code(f, p) != lcc::kNoMaterial;
      };
      const bool boat_pa = is_boat(a), boat_pb = is_boat(b);
      boat_a += boat_pa, boat_b += boat_pb, boat_both += boat_pa && boat_pb;
      if (code(a, p) == sea && code(b, p) == sea) errors.push_back(std::abs(a.images.range_m[p] - b.images.range_m[p]));
    }
    ASSERT_GT(errors.size(), a.images.pixel_count() / 10) << v;
    std::sort(errors.begin(), errors.end());
    const double median = errors[errors.size() / 2], p99 = errors[errors.size() * 99 / 100];
    std::printf("view %zu: %zu sea pixels in both, range difference median %.3f mm, p99 %.3f mm, "
                "max %.3f m; boat pixels %zu (clipmap) %zu (reference) %zu (both)\n",
                v, errors.size(), median * 1e3, p99 * 1e3, errors.back(), boat_a, boat_b, boat_both);
    EXPECT_LT(median, 1e-3);
    EXPECT_LT(p99, 0.05);
    if (v == 1) {
      EXPECT_GT(boat_both, 100u);
      EXPECT_GE(boat_both, boat_a * 95 / 100);
    }
  }
}

// Wakes drawn: the patrol boat 8 s under way west at 6 m/s from under a nadir camera leaves its
// wake there; the drawn sea is the physics query's total surface (the waves at the undisplaced
// grid point p plus the particles' sum at p), ray for ray, as without wakes; the wake moves the
// ranges by centimetres against the same frame without it; the sidecar counts the particles.
TEST_F(WaterGLTest, TheDrawnSeaWithWakesIsThePhysicsQuerySurface) {
  Scene s = scene(9490.0, -5200.0, 60.0, -90.0, 64, 20.0);
  s.frames = {1.0, 9};
  s.boats = {patrol_boat()};
  s.wakes.enabled = true;
  const auto render = [&](const Scene& scene, std::vector<float>& ranges) {
    const Plan plan = plan_of(scene);
    world::World world(scene, plan);
    FrameRenderer renderer(world);
    const SensorFrame f = renderer.render(scene.sensors.front(), 8);
    ranges = f.images.range_m;
    if (!scene.wakes.enabled) return;
    EXPECT_TRUE(plan.wakes.in) << plan.wakes.reason;
    const wake::WaveParticles* wakes = world.fleet()->wakes();
    ASSERT_NE(wakes, nullptr);
    const WaterPass& water = *renderer.water();
    EXPECT_GT(water.last_timings().wake_vertices, 1000u);
    const std::vector<double> errors = drawn_against_queried(scene, f, water, wakes);
    std::printf("drawn vs queried sea with wakes over %zu rays: median %.2f mm, worst %.2f mm\n",
                errors.size(), errors[errors.size() / 2] * 1e3, errors.back() * 1e3);
    EXPECT_LT(errors[errors.size() / 2], 0.003);
    EXPECT_LT(errors.back(), 0.025);
    const nlohmann::json sidecar = sidecar_of(renderer, f);
    EXPECT_GT(sidecar["boats"][0]["wake_particles"].get<long>(), 100);
    EXPECT_GT(sidecar["boats"][0]["swept_volume_m3"].get<double>(), 1.0);
    EXPECT_EQ(sidecar["wakes"]["particles"].get<std::size_t>(), wakes->particles().size());
  };
  std::vector<float> with_wakes, without;
  render(s, with_wakes);
  s.wakes.enabled = false;
  render(s, without);
  double largest = 0.0;
  for (std::size_t i = 0; i < with_wakes.size(); ++i) {
    largest = std::max(largest, static_cast<double>(std::abs(with_wakes[i] - without[i])));
  }
  std::printf("the wake moves the ranges by up to %.1f mm\n", largest * 1e3);
  EXPECT_GT(largest, 0.01);
}


// The sea a sensor at altitude measures: nadir frames at 60 m, 300 m, 1 km and 3 km over open
// water, 64 x 64 over 20 degrees (pixels 0.33 to 16.5 m; the sea's peak wavelength, 46 m,
// resolved at every height). At every second pixel the drawn surface's height above still
// water (from the frame's range) and the physics query's at the same ray's hit (traced on the
// CPU), and the significant height 4 sigma of each: a one-ray-a-pixel sensor over the simulated
// sea would measure the query's. The drawn sea keeps the relief its vertices can carry.
TEST_F(WaterGLTest, TheDrawnSeaKeepsItsSignificantHeightAtAltitude) {
  for (const double height : {60.0, 300.0, 1000.0, 3000.0}) {
    const Scene s = scene(9500.0, -5200.0, height, -90.0, 64, 20.0);
    const Plan plan = plan_of(s);
    world::World world(s, plan);
    FrameRenderer renderer(world);
    const SensorFrame f = renderer.render(s.sensors.front());
    const WaterPass& water = *renderer.water();
    const geo::SceneFrame frame(s.anchor);
    const geo::PinholeIntrinsics intrinsics = geo::intrinsics_of(s.sensors.front());
    std::vector<double> drawn, queried;
    for (int y = 0; y < 64; y += 2) {
      for (int x = 0; x < 64; x += 2) {
        const float range = f.images.range_m[static_cast<std::size_t>(y) * 64 + x];
        ASSERT_FALSE(std::isnan(range));
        const glm::dvec3 ray = geo::pixel_ray(intrinsics, f.pose, glm::dvec2(x + 0.5, y + 0.5));
        const double traced = traced_range(water.ocean(), frame, water.store(), f.pose.position_enu, ray,
                                           clipmap::kDeepWater_m);
        for (const auto& [r, out] : {std::pair{double{range}, &drawn}, std::pair{traced, &queried}}) {
          const glm::dvec3 at = f.pose.position_enu + r * ray;
          const LocalPosition map = frame.to_local(frame.enu_to_geodetic(at));
          out->push_back(at.z - frame.local_to_enu({map.x_m, map.y_m, water.store().sea_level_m(map.x_m, map.y_m)}).z);
        }
      }
    }
    const auto hs = [](const std::vector<double>& h) {
      double mean = 0.0, square = 0.0;
      for (const double v : h) mean += v / static_cast<double>(h.size());
      for (const double v : h) square += (v - mean) * (v - mean) / static_cast<double>(h.size());
      return 4.0 * std::sqrt(square);
    };
    double square = 0.0;
    for (std::size_t k = 0; k < drawn.size(); ++k) square += (drawn[k] - queried[k]) * (drawn[k] - queried[k]);
    const double rms = std::sqrt(square / static_cast<double>(drawn.size()));
    const double ratio = hs(drawn) / hs(queried);
    std::printf("nadir %.0f m: drawn Hs %.3f m, queried %.3f m (ratio %.3f), spectrum %.3f m; heights %.3f m RMS apart\n",
                height, hs(drawn), hs(queried), ratio, water.ocean().band_significant_height(0), rms);
    RecordProperty("hs_ratio_" + std::to_string(static_cast<int>(height)) + "m", std::to_string(ratio));
    // Measured on llvmpipe: 0.998, 0.998, 0.997, 0.979, heights 2 / 17 / 17 / 49 mm RMS apart.
    // At 1 km and 3 km the footprint reaches levels whose cells are coarser than a 32nd of the
    // peak wavelength (at 3 km 750 m from the centre, where n = 255 levels have cells of d / 127
    // = 6 m), and each pixel's range steps to the waves' surface there (water.frag); the
    // vertices' linear interpolation alone kept 0.987 and 0.942 (37 and 87 mm RMS). Before the
    // water levels kept a sixteenth of it and read the fields at half their spacing: 0.998,
    // 0.997, 0.933, 0.515.
    EXPECT_GT(ratio, height < 2000.0 ? 0.99 : 0.97) << height << " m";
    EXPECT_LT(ratio, 1.02) << height << " m";
    EXPECT_LT(rms, height < 2000.0 ? 0.03 : 0.07) << height << " m";
  }
}

}  // namespace
}  // namespace littoral::render
