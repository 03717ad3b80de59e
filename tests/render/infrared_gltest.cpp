// The LWIR and MWIR images of the real Lanjaron DTM with its CORINE land cover: over level
// ground (slopes under 10 degrees: the sierra has little flat land) away
// from class boundaries, each class's mean LWIR radiance (its region's temperature variation
// averaging out) is within 2 % of the class table's
// Planck radiance (eps B(T) plus the reflected sky, computed here from the table); switching
// bands in the running renderer gives what a renderer built for that band gives, without
// reloading the terrain. Writes the visual and LWIR images for the docs (test-output).

#include "scene/scene_reader.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "gl/context.hpp"
#include "output/frame_writer.hpp"
#include "radiometry/planck.hpp"
#include "render/frame_renderer.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

namespace littoral::render {
namespace {

class InfraredGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    package_ = new std::string(prep::test::prepare_lanjaron_with_land_cover("infrared_package"));
  }
  static void TearDownTestSuite() { delete package_; }

  void SetUp() override { context_ = gl::create_headless_context(); }

  Scene scene() const {
    Scene s = read_scene(test::data_dir() / "demo/lanjaron.toml");
    s.terrain = TerrainConfig{};
    s.terrain.package = *package_;
    s.infrared.extinction_lwir_per_km = 0.0;
    s.infrared.extinction_mwir_per_km = 0.0;
    SensorConfig nadir = s.sensors[1];  // 4.5 km over the anchor, looking down
    nadir.width_px = 240;  // enough flat, unblended pixels of three classes
    nadir.height_px = 180;
    s.sensors = {nadir};
    s.output.images = {ImageKind::kRange, ImageKind::kVisual, ImageKind::kLwir};
    return s;
  }

  static std::string* package_;
  std::unique_ptr<gl::Context> context_;
};

std::string* InfraredGLTest::package_ = nullptr;

TEST_F(InfraredGLTest, FlatGroundRadiatesItsClassPlanckRadiance) {
  const Scene s = scene();
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  renderer.keep_surface(true);
  const SensorFrame f = renderer.render(s.sensors.front());
  ASSERT_EQ(f.images.lwir.size(), f.images.pixel_count());
  const lcc::MaterialTable table = lcc::MaterialTable::builtin();
  const double sky = s.infrared.sky_emissivity_lwir * radiometry::band_radiance(8e-6, 12e-6, 288.15);
  std::map<int, std::pair<double, int>> by_class;  // sum, count over flat pixels
  for (std::size_t p = 0; p < f.images.pixel_count(); ++p) {
    if (std::isnan(f.images.range_m[p]) || f.images.surface[4 * p + 2] < 0.985f) continue;  // < 10 deg
    if (f.images.blend[4 * p + 1] > 0.01f) continue;  // on a class boundary: two classes splatted
    const int code = static_cast<int>(std::lround(f.images.surface[4 * p + 3]));
    by_class[code].first += f.images.lwir[p];
    ++by_class[code].second;
  }
  int checked = 0;
  for (const auto& [code, sum_count] : by_class) {
    if (sum_count.second < 10 || code == 255) continue;
    const lcc::MaterialProperties& m = table[static_cast<lcc::Material>(code)];
    const double e = m.emissivity_lwir;
    const double expected = e * radiometry::band_radiance(8e-6, 12e-6, m.temperature(s.sun.elevation_deg)) +
                            (1.0 - e) * sky;
    const double mean = sum_count.first / sum_count.second;
    EXPECT_NEAR(mean / expected, 1.0, 0.02) << lcc::material_info(m.material).name;
    std::printf("LWIR %-18s %5d flat pixels: %.3f W/m^2/sr, table %.3f (%+.3f %%)\n",
                std::string(lcc::material_info(m.material).name).c_str(), sum_count.second, mean,
                expected, 100.0 * (mean / expected - 1.0));
    ++checked;
  }
  EXPECT_GE(checked, 3);  // several CORINE classes on flat ground in view
  const std::filesystem::path out = test::output_dir("infrared_images");
  output::write_visual_png(out / "lanjaron_nadir_visual.png", f.images);
  output::write_radiance_png(out / "lanjaron_nadir_lwir.png", f.images, f.images.lwir, radiometry::lwir_band());
}

TEST_F(InfraredGLTest, SwitchingBandsNeedsNoNewRenderer) {
  Scene s = scene();
  const geo::SceneFrame frame(s.anchor);
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer running(world);
  const std::vector<float> lwir = running.render(s.sensors.front()).images.lwir;
  const double to_mwir = running.set_infrared(true, false);
  const SensorFrame mwir = running.render(s.sensors.front());
  EXPECT_TRUE(mwir.images.lwir.empty());
  running.set_infrared(false, true);
  const std::vector<float> back = running.render(s.sensors.front()).images.lwir;
  ASSERT_EQ(back.size(), lwir.size());
  EXPECT_EQ(0, std::memcmp(back.data(), lwir.data(), lwir.size() * sizeof(float)));
  s.output.images = {ImageKind::kRange, ImageKind::kVisual, ImageKind::kMwir};
  const Plan fresh_plan = plan_of(s);
  world::World fresh_world(s, fresh_plan);
  FrameRenderer fresh(fresh_world);
  const std::vector<float> expected = fresh.render(s.sensors.front()).images.mwir;
  ASSERT_EQ(mwir.images.mwir.size(), expected.size());
  EXPECT_EQ(0, std::memcmp(mwir.images.mwir.data(), expected.data(), expected.size() * sizeof(float)));
  std::printf("band switch in the running renderer: %.3f ms\n", to_mwir);
}

}  // namespace
}  // namespace littoral::render
