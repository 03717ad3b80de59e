// The reference renderer against geometry computed without it: GDAL's own DEM samples plus the
// EGM96 geoid for nadir ranges, and ray-ellipsoid intersections (GeographicLib) for a flat DEM
// seen at grazing incidence 17 km away, where earth curvature matters.

#include "scene/scene_reader.hpp"
#include "gl/context.hpp"
#include "render/frame_renderer.hpp"
#include "support/ray_surface.hpp"
#include "support/test_paths.hpp"
#include "terrain/geoid.hpp"
#include "terrain/raster_fixtures.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace littoral::render {
namespace {

struct Rendered {
  output::FrameImages images;
  geo::SensorPose pose;
};

class ReferenceRendererGLTest : public ::testing::Test {
 protected:
  void SetUp() override { context_ = gl::create_headless_context(); }

  Rendered render(const Scene& scene, std::size_t sensor_index = 0) {
    frame_ = std::make_unique<geo::SceneFrame>(scene.anchor);
    plan_ = std::make_unique<Plan>(plan_of(scene));
    world_ = std::make_unique<world::World>(scene, *plan_);
    FrameRenderer renderer(*world_);
    SensorFrame result = renderer.render(scene.sensors.at(sensor_index));
    return {std::move(result.images), result.pose};
  }

