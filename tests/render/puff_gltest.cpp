// Billboard puffs in every image (render/puff_pass.hpp), on the Kilauea coast: one puff of known
// optical depth, temperature and emissivity 20 m above the sea under a nadir camera veils each
// pixel by its closed form — opacity a = 1 - exp(-tau (1 + cos pi s) / 2) at the ray's distance
// s from its centre (in radii) — in the visual (a over the sea) and the LWIR (L = (1 - a) L_sea +
// tau_path S a + a L_path, S = eps B(T) + (1 - eps) L_amb); the range image keeps the sea. The
// flash ladar gets a first return from a dense puff (in proportion to its coverage) and the sea
// behind it dimmed by (1 - a)^2, only the puff where it is opaque, only the sea through thin smoke.

#include "data-prep/prep_fixtures.hpp"
#include "gl/context.hpp"
#include "lcc/material_class.hpp"
#include "radiometry/planck.hpp"
#include "render/frame_renderer.hpp"
#include "terrain/geoid.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace littoral::render {
namespace {

const GeodeticPosition kAnchor = prep::test::kilauea_anchor();
constexpr double kX = 9490.0, kY = -5200.0;
constexpr double kPuffHeight = 20.0, kCameraHeight = 60.0, kRadius = 8.0;

// The sea level (the geoid) under the puff.
double sea_level() {
  const GeodeticPosition at = geo::SceneFrame(kAnchor).to_geodetic(LocalPosition{kX, kY, 0.0});
  return terrain::Egm96Geoid::load().undulation_m(at.lat_deg, at.lon_deg);
}

class PuffGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { package_ = new std::string(prep::test::prepare_kilauea_coast("puff_package")); }
  static void TearDownTestSuite() { delete package_; }
  void SetUp() override { context_ = gl::create_headless_context(); }


  // A nadir camera over the sea; with `optical_depth` > 0 one still puff 40 m below it, born at
  // the start (a 0.5 s burst at 1 Hz), rendered 1 s later.
  static Scene scene(double optical_depth, double sun_elevation_deg) {
    Scene s;
    s.name = "puff";
    s.seed = 5;
    s.anchor = kAnchor;
    s.terrain.package = *package_;
    s.output.images = {ImageKind::kRange, ImageKind::kVisual, ImageKind::kLwir};
    s.ocean = OceanSceneConfig{};
    s.ocean->wind_speed_mps = 4.0;
    s.ocean->finest_cell_m = 0.5;
    s.ocean->foam = false;
    s.sun.elevation_deg = sun_elevation_deg;
    s.frames = {1.0, 2};
    if (optical_depth > 0.0) {
      FreeEmitterConfig e;
      e.place = LocalPosition{kX, kY, 0.0};
      e.emitter.position_m.z = kPuffHeight;
      e.emitter.velocity_mps = glm::dvec3(0.0);
      e.emitter.spread = 0.0;
      e.emitter.rate_hz = 1.0;
      e.emitter.duration_s = 0.5;
      emitters::PuffProperties& p = e.emitter.puff;
      p.radius_m = kRadius;
      p.growth_mps = 0.0;
      p.life_s = 100.0;
      p.temperature_k = 500.0;
      p.cooling_s = 0.0;
      p.emissivity = 0.8;
      p.optical_depth = optical_depth;
      p.albedo = {0.6, 0.5, 0.4};
      p.laser_reflectance = 0.5;
      p.wind_drift = 0.0;
      p.buoyant = false;
      s.emitters = {e};
    }
    SensorConfig sensor;
    sensor.name = "nadir";
    sensor.width_px = sensor.height_px = 32;
    sensor.fov_x_deg = 30.0;
    sensor.position = LocalPosition{kX, kY, sea_level() + kCameraHeight};
    sensor.attitude = {0.0, -90.0, 0.0};
    s.sensors = {sensor};
    return s;
  }

  static std::string* package_;
  std::unique_ptr<gl::Context> context_;
};
std::string* PuffGLTest::package_ = nullptr;

struct Rendered {
  SensorFrame frame;
  Plan plan;
  nlohmann::json sidecar;
};

Rendered render(const Scene& s) {
  Rendered out;
  out.plan = plan_of(s);
  world::World world(s, out.plan);
  FrameRenderer renderer(world);
  renderer.keep_surface(true);
  out.frame = renderer.render(s.sensors.front(), 1);
  out.sidecar = world::frame_sidecar(renderer.world(), renderer.frame_record(out.frame));
  return out;
}

