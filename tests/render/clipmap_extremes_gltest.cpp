// The clipmap renderer at its limits: ranges over a flat DEM out to 20 km against ray-ellipsoid
// intersections (curvature), a teleport, 100 km altitude, a sensor below the surface or outside
// the package, a package of a few cells, and no-data holes. Packages are prepared from small
// synthetic GeoTIFFs with real CRSs.

#include "scene/scene_reader.hpp"
#include "gl/context.hpp"
#include "render/clipmap_renderer.hpp"
#include "render/frame_renderer.hpp"
#include "support/image_checks.hpp"
#include "support/ray_surface.hpp"
#include "support/test_paths.hpp"
#include "render/support/flat_package.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace littoral::render {
namespace {

constexpr GeodeticPosition kAnchor{36.958, -3.459, 0.0};

package::TerrainPackage flat_package(const std::string& name, int width, int height,
                                     std::vector<double> values, double lon0 = -3.6,
                                     double lat0 = 37.2) {
  return test::flat_package(name, kAnchor, width, height, std::move(values), lon0, lat0);
}

SensorConfig camera(const GeodeticPosition& position, double pitch_deg, int size_px,
                    double fov_deg) {
  SensorConfig sensor;
  sensor.name = "camera";
  sensor.width_px = size_px;
  sensor.height_px = size_px;
  sensor.fov_x_deg = fov_deg;
  sensor.position = position;
  sensor.attitude = {0.0, pitch_deg, 0.0};
  return sensor;
}

class ClipmapExtremesGLTest : public ::testing::Test {
 protected:
  void SetUp() override { context_ = gl::create_headless_context(); }

  output::FrameImages render(ClipmapRenderer& clipmap, const SensorConfig& sensor) {
    pose_ = geo::make_sensor_pose(frame_, sensor);
    return clipmap.render({geo::intrinsics_of(sensor), pose_, sensor.near_m, sensor.max_range_m},
                          Lighting{});
  }

  static std::size_t valid(const output::FrameImages& images) {
    std::size_t count = 0;
    for (float r : images.range_m) count += !std::isnan(r);
    return count;
  }

