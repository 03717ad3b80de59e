// Foam for every sensor, on the Kilauea coast: the wakes' foam (wake/foam_patches.hpp) is in the
// G-buffer as the sea_foam class blended by its coverage, where the fleet laid it (the drawn
// coverage against the fleet's query at the pixels' undisplaced points); the visual image is
// brighter there, the LWIR radiates foam's emissivity and the ladar gets a diffuse return off
// nadir where the foam-free sea returns almost nothing.

#include "data-prep/prep_fixtures.hpp"
#include "gl/context.hpp"
#include "lcc/material_class.hpp"
#include "render/frame_renderer.hpp"
#include "support/patrol_boat.hpp"
#include "terrain/geoid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace littoral::render {
namespace {

const GeodeticPosition kAnchor = prep::test::kilauea_anchor();
constexpr int kFrame = 8;  // at 1 Hz: the boat has laid 8 s of trail

class FoamGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { package_ = new std::string(prep::test::prepare_kilauea_coast("foam_package")); }
  static void TearDownTestSuite() { delete package_; }
  void SetUp() override { context_ = gl::create_headless_context(); }

  // The patrol boat heading west from (9500, -5200) at 6 m/s; whitecaps and shore foam off, so
  // the foam in the G-buffer is the wake's. A sensor at `position` with `attitude`.
  static Scene scene(const LocalPosition& position, const Attitude& attitude, bool wake_foam) {
    Scene s;
    s.name = "foam";
    s.seed = 11;
    s.anchor = kAnchor;
    s.terrain.package = *package_;
    s.output.images = {ImageKind::kRange, ImageKind::kVisual, ImageKind::kLwir};
    s.ocean = OceanSceneConfig{};
    s.ocean->wind_speed_mps = 6.0;
    s.ocean->finest_cell_m = 0.25;
    s.ocean->foam = false;
    s.sun.elevation_deg = -10.0;  // night: no passive background for the ladar
    s.frames = {1.0, kFrame + 1};
    s.boats = {test::patrol_boat()};
    s.wakes.foam.enabled = wake_foam;
    SensorConfig sensor;
    sensor.name = "sea";
    sensor.width_px = sensor.height_px = 48;
    sensor.fov_x_deg = 20.0;
    sensor.position = position;
    sensor.attitude = attitude;
    s.sensors = {sensor};
    return s;
  }

  static std::string* package_;
  std::unique_ptr<gl::Context> context_;
};
std::string* FoamGLTest::package_ = nullptr;

struct Rendered {
  SensorFrame frame;
  std::vector<double> queried;  // the fleet's foam coverage at each pixel's undisplaced point
  nlohmann::json sidecar;
};

Rendered render(const Scene& s) {
  const Plan plan = plan_of(s);
  world::World world(s, plan);
  FrameRenderer renderer(world);
  renderer.keep_surface(true);
  Rendered out{renderer.render(s.sensors.front(), kFrame), {}, {}};
  out.sidecar = world::frame_sidecar(renderer.world(), renderer.frame_record(out.frame));
  const wake::FoamPatches* foam = world.fleet()->foam();
  const geo::SceneFrame frame(s.anchor);
  const geo::PinholeIntrinsics intrinsics = geo::intrinsics_of(s.sensors.front());
  const SensorFrame& f = out.frame;
  for (int y = 0; y < f.images.height; ++y) {
    for (int x = 0; x < f.images.width; ++x) {
      const float range = f.images.range_m[static_cast<std::size_t>(y) * f.images.width + x];
      const glm::dvec3 at = f.pose.position_enu + static_cast<double>(range) *
                                                      geo::pixel_ray(intrinsics, f.pose, glm::dvec2(x + 0.5, y + 0.5));
      const LocalPosition map = frame.to_local(frame.enu_to_geodetic(at));
      const auto [px, py] = world.ocean()->sample({map.x_m, map.y_m, clipmap::kDeepWater_m}).undisplaced;
      out.queried.push_back(foam && !std::isnan(range) ? foam->coverage(px, py) : 0.0);
    }
  }
  return out;
}

double foam_weight(const SensorFrame& f, std::size_t p) {
  return std::lround(f.images.blend[4 * p]) == static_cast<long>(lcc::Material::kSeaFoam) ? f.images.blend[4 * p + 1] : 0.0;
}