// The puff's opacity and range along each pixel's ray: the billboard faces the camera.
struct Veil {
  double alpha = 0.0, range_m = 0.0;
};
Veil veil_at(const SensorFrame& f, const Scene& s, int x, int y, double optical_depth) {
  const geo::SceneFrame frame(s.anchor);
  const glm::dvec3 centre = frame.local_to_enu(LocalPosition{kX, kY, sea_level() + kPuffHeight}) -
                            f.pose.position_enu;
  const glm::dvec3 d = geo::pixel_ray(geo::intrinsics_of(s.sensors.front()), f.pose, glm::dvec2(x + 0.5, y + 0.5));
  const glm::dvec3 n = glm::normalize(centre);
  const glm::dvec3 hit = d * (glm::dot(n, centre) / glm::dot(n, d));
  const double r = glm::length(hit - centre) / kRadius;
  if (r >= 1.0) return {0.0, glm::length(hit)};
  return {1.0 - std::exp(-optical_depth * 0.5 * (1.0 + std::cos(std::numbers::pi * r))), glm::length(hit)};
}

TEST_F(PuffGLTest, APuffVeilsTheSeaByItsClosedFormInTheVisualAndTheInfrared) {
  const double tau = 1.0;
  const Scene with_scene = scene(tau, 40.0);
  const Rendered with = render(with_scene);
  const Rendered without = render(scene(0.0, 40.0));
  EXPECT_TRUE(with.plan.has_subsystem("pass.puffs"));
  EXPECT_FALSE(without.plan.has_subsystem("pass.puffs"));
  EXPECT_EQ(with.frame.passes.back(), PassKind::kPuffs);
  EXPECT_EQ(with.sidecar["puffs"]["alive"].get<int>(), 1);
  EXPECT_FALSE(without.sidecar.contains("puffs"));
  const Lighting lighting;
  const glm::dvec3 sun = sun_direction_enu(with_scene.sun.azimuth_deg, with_scene.sun.elevation_deg);
  const lcc::InfraredBand band(lcc::MaterialTable::builtin(), radiometry::lwir_band(),
                               lcc::infrared_conditions(with_scene.infrared, radiometry::BandKind::kLwir, sun));
  const double ambient = 0.5 * (band.sky_radiance() + band.emitted(static_cast<int>(lcc::Material::kSeaWater)));
  const double source = 0.8 * radiometry::band_radiance(band.band().lo_m, band.band().hi_m, 500.0) + 0.2 * ambient;
  const SensorFrame& a = with.frame;
  const SensorFrame& b = without.frame;
  double worst_visual = 0.0, worst_lwir = 0.0, covered = 0.0;
  int veiled = 0;
  for (int y = 0; y < a.images.height; ++y) {
    for (int x = 0; x < a.images.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * a.images.width + x;
      EXPECT_EQ(a.images.range_m[p], b.images.range_m[p]);  // the range is the sea's
      const Veil v = veil_at(a, with_scene, x, y, tau);
      if (v.alpha < 0.05) continue;  // the puff's rim: its edge's sampling
      ++veiled;
      covered += a.images.veil[4 * p + 3];
      EXPECT_NEAR(a.images.veil[4 * p + 3], v.alpha, 2e-3) << x << "," << y;
      EXPECT_NEAR(a.images.veil_range_m[p], v.range_m, 0.01) << x << "," << y;
      const double transmittance = std::exp(-3.912 * v.range_m / lighting.visibility_m);
      const double lit = 0.6 * 0.75 * transmittance + lighting.horizon_radiance.r * (1.0 - transmittance);
      const double visual = (1.0 - v.alpha) * b.images.visual_rgb[3 * p] + v.alpha * lit;
      worst_visual = std::max(worst_visual, std::abs(a.images.visual_rgb[3 * p] - visual) / visual);
      const double lwir = (1.0 - v.alpha) * b.images.lwir[p] +
                          band.veil_radiance(source * v.alpha, v.alpha, v.range_m,
                                             geo::pixel_ray(geo::intrinsics_of(with_scene.sensors.front()), a.pose,
                                                            glm::dvec2(x + 0.5, y + 0.5)),
                                             a.pose.geodetic.height_m);
      worst_lwir = std::max(worst_lwir, std::abs(a.images.lwir[p] - lwir) / lwir);
    }
  }
  std::printf("puff: %d veiled pixels, mean opacity %.3f; worst relative error: visual %.2e, LWIR %.2e "
              "(LWIR over the sea %.2f W/m^2/sr, through the puff's centre %.2f)\n",
              veiled, covered / std::max(veiled, 1), worst_visual, worst_lwir,
              b.images.lwir[16 * 32 + 16], a.images.lwir[16 * 32 + 16]);
  EXPECT_GT(veiled, 150);
  EXPECT_LT(worst_visual, 5e-3);
  EXPECT_LT(worst_lwir, 5e-3);
  EXPECT_GT(a.images.lwir[16 * 32 + 16], 1.5 * b.images.lwir[16 * 32 + 16]);  // a 500 K puff
}