  std::unique_ptr<gl::Context> context_;
  std::unique_ptr<geo::SceneFrame> frame_;
  std::unique_ptr<Plan> plan_;
  std::unique_ptr<world::World> world_;
};

SensorConfig nadir_sensor(const GeodeticPosition& position, int size_px) {
  SensorConfig sensor;
  sensor.name = "nadir";
  sensor.width_px = size_px;
  sensor.height_px = size_px;
  sensor.fov_x_deg = 10.0;
  sensor.position = position;
  sensor.attitude = {0.0, -90.0, 0.0};
  return sensor;
}

float centre_range(const output::FrameImages& images) {
  return images.range_m[static_cast<std::size_t>(images.height / 2) * images.width +
                        images.width / 2];
}

// The "done" check: nadir range at the image centre equals the distance to the DEM.
TEST_F(ReferenceRendererGLTest, NadirCentreRangeIsTheDistanceToTheDem) {
  Scene scene = read_scene(test::data_dir() / "demo/lanjaron.toml");
  scene.render.terrain = TerrainRenderer::kReference;
  const test::SourceSampler sampler(scene.terrain.dem);
  const terrain::Egm96Geoid geoid = terrain::Egm96Geoid::load();
  scene.sensors = {nadir_sensor({36.958, -3.459, 4500.0}, 33),
                   nadir_sensor({36.99, -3.43, 3600.0}, 33),
                   nadir_sensor({36.90, -3.50, 2000.0}, 33)};
  frame_ = std::make_unique<geo::SceneFrame>(scene.anchor);
  plan_ = std::make_unique<Plan>(plan_of(scene));
  world_ = std::make_unique<world::World>(scene, *plan_);
  FrameRenderer renderer(*world_);
  for (const SensorConfig& sensor : scene.sensors) {
    const SensorFrame result = renderer.render(sensor);
    const auto& position = std::get<GeodeticPosition>(sensor.position);
    const double ground_m = sampler.bilinear(position.lat_deg, position.lon_deg) +
                            geoid.undulation_m(position.lat_deg, position.lon_deg);
    const double expected_m = position.height_m - ground_m;
    EXPECT_NEAR(centre_range(result.images), expected_m, 0.5)
        << "nadir over " << position.lat_deg << ", " << position.lon_deg;
    RecordProperty("nadir_error_m_" + sensor.name + std::to_string(position.height_m),
                   std::to_string(centre_range(result.images) - expected_m));
  }
}

TEST_F(ReferenceRendererGLTest, GrazingRangesOverCurvedEarthMatchRayIntersection) {
  const std::filesystem::path dir = test::fresh_output_dir("reference_flat_dem");
  constexpr double kGround_m = 100.0;
  const test::RasterSpec spec{240, 300, {-3.6, 0.001, 0.0, 37.2, 0.0, -0.001}, "EPSG:4326",
                              GDT_Float32, {}, 1.0, 0.0, "m"};
  test::write_geotiff(dir / "flat.tif", spec, std::vector<double>(240 * 300, kGround_m));
  Scene scene = read_scene(test::data_dir() / "demo/lanjaron.toml");
  scene.render.terrain = TerrainRenderer::kReference;
  scene.terrain = TerrainConfig{};
  scene.terrain.dem = (dir / "flat.tif").string();
  scene.terrain.resolution_m = 40.0;
  scene.terrain.window = LocalWindow{-3000.0, -1000.0, 3000.0, 24000.0};
  scene.anchor = {36.958, -3.459, 0.0};
  SensorConfig sensor = nadir_sensor({36.958, -3.459, 1000.0}, 41);
  sensor.attitude = {0.0, -3.0, 0.0};
  sensor.fov_x_deg = 8.0;
  scene.sensors = {sensor};
  const Rendered rendered = render(scene);
  const geo::PinholeIntrinsics camera = geo::intrinsics_of(sensor);
  double worst = 0.0;
  for (const glm::ivec2 pixel : {glm::ivec2(20, 20), glm::ivec2(3, 24), glm::ivec2(37, 30),
                                 glm::ivec2(10, 38), glm::ivec2(30, 22)}) {
    const glm::dvec3 ray = geo::pixel_ray(camera, rendered.pose, glm::dvec2(pixel) + 0.5);
    const double expected = test::ray_surface_distance(*frame_, rendered.pose, ray, kGround_m);
    const float actual =
        rendered.images.range_m[static_cast<std::size_t>(pixel.y) * camera.width_px + pixel.x];
    EXPECT_GT(expected, 7000.0);
    // float32 camera-relative vertices have a 2 mm step at 17 km; llvmpipe measures 2.4 mm
    // worst here, and 2 cm leaves room for other rasterisers' attribute interpolation.
    EXPECT_NEAR(actual, expected, 0.02) << "pixel " << pixel.x << ", " << pixel.y;
    worst = std::max(worst, std::abs(actual - expected));
  }
  RecordProperty("worst_range_error_m", std::to_string(worst));
  // The ground drops about 24 m below the tangent plane at 17 km, so the ray meets it about
  // 24 m / sin 3° = 460 m farther than a flat earth would have it.
  const double flat_earth_m = 900.0 / std::sin(3.0 * 3.14159265358979 / 180.0);
  EXPECT_NEAR(centre_range(rendered.images) - flat_earth_m, 460.0, 30.0);
}

TEST_F(ReferenceRendererGLTest, SkyAndBeyondMaximumRangeHaveNoRange) {
  Scene scene = read_scene(test::data_dir() / "demo/lanjaron.toml");
  scene.render.terrain = TerrainRenderer::kReference;
  scene.terrain.resolution_m = 100.0;
  SensorConfig sky = nadir_sensor({36.9, -3.46, 2000.0}, 16);
  sky.attitude = {0.0, 60.0, 0.0};
  SensorConfig short_range = nadir_sensor({36.9, -3.46, 2000.0}, 16);
  short_range.attitude = {0.0, -10.0, 0.0};
  short_range.fov_x_deg = 40.0;
  short_range.max_range_m = 4000.0;
  scene.sensors = {sky, short_range};
  frame_ = std::make_unique<geo::SceneFrame>(scene.anchor);
  plan_ = std::make_unique<Plan>(plan_of(scene));
  world_ = std::make_unique<world::World>(scene, *plan_);
  FrameRenderer renderer(*world_);

  const SensorFrame up = renderer.render(scene.sensors[0]);
  for (const float range : up.images.range_m) EXPECT_TRUE(std::isnan(range));
  ASSERT_TRUE(up.images.has_visual());
  EXPECT_GT(up.images.visual_rgb[2], up.images.visual_rgb[0]);  // blue sky

  const SensorFrame limited = renderer.render(scene.sensors[1]);
  std::size_t hits = 0;
  for (const float range : limited.images.range_m) {
    if (std::isnan(range)) continue;
    EXPECT_LE(range, 4000.0f);
    ++hits;
  }
  EXPECT_GT(hits, 0u);
  EXPECT_LT(hits, limited.images.pixel_count());
}

TEST_F(ReferenceRendererGLTest, RangeOnlySceneRendersNoVisual) {
  Scene scene = read_scene(test::data_dir() / "demo/lanjaron.toml");
  scene.render.terrain = TerrainRenderer::kReference;
  scene.terrain.resolution_m = 200.0;
  scene.output.images = {ImageKind::kRange};
  scene.sensors = {nadir_sensor({36.958, -3.459, 4500.0}, 8)};
  const Rendered rendered = render(scene);
  EXPECT_FALSE(rendered.images.has_visual());
  EXPECT_TRUE(rendered.images.has_range());
}

}  // namespace
}  // namespace littoral::render
