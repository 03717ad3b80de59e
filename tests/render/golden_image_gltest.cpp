// Golden images of the reference renderer over the real Lanjarón DTM (range and visual).

#include "scene/scene_reader.hpp"
#include "gl/context.hpp"
#include "render/frame_renderer.hpp"
#include "render/support/golden.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace littoral::render {
namespace {

// Tolerances. On llvmpipe the same build reproduces the images bit for bit; the limits leave
// room for other rasterisers (other LLVM vector widths, GPU drivers), which may move a pixel
// centre across a silhouette (a ridge against the sky or a farther slope) and change its range
// by kilometres: a small share of such pixels is allowed, not a shift of the whole image.
constexpr test::ChannelTolerance kRange{0.5 /* m */, 0.005, 0.02 /* m */};
constexpr test::ChannelTolerance kVisual{0.02 /* linear radiance */, 0.005, 0.002};

Scene golden_scene() {
  Scene scene = read_scene(test::data_dir() / "demo/lanjaron.toml");
  scene.render.terrain = TerrainRenderer::kReference;
  scene.terrain.resolution_m = 75.0;  // a coarser mesh keeps the test fast; same code path
  SensorConfig& oblique = scene.sensors.at(0);
  oblique.width_px = 96;
  oblique.height_px = 72;
  scene.sensors.resize(1);
  return scene;
}

TEST(GoldenImageGLTest, LanjaronOblique) {
  const auto context = gl::create_headless_context();
  const Scene scene = golden_scene();
  const geo::SceneFrame frame(scene.anchor);
  const Plan plan = plan_of(scene);
  world::World world(scene, plan);
  FrameRenderer renderer(world);
  const SensorFrame result = renderer.render(scene.sensors[0]);
  const test::GoldenResult comparison =
      test::compare_with_golden("lanjaron_oblique", result.images, kRange, kVisual);
  EXPECT_TRUE(comparison.passed) << comparison.report;
  RecordProperty("golden", comparison.report);
}

// The comparison itself must be able to fail: a shifted image and scattered outliers.
TEST(GoldenCompareTest, DetectsShiftsAndToleratesFewOutliers) {
  output::FrameImages golden = test::read_exr_images(test::golden_dir() / "lanjaron_oblique.exr");
  ASSERT_GT(golden.pixel_count(), 0u);
  EXPECT_TRUE(test::compare_images(golden, golden, kRange, kVisual).passed);

  output::FrameImages shifted = golden;
  for (float& range : shifted.range_m) range += 0.1f;  // under the per-pixel limit, a bulk shift
  EXPECT_FALSE(test::compare_images(shifted, golden, kRange, kVisual).passed);

  output::FrameImages outliers = golden;  // one pixel in 400: 0.25 %, within the 0.5 % allowed
  for (std::size_t i = 0; i < outliers.range_m.size(); i += 400) outliers.range_m[i] += 3000.0f;
  EXPECT_TRUE(test::compare_images(outliers, golden, kRange, kVisual).passed);
  for (std::size_t i = 0; i < outliers.range_m.size(); i += 50) outliers.range_m[i] += 3000.0f;
  EXPECT_FALSE(test::compare_images(outliers, golden, kRange, kVisual).passed);

  output::FrameImages holes = golden;  // NaN where the golden has a range counts as differing
  for (std::size_t i = 0; i < holes.range_m.size(); i += 20) holes.range_m[i] = NAN;
  EXPECT_FALSE(test::compare_images(holes, golden, kRange, kVisual).passed);

  output::FrameImages darker = golden;
  for (float& value : darker.visual_rgb) value *= 0.9f;
  EXPECT_FALSE(test::compare_images(darker, golden, kRange, kVisual).passed);
}

}  // namespace
}  // namespace littoral::render