TEST_F(PuffGLTest, ADensePuffIsAFirstReturnAndThinSmokeOnlyDimsTheSea) {
  const auto ladar_scene = [](double tau, double threshold) {
    Scene s = scene(tau, -10.0);  // night: no passive background
    LadarConfig ladar;
    ladar.subsamples = 2;
    ladar.noise_sigma_w_m2 = 0.0;
    ladar.range_sigma_m = 0.0;
    ladar.threshold_w_m2 = threshold;
    s.sensors.front().ladar = ladar;
    return s;
  };
  const Rendered clear = render(ladar_scene(0.0, 0.0));
  const std::size_t centre = 16 * 32 + 16;
  const double sea = clear.frame.images.ladar.strongest.intensity[centre];
  ASSERT_GT(sea, 0.0);
  EXPECT_EQ(clear.frame.images.ladar.returns[centre], 1.0f);
  // Opaque (tau 6): the puff's face 40 m away hides the sea. Half-dense (tau 1.5): the face first,
  // the sea 60 m away last, dimmed by (1 - a)^2. The face's return is in proportion to its coverage.
  const double threshold = 1e-3 * sea;
  const Rendered opaque = render(ladar_scene(6.0, threshold));
  const ladar::LadarImages& o = opaque.frame.images.ladar;
  EXPECT_EQ(o.returns[centre], 1.0f);
  EXPECT_NEAR(o.first_m[centre], kCameraHeight - kPuffHeight, 0.5);
  EXPECT_EQ(o.first.material[centre], static_cast<float>(lcc::kPuffCode));
  const Rendered half = render(ladar_scene(1.5, threshold));
  const ladar::LadarImages& h = half.frame.images.ladar;
  EXPECT_EQ(h.returns[centre], 2.0f);
  EXPECT_NEAR(h.first_m[centre], kCameraHeight - kPuffHeight, 0.5);
  EXPECT_NEAR(h.last_m[centre], clear.frame.images.ladar.last_m[centre], 0.01);
  EXPECT_EQ(h.first.material[centre], static_cast<float>(lcc::kPuffCode));
  EXPECT_EQ(h.range_m[centre], h.first_m[centre]);  // the first return is the one chosen
  const auto opacity = [](double tau) { return 1.0 - std::exp(-tau); };  // at the centre
  EXPECT_NEAR(h.first.intensity[centre] / o.first.intensity[centre], opacity(1.5) / opacity(6.0), 0.02);
  EXPECT_NEAR(h.last.intensity[centre] / sea, std::pow(1.0 - opacity(1.5), 2), 0.01);
  // Thin smoke (tau 0.02): its own return under a threshold of 1/50 of its opaque face's, the sea's
  // dimmed twice through it.
  const Rendered thin = render(ladar_scene(0.02, 0.05 * o.first.intensity[centre]));
  const ladar::LadarImages& t = thin.frame.images.ladar;
  EXPECT_EQ(t.returns[centre], 1.0f);
  EXPECT_NEAR(t.last_m[centre], clear.frame.images.ladar.last_m[centre], 0.01);
  EXPECT_NEAR(t.strongest.intensity[centre] / sea, std::pow(1.0 - opacity(0.02), 2), 0.01);
  std::printf("ladar through a puff: the sea %.3g W/m^2 alone; an opaque puff's face %.3g at %.2f m; tau 1.5: face "
              "x%.4f of the opaque (closed form x%.4f), the sea behind x%.4f (x%.4f); tau 0.02: the sea x%.4f (x%.4f)\n",
              sea, o.first.intensity[centre], o.first_m[centre], h.first.intensity[centre] / o.first.intensity[centre],
              opacity(1.5) / opacity(6.0), h.last.intensity[centre] / sea, std::pow(1.0 - opacity(1.5), 2),
              t.strongest.intensity[centre] / sea, std::pow(1.0 - opacity(0.02), 2));
}

}  // namespace
}  // namespace littoral::render
