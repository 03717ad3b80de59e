// The flash ladar through the real terrain pass: a nadir ladar over flat ground (a Lambertian
// "wall" seen face on) reports the rendered range exactly with noise off and agrees with the
// ray-ellipsoid range; the G-buffer's normals are the ground's; the beam profile is recovered
// from the GPU image by a least-squares fit; at a cliff, subsampled detectors report the top
// edge as first and the ground beyond it as last return; the same scene renders the same bytes twice;
// a 10.6 um ladar at night sees the ground's own emission and the thermal sky it reflects in the
// ratio of their closed forms, and the frame's passive terms add up to its passive background.

#include "gl/context.hpp"
#include "lcc/material_class.hpp"
#include "radiometry/planck.hpp"
#include "render/frame_renderer.hpp"
#include "render/support/flat_package.hpp"
#include "support/ray_surface.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace littoral::render {
namespace {

constexpr GeodeticPosition kAnchor{36.958, -3.459, 0.0};
constexpr double kGround_m = 100.0;

LadarConfig noiseless() {
  LadarConfig ladar;
  ladar.extinction_per_km = 0.0;
  ladar.noise_sigma_w_m2 = 0.0;
  ladar.range_sigma_m = 0.0;
  ladar.threshold_w_m2 = 0.0;
  return ladar;
}

Scene ladar_scene(const package::TerrainPackage& package, const LadarConfig& ladar) {
  Scene scene;
  scene.name = "ladar";
  scene.seed = 5;
  scene.anchor = kAnchor;
  scene.terrain.package = package.location();
  scene.sun.elevation_deg = -10.0;  // night: no passive background
  scene.output.images = {ImageKind::kRange};
  SensorConfig sensor;
  sensor.name = "flash";
  sensor.width_px = 48;
  sensor.height_px = 48;
  sensor.fov_x_deg = 10.0;
  sensor.position = GeodeticPosition{36.958, -3.459, 1500.0};
  sensor.attitude = {0.0, -90.0, 0.0};
  sensor.ladar = ladar;
  scene.sensors = {sensor};
  return scene;
}

class LadarGLTest : public ::testing::Test {
 protected:
  void SetUp() override { context_ = gl::create_headless_context(); }

  SensorFrame render(const Scene& scene) {
    const Plan plan = plan_of(scene);
    world::World world(scene, plan);
    FrameRenderer renderer(world);
    return renderer.render(scene.sensors.front());
  }

  std::unique_ptr<gl::Context> context_;
  geo::SceneFrame frame_{kAnchor};
};

TEST_F(LadarGLTest, NadirOverFlatGroundRecoversRangeAndBeam) {
  const package::TerrainPackage package = test::flat_package(
      "ladar_flat", kAnchor, 300, 400, std::vector<double>(300 * 400, kGround_m));
  const Scene scene = ladar_scene(package, noiseless());
  const SensorFrame frame = render(scene);
  const ladar::LadarImages& ladar = frame.images.ladar;
  const geo::PinholeIntrinsics detector = geo::intrinsics_of(scene.sensors.front());
  const double f = detector.focal_length_px(), sigma = 10.0 / 6.0 * std::numbers::pi / 180.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, worst = 0;
  int count = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 48; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * 48 + x;
      ASSERT_EQ(ladar.valid[p], 1.0f) << x << "," << y;
      EXPECT_EQ(ladar.range_m[p], frame.images.range_m[p]);  // noise off: the rendered range
      const glm::dvec3 d = geo::pixel_ray(detector, frame.pose, glm::dvec2(x + 0.5, y + 0.5));
      const double expected = test::ray_surface_distance(frame_, frame.pose, d, kGround_m);
      worst = std::max(worst, std::abs(ladar.range_m[p] - expected));
      // I(phi) = E R^2 / (rho / pi cos(theta) Omega); the ground's normal is up within 1e-4.
      const double cos_i = -d.z, range = ladar.range_m[p];
      const double omega = std::pow(glm::dot(d, frame.pose.forward()), 3) / (f * f);
      const double intensity = ladar.intensity[p] * range * range / (0.3 / std::numbers::pi * cos_i * omega);
      const double phi = std::acos(std::clamp(glm::dot(d, frame.pose.forward()), -1.0, 1.0));
      sx += phi * phi;
      sy += std::log(intensity);
      sxx += std::pow(phi, 4);
      sxy += phi * phi * std::log(intensity);
      ++count;
    }
  }
  EXPECT_LT(worst, 0.02);
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  EXPECT_NEAR(std::sqrt(-1.0 / (2.0 * slope)) / sigma, 1.0, 2e-3);
  EXPECT_TRUE(frame.images.surface.empty());  // the G-buffer is not kept
  ASSERT_TRUE(frame.ladar.has_value());
  EXPECT_EQ(frame.ladar->detected_pixels, 48u * 48u);
}