TEST_F(FoamGLTest, TheWakesFoamIsInTheGBufferWhereTheFleetLaidIt) {
  // Nadir from 60 m over the trail 30-50 m behind the boat.
  const Rendered on = render(scene(LocalPosition{9490.0, -5200.0, 60.0}, {170.0, -90.0, 0.0}, true));
  const Rendered off = render(scene(LocalPosition{9490.0, -5200.0, 60.0}, {170.0, -90.0, 0.0}, false));
  const SensorFrame& f = on.frame;
  std::vector<double> errors;
  int foamy = 0;
  double brighter = 0.0, warmer = 0.0;
  for (std::size_t p = 0; p < f.images.pixel_count(); ++p) {
    ASSERT_EQ(std::lround(f.images.surface[4 * p + 3]), static_cast<long>(lcc::Material::kSeaWater));
    const double w = foam_weight(f, p);
    EXPECT_EQ(foam_weight(off.frame, p), 0.0);
    errors.push_back(std::abs(w - on.queried[p]));
    if (w < 0.5) continue;
    ++foamy;
    brighter += f.images.visual_rgb[3 * p + 1] - off.frame.images.visual_rgb[3 * p + 1];
    warmer += f.images.lwir[p] - off.frame.images.lwir[p];
  }
  std::sort(errors.begin(), errors.end());
  std::printf("wake foam: %d of %zu pixels over 0.5; drawn vs queried coverage median %.4f, worst %.4f; "
              "mean visual +%.4f, LWIR %+.4f W/m^2/sr\n", foamy, f.images.pixel_count(),
              errors[errors.size() / 2], errors.back(), brighter / std::max(foamy, 1), warmer / std::max(foamy, 1));
  EXPECT_GT(foamy, 100);
  EXPECT_LT(errors[errors.size() / 2], 0.01);
  EXPECT_LT(errors.back(), 0.15);
  EXPECT_GT(brighter / foamy, 0.02);    // the foam's albedo over the dark sea at night's sky light
  EXPECT_GE(warmer / foamy, 0.0);       // near nadir foam emits as the sea does, or a little more
  EXPECT_GT(on.sidecar["boats"][0]["foam_area_m2"].get<double>(), 100.0);
  EXPECT_GT(on.sidecar["boats"][0]["foam_patches"].get<long>(), 50);
  EXPECT_GT(on.sidecar["wakes"]["foam"]["laid_trail"].get<long>(), 30);
  EXPECT_TRUE(off.sidecar["wakes"]["foam"].is_null());
  EXPECT_FALSE(off.sidecar["boats"][0].contains("foam_area_m2"));
}

// A ladar 45 deg off nadir: the foam-free sea mirrors the pulse away, the foam returns it
// diffusely (rho_d cos(theta) / pi with the sea_foam row's reflectance at 1.064 um).
TEST_F(FoamGLTest, TheLadarSeesTheFoamOffNadirWhereTheSeaReturnsAlmostNothing) {
  // 45 m above the sea (the geoid), 45 m south of the track, looking north at it.
  const geo::SceneFrame frame(kAnchor);
  const GeodeticPosition target = frame.to_geodetic(LocalPosition{9490.0, -5200.0, 0.0});
  const double sea_level = terrain::Egm96Geoid::load().undulation_m(target.lat_deg, target.lon_deg);
  const auto ladar_scene = [&](bool foam) {
    Scene s = scene(LocalPosition{9490.0, -5245.0, sea_level + 45.0}, {0.0, -45.0, 0.0}, foam);
    LadarConfig ladar;
    ladar.noise_sigma_w_m2 = 0.0;
    ladar.range_sigma_m = 0.0;
    ladar.threshold_w_m2 = 0.0;
    s.sensors.front().ladar = ladar;
    return s;
  };
  const Rendered on = render(ladar_scene(true));
  const Rendered off = render(ladar_scene(false));
  std::vector<double> foam_ratio, sea;
  for (std::size_t p = 0; p < on.frame.images.pixel_count(); ++p) {
    const double w = foam_weight(on.frame, p);
    const double with = on.frame.images.ladar.intensity[p], without = off.frame.images.ladar.intensity[p];
    if (w > 0.5) foam_ratio.push_back(with / std::max(without, 1e-30));
    if (w == 0.0) sea.push_back(with);
  }
  ASSERT_GT(foam_ratio.size(), 50u);
  ASSERT_GT(sea.size(), 50u);
  std::sort(foam_ratio.begin(), foam_ratio.end());
  std::sort(sea.begin(), sea.end());
  std::vector<double> foamy;
  for (std::size_t p = 0; p < on.frame.images.pixel_count(); ++p) {
    if (foam_weight(on.frame, p) > 0.5) foamy.push_back(on.frame.images.ladar.intensity[p]);
  }
  std::sort(foamy.begin(), foamy.end());
  std::printf("ladar at 45 deg: median intensity on foam %.3g W/m^2, on the foam-free sea %.3g; "
              "foam on / off at the same pixels: median x%.3g\n",
              foamy[foamy.size() / 2], sea[sea.size() / 2], foam_ratio[foam_ratio.size() / 2]);
  EXPECT_GT(foam_ratio[foam_ratio.size() / 10], 100.0);
  EXPECT_GT(foamy[foamy.size() / 2], 100.0 * sea[sea.size() / 2]);
}

}  // namespace
}  // namespace littoral::render