  std::unique_ptr<gl::Context> context_;
  geo::SceneFrame frame_{kAnchor};
  geo::SensorPose pose_;
};

// The curvature check: the ground 15-21 km away, 24-35 m below the tangent plane, where
// the rendered range must be within 0.1 m of the ellipsoid-correct one. The coarse levels'
// triangles are chords of the curved surface (sagitta c^2 / 8R: 2 mm for 320 m cells); at this
// grazing angle (~3 deg) a height error dh moves the range by dh / sin 3 deg = 19 dh, so the
// 7 cm worst range error measured on llvmpipe is a surface within 4 mm of the ellipsoid's.
TEST_F(ClipmapExtremesGLTest, RangesAtTwentyKilometresFollowTheEllipsoid) {
  constexpr double kGround_m = 100.0;
  const package::TerrainPackage package =
      flat_package("clipmap_flat", 300, 400, std::vector<double>(300 * 400, kGround_m));
  ClipmapRenderer clipmap(package, frame_, 255, 6, false);
  const SensorConfig sensor = camera({36.958, -3.459, 1000.0}, -2.6, 41, 6.0);
  const output::FrameImages images = render(clipmap, sensor);
  const geo::PinholeIntrinsics intrinsics = geo::intrinsics_of(sensor);
  int checked = 0;
  double worst = 0.0;
  for (int y = 0; y < 41; y += 4) {
    for (int x = 0; x < 41; x += 4) {
      const float actual = images.range_m[static_cast<std::size_t>(y) * 41 + x];
      const glm::dvec3 ray = geo::pixel_ray(intrinsics, pose_, glm::dvec2(x, y) + 0.5);
      const double expected = test::ray_surface_distance(frame_, pose_, ray, kGround_m, 40000.0);
      if (!(expected >= 15000.0 && expected <= 21000.0)) continue;
      ASSERT_FALSE(std::isnan(actual)) << x << "," << y;
      EXPECT_NEAR(actual, expected, 0.1) << "pixel " << x << ", " << y << " at " << expected;
      worst = std::max(worst, std::abs(actual - expected));
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
  RecordProperty("worst_range_error_m", std::to_string(worst));
  std::printf("curvature: %d pixels at 15-21 km, worst range error %.4f m\n", checked, worst);
}

TEST_F(ClipmapExtremesGLTest, TeleportHighOrbitBelowGroundAndOutsideStayFinite) {
  const package::TerrainPackage package =
      flat_package("clipmap_extremes", 300, 400, std::vector<double>(300 * 400, 500.0));
  ClipmapRenderer moving(package, frame_, 63, 8, false);
  const SensorConfig near = camera({36.95, -3.46, 900.0}, -30.0, 32, 40.0);
  EXPECT_GT(valid(render(moving, near)), 900u);
  // A teleport of ~80 km (every level replaced) draws what a fresh renderer draws.
  const SensorConfig far = camera({37.6, -3.1, 3000.0}, -20.0, 32, 40.0);
  const output::FrameImages jumped = render(moving, far);
  ClipmapRenderer fresh(package, frame_, 63, 8, false);
  const output::FrameImages filled = render(fresh, far);
  EXPECT_EQ(0, std::memcmp(jumped.range_m.data(), filled.range_m.data(),
                           filled.range_m.size() * sizeof(float)));
  // 100 km up, looking down: the whole package is a few pixels across; coarse levels only.
  // (33 pixels: the centre pixel looks straight down.)
  const output::FrameImages orbit = render(moving, camera({36.958, -3.459, 100000.0}, -90.0, 33, 20.0));
  EXPECT_GT(moving.last_timings().first_level, 3);
  EXPECT_GT(valid(orbit), 10u);
  EXPECT_NEAR(orbit.range_m[16 * 33 + 16], 99500.0, 0.05);  // the ground at 500 m
  for (float r : orbit.range_m) {
    if (!std::isnan(r)) {
      EXPECT_TRUE(r > 99499.0f && r < 101100.0f) << r;  // out to 10 deg off nadir
    }
  }
  // Below the surface, and 80 km outside the package looking away: no range, no error.
  const output::FrameImages under = render(moving, camera({36.95, -3.46, 200.0}, 10.0, 32, 40.0));
  for (float r : under.range_m) EXPECT_TRUE(std::isnan(r) || r > 0.0f);
  const output::FrameImages outside = render(moving, camera({36.2, -3.46, 1000.0}, 0.0, 32, 40.0));
  for (float r : outside.range_m) EXPECT_TRUE(std::isnan(r) || r > 0.0f);
}

TEST_F(ClipmapExtremesGLTest, PackageOfAFewCellsRenders) {
  // 3 x 3 cells of 0.001 deg around the anchor: a package of one level.
  const package::TerrainPackage tiny =
      flat_package("clipmap_tiny", 3, 3, std::vector<double>(9, 250.0), -3.4605, 36.9595);
  ClipmapRenderer clipmap(tiny, frame_, 63, 3, false);
  const output::FrameImages images = render(clipmap, camera({36.958, -3.459, 1250.0}, -90.0, 33, 10.0));
  EXPECT_GT(valid(images), 100u);
  EXPECT_NEAR(images.range_m[16 * 33 + 16], 1000.0, 0.01);
  for (float r : images.range_m) {
    if (!std::isnan(r)) {
      EXPECT_TRUE(r > 999.99f && r < 1008.0f) << r;  // out to 7 deg off nadir in the corners
    }
  }
}

// A vertical cliff: a 500 m wall between two 40 m cells, seen nearly level from its foot. The
// wall's face is drawn (the triangles spanning the step), no background shows through it, and
// the plateau above is seen where the ray clears the wall's edge.
TEST_F(ClipmapExtremesGLTest, VerticalCliffShowsNoBackgroundThroughIt) {
  std::vector<double> values(300 * 400, 100.0);
  for (int j = 0; j < 400; ++j) {
    for (int i = 150; i < 300; ++i) values[static_cast<std::size_t>(j) * 300 + i] = 600.0;
  }
  const package::TerrainPackage package = flat_package("clipmap_cliff", 300, 400, values);
  // The wall stands at lon -3.45; the camera 2 km west of it, 150 m up, looking east.
  SensorConfig sensor = camera({37.0, -3.4725, 250.0}, 5.0, 48, 40.0);
  sensor.attitude.heading_deg = 90.0;
  for (const int n : {63, 255}) {
    ClipmapRenderer clipmap(package, frame_, n, 6, false);
    const output::FrameImages images = render(clipmap, sensor);
    EXPECT_EQ(test::see_through_pixels(images), 0u) << "n " << n;
    // The image's centre looks at the face, about 2 km away (the wall spans +-14 deg vertically
    // there, beyond the 40 x 40 degree view's half height).
    const float centre = images.range_m[24 * 48 + 24];
    EXPECT_NEAR(centre, 2000.0, 60.0) << "n " << n;
  }
}

// The clipmap's GPU memory is fixed by n and the level count, not by the package's size.
TEST_F(ClipmapExtremesGLTest, GpuMemoryIsBoundedByTheLevelsNotThePackage) {
  const package::TerrainPackage tiny =
      flat_package("clipmap_memory_tiny", 3, 3, std::vector<double>(9, 250.0), -3.4605, 36.9595);
  const package::TerrainPackage large =
      flat_package("clipmap_memory_large", 300, 400, std::vector<double>(300 * 400, 250.0));
  const SensorConfig sensor = camera({36.958, -3.459, 1250.0}, -90.0, 33, 10.0);
  ClipmapRenderer a(tiny, frame_, 127, 5, false), b(large, frame_, 127, 5, false);
  render(a, sensor);
  render(b, sensor);
  // Per vertex an RGBA32F texel and four RG16_SNORM normal-map texels.
  EXPECT_EQ(a.gpu_memory().texture_bytes, 127u * 127u * 5u * (16u + 4u * 4u));
  EXPECT_EQ(a.gpu_memory().texture_bytes, b.gpu_memory().texture_bytes);
  // Index buffers: one per region shape drawn, a handful of shapes whatever the package.
  EXPECT_GT(b.gpu_memory().index_bytes, 0u);
  EXPECT_LT(b.gpu_memory().index_bytes, 127u * 127u * 6u * 4u * 2u);
}

TEST_F(ClipmapExtremesGLTest, NoDataHoleStaysAHoleAndNothingElseIsMissing) {
  // A 60 x 60 cell hole (about 5 x 7 km) of no data in the middle of a flat DEM.
  std::vector<double> values(300 * 400, 300.0);
  for (int j = 170; j < 230; ++j) {
    for (int i = 120; i < 180; ++i) values[static_cast<std::size_t>(j) * 300 + i] = -9999.0;
  }
  const package::TerrainPackage package = flat_package("clipmap_hole", 300, 400, values);
  ClipmapRenderer clipmap(package, frame_, 127, 6, false);
  // Straight down over the hole's centre (lon -3.45, lat 37.0) and beside it.
  const output::FrameImages over = render(clipmap, camera({37.0, -3.45, 3300.0}, -90.0, 32, 20.0));
  const float centre = over.range_m[16 * 32 + 16];
  EXPECT_TRUE(std::isnan(centre)) << "the hole is drawn over: " << centre;
  const output::FrameImages beside = render(clipmap, camera({37.1, -3.45, 3300.0}, -90.0, 32, 20.0));
  EXPECT_EQ(valid(beside), 32u * 32u);
}

}  // namespace
}  // namespace littoral::render