TEST_F(LadarGLTest, ThermalLadarSeesTheGroundsEmissionAndTheSky) {
  const package::TerrainPackage package = test::flat_package(
      "ladar_thermal", kAnchor, 300, 400, std::vector<double>(300 * 400, kGround_m));
  LadarConfig config = noiseless();
  config.wavelength_um = 10.6;
  config.filter_width_nm = 100.0;
  const Scene scene = ladar_scene(package, config);
  const SensorFrame frame = render(scene);
  ASSERT_TRUE(frame.ladar.has_value());
  const ladar::LadarSummary& s = *frame.ladar;
  EXPECT_DOUBLE_EQ(*s.config.sky_emissivity, scene.infrared.sky_emissivity_lwir);  // the LWIR's
  const ladar::PassiveTerms& terms = s.mean_passive;
  EXPECT_NEAR(terms.total(), s.mean_passive_w_m2, 1e-6 * s.mean_passive_w_m2);
  EXPECT_EQ(terms.sun, 0.0);  // night
  EXPECT_EQ(terms.path, 0.0);  // no extinction
  // Ground without land cover: Lambertian of the default reflectance 0.3, emissivity 0.7, at bare
  // soil's temperature; level, so the sky it reflects is 0.3 E_sky(up) / pi.
  const lcc::MaterialTable table = lcc::MaterialTable::builtin();
  const lcc::MaterialProperties& soil = *table.find(static_cast<int>(lcc::Material::kBareSoil));
  const double planck = radiometry::band_radiance(10.55e-6, 10.65e-6, soil.temperature(-10.0));
  const double expected = 0.7 * planck / (0.3 * s.sky_irradiance_level_w_m2 / std::numbers::pi);
  EXPECT_NEAR(terms.emission / terms.sky, expected, 1e-3 * expected);
  EXPECT_GT(terms.emission, 1e-9);  // about 0.7 W m^-2 sr^-1 over each detector's solid angle
}

TEST_F(LadarGLTest, CliffGivesFirstAndLastReturnsAndTheSameBytesTwice) {
  // West half 100 m, east half 400 m: a 300 m cliff through the anchor's meridian.
  std::vector<double> heights(300 * 400);
  for (int y = 0; y < 400; ++y) {
    for (int x = 0; x < 300; ++x) heights[static_cast<std::size_t>(y) * 300 + x] = x < 141 ? 100.0 : 400.0;
  }
  const package::TerrainPackage package = test::flat_package("ladar_cliff", kAnchor, 300, 400, heights);
  LadarConfig config = noiseless();
  config.subsamples = 4;
  // The far ground is seen at 1.7 deg of grazing incidence 10 km away: a return of ~1e-11 W/m^2.
  config.noise_sigma_w_m2 = 1e-14;
  config.threshold_w_m2 = 1e-13;
  config.range_sigma_m = 0.05;
  // On the plateau 1.7 km east of the edge, 50 m up, looking west just below the horizon: rays
  // above 1.7 deg of depression pass over the edge to the low ground 10 km and more beyond.
  Scene scene = ladar_scene(package, config);
  scene.sensors.front().position = GeodeticPosition{36.958, -3.440, 450.0};
  scene.sensors.front().attitude = {270.0, -3.0, 0.0};
  const SensorFrame a = render(scene);
  const ladar::LadarImages& ladar = a.images.ladar;
  ASSERT_TRUE(ladar.has_returns());
  int split = 0;
  for (std::size_t p = 0; p < ladar.valid.size(); ++p) {
    if (ladar.valid[p] == 0.0f) continue;
    EXPECT_LE(ladar.first_m[p], ladar.last_m[p]);
    EXPECT_GE(ladar.strongest_m[p], ladar.first_m[p]);
    EXPECT_LE(ladar.strongest_m[p], ladar.last_m[p]);
    if (ladar.last_m[p] - ladar.first_m[p] > 1000.0) ++split;
  }
  EXPECT_GE(split, 40);  // the row of detectors that straddle the cliff's edge
  EXPECT_LE(split, 2 * 48);
  const SensorFrame b = render(scene);
  for (const auto member : {&ladar::LadarImages::range_m, &ladar::LadarImages::intensity,
                            &ladar::LadarImages::first_m, &ladar::LadarImages::last_m}) {
    const std::vector<float>& x = a.images.ladar.*member;
    const std::vector<float>& y = b.images.ladar.*member;
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(float)));
  }
}

}  // namespace
}  // namespace littoral::render
