// The ladar signal model against closed forms: the range equation over a Lambertian plate,
// two-way Beer-Lambert, the cosine law, water's Fresnel lobe, the sun's in-band background, the
// passive background's sky (rho L under a uniform sky), emission (the Planck band integral of a
// blackbody plate) and path radiance (B(T_air) as the transmission goes to 0);
// detection probability against the Gaussian tail Q((T - S) / sigma2), range noise against
// sigma3, Poisson counts; the extremes (grazing, zero and beyond-maximum range, sigma = 0,
// threshold 0) stay finite and documented; returns split at the range resolution.

#include "ladar/signal_model.hpp"

#include "lcc/material_class.hpp"
#include "radiometry/fresnel.hpp"
#include "radiometry/planck.hpp"
#include "radiometry/sky_map.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace littoral::ladar {
namespace {

// A camera with a flash ladar, as a scene's sensor holds them.
struct LadarSensor : geo::CameraConfig {
  std::string name;
  std::optional<LadarConfig> ladar;
};

constexpr double kPi = std::numbers::pi;
const glm::dvec3 kDown(0.0, 0.0, -1.0);
const glm::dvec3 kUp(0.0, 0.0, 1.0);
constexpr double kPixel = 1e-6;  // sr

LadarSensor sensor_with(const LadarConfig& ladar) {
  LadarSensor sensor;
  sensor.name = "ladar";
  sensor.width_px = 64;
  sensor.height_px = 64;
  sensor.fov_x_deg = 10.0;
  sensor.near_m = 1.0;
  sensor.max_range_m = 20000.0;
  sensor.ladar = ladar;
  return sensor;
}

SignalModel model_with(const LadarConfig& ladar, const lcc::MaterialTable& materials) {
  return SignalModel(sensor_with(ladar), ladar, materials);
}

LadarConfig noiseless() {
  LadarConfig ladar;
  ladar.extinction_per_km = 0.0;
  ladar.noise_sigma_w_m2 = 0.0;
  ladar.range_sigma_m = 0.0;
  return ladar;
}

FrameGeometry night() {
  FrameGeometry frame;
  frame.beam_axis_enu = kDown;
  frame.sensor_altitude_m = 1000.0;
  frame.sun_direction_enu = glm::normalize(glm::dvec3(0.0, 1.0, -0.2));
  return frame;
}

SurfaceSample plate(double range_m, const glm::dvec3& normal = kUp, int class_code = 255) {
  return SurfaceSample{range_m, kDown, glm::normalize(normal), lcc::SurfaceBlend{class_code}, kPixel};
}

const lcc::MaterialTable& materials() {
  static const lcc::MaterialTable table = lcc::MaterialTable::builtin();
  return table;
}

TEST(SignalModelTest, LambertianPlateFollowsTheRangeEquation) {
  LadarConfig config = noiseless();
  config.optics_transmission = 0.7;
  const SignalModel model = model_with(config, materials());
  EXPECT_DOUBLE_EQ(model.peak_power_w(), 10e-3 / 5e-9);
  const GaussianBeam beam = model.beam(kDown);
  for (const double range : {10.0, 500.0, 12000.0}) {
    const SampleSignal s = model.sample(plate(range), beam, night());
    const double expected = 0.7 * beam.on_axis_intensity_w_sr() * 0.3 / kPi * kPixel / (range * range);
    EXPECT_NEAR(s.laser_w_m2, expected, 1e-12 * expected) << range;
    EXPECT_EQ(s.range_m, range);
    // Night, no path radiance: the plate's own emission and the thermal sky it reflects, at
    // 1064 nm some e-47 of their peaks.
    EXPECT_LT(s.passive_w_m2, 1e-20);
    EXPECT_EQ(s.passive.sun + s.passive.path, 0.0);
  }
}

TEST(SignalModelTest, TwoWayTransmissionAndTheCosineLaw) {
  LadarConfig config = noiseless();
  config.extinction_per_km = 0.2;
  const SignalModel model = model_with(config, materials());
  const GaussianBeam beam = model.beam(kDown);
  FrameGeometry level = night();
  level.sensor_altitude_m = 0.0;
  SurfaceSample horizontal = plate(2000.0, glm::dvec3(0.0, 1.0, 0.0));
  horizontal.direction = glm::dvec3(0.0, -1.0, 0.0);  // along the ground: one altitude
  const GaussianBeam level_beam = model.beam(horizontal.direction);
  const double clear = level_beam.on_axis_intensity_w_sr() * 0.3 / kPi * kPixel / (2000.0 * 2000.0);
  EXPECT_NEAR(model.sample(horizontal, level_beam, level).laser_w_m2 / clear,
              std::exp(-2.0 * 0.2e-3 * 2000.0), 1e-12);
  // Lambertian: the return falls as cos(incidence).
  const double normal = model.sample(plate(300.0), beam, night()).laser_w_m2;
  for (const double degrees : {30.0, 60.0, 89.0}) {
    const double t = degrees * kPi / 180.0;
    const double tilted =
        model.sample(plate(300.0, glm::dvec3(std::sin(t), 0.0, std::cos(t))), beam, night()).laser_w_m2;
    EXPECT_NEAR(tilted / normal, std::cos(t) * std::exp(0.0), 1e-9) << degrees;
  }
}

TEST(SignalModelTest, WaterReturnsOnlyNearNormalIncidence) {
  const SignalModel model = model_with(noiseless(), materials());
  const int water = static_cast<int>(lcc::Material::kSeaWater);
  const LaserMaterial& m = model.surfaces().material(water);
  ASSERT_TRUE(m.water);
  const double f0 = radiometry::fresnel_reflectance(1.0, radiometry::water_refractive_index(1.064e-6))
                        .unpolarised();
  EXPECT_NEAR(f0, 0.02, 0.005);
  const double expected_nadir = m.diffuse / kPi + m.specular * f0 * (m.shininess + 8.0) / (8.0 * kPi);
  EXPECT_NEAR(model.surfaces().monostatic_brdf(water, 1.0), expected_nadir, 1e-4 * expected_nadir);
  // 20 degrees off normal the lobe (cos^200) is gone: only the diffuse part is left.
  EXPECT_NEAR(model.surfaces().monostatic_brdf(water, std::cos(20.0 * kPi / 180.0)), m.diffuse / kPi,
              1e-6);
}

// A splatted pixel: each class's diffuse reflectance scaled by 1 + texture_contrast v, the two
// classes' BRDFs summed by weight (closed form for Lambertian land at nadir).
TEST(SignalModelTest, SplattedPixelsBlendTheirClassesReflectances) {
  const SignalModel model = model_with(noiseless(), materials());
  const auto& table = materials();
  const int forest = static_cast<int>(lcc::Material::kBroadleafForest);
  const int crops = static_cast<int>(lcc::Material::kCropland);
  const double rho_f = model.surfaces().material(forest).diffuse, rho_c = model.surfaces().material(crops).diffuse;
  const double c_f = table[lcc::Material::kBroadleafForest].texture_contrast;
  const double c_c = table[lcc::Material::kCropland].texture_contrast;
  const lcc::SurfaceBlend blend{forest, crops, 0.25, 0.8, -0.6};
  const double specular_f = model.surfaces().monostatic_brdf(forest, 1.0) - rho_f / kPi;
  const double specular_c = model.surfaces().monostatic_brdf(crops, 1.0) - rho_c / kPi;
  const double expected = 0.75 * (rho_f * (1 + c_f * 0.8) / kPi + specular_f) +
                          0.25 * (rho_c * (1 - c_c * 0.6) / kPi + specular_c);
  EXPECT_NEAR(model.surfaces().monostatic_brdf(blend, 1.0), expected, 1e-12);
  EXPECT_EQ(model.surfaces().monostatic_brdf(lcc::SurfaceBlend{forest}, 0.7),
            model.surfaces().monostatic_brdf(forest, 0.7));
  const glm::dvec3 n(0.0, 0.0, 1.0), l = glm::normalize(glm::dvec3(0.3, 0.0, 1.0)), v(0.0, 0.0, 1.0);
  EXPECT_NEAR(model.surfaces().brdf(lcc::SurfaceBlend{forest, crops, 0.5, 0.0, 0.0}, n, l, v),
              0.5 * model.surfaces().brdf(forest, n, l, v) + 0.5 * model.surfaces().brdf(crops, n, l, v),
              1e-12);
}

// A boat part's row (an extra code of the table, vessel/appearance.hpp) reflects with its own
// laser reflectance and Blinn-Phong lobe.
TEST(SignalModelTest, ExtraMaterialsReflectWithTheirOwnRows) {
  lcc::MaterialTable boats = materials();
  lcc::MaterialProperties deck = boats[lcc::Material::kVesselHull];
  deck.reflectance_1064 = 0.8;
  deck.specular = 0.0;
  const int code = boats.add_extra(deck);
  const SignalModel model = model_with(noiseless(), boats);
  EXPECT_DOUBLE_EQ(model.surfaces().material(code).diffuse, 0.8);
  EXPECT_FALSE(model.surfaces().material(code).water);
  EXPECT_NEAR(model.surfaces().monostatic_brdf(lcc::SurfaceBlend{code}, 0.6), 0.8 / kPi, 1e-15);
  EXPECT_EQ(model.surfaces().material(code + 1).diffuse, model.surfaces().material(255).diffuse);
}

TEST(SignalModelTest, SunlitPlateGivesTheInBandSolarBackground) {
  const SignalModel model = model_with(noiseless(), materials());
  // The sun's in-band irradiance: a 5772 K blackbody at 1 au, about 0.64 W/m^2 per nm at 1064 nm.
  const double sun = model.sun_band_irradiance_w_m2();
  EXPECT_GT(sun, 0.55);
  EXPECT_LT(sun, 0.75);
  const double angular = 6.957e8 / 1.495978707e11;
  EXPECT_NEAR(sun, kPi * radiometry::spectral_radiance(1.064e-6, 5772.0) * 1e-9 * angular * angular,
              1e-6 * sun);
  FrameGeometry noon = night();
  noon.sun_direction_enu = kUp;
  const SampleSignal s = model.sample(plate(1000.0), model.beam(kDown), noon);
  EXPECT_NEAR(s.passive.sun, sun * 0.3 / kPi * kPixel, 1e-9 * s.passive.sun);
  // Scattered daylight: a uniform sky whose level irradiance is the diffuse ratio times the sun's.
  EXPECT_NEAR(s.passive.sky, 0.1 * s.passive.sun, 1e-6 * s.passive.sun);
  EXPECT_NEAR(s.passive_w_m2, s.passive.total(), 1e-12 * s.passive_w_m2);
  // The laser return does not depend on the sun.
  EXPECT_EQ(s.laser_w_m2, model.sample(plate(1000.0), model.beam(kDown), night()).laser_w_m2);
}

std::shared_ptr<const radiometry::SkyMap> uniform_sky(double radiance) {
  return std::make_shared<const radiometry::SkyMap>(radiometry::SkyMap::from_function(
      16, 1, [&](const glm::dvec3&, float* out) { out[0] = static_cast<float>(radiance); }));
}

TEST(SignalModelTest, LambertianPlateUnderAUniformSkyReflectsRhoTimesItsRadiance) {
  LadarConfig config = noiseless();
  config.optics_transmission = 0.8;
  BackgroundConditions background;
  background.sky = uniform_sky(2.5);  // W m^-2 sr^-1 in the filter band
  const SignalModel model(sensor_with(config), config, materials(), background);
  const SampleSignal level = model.sample(plate(800.0), model.beam(kDown), night());
  EXPECT_NEAR(level.passive.sky, 0.8 * 0.3 * 2.5 * kPixel, 1e-6 * level.passive.sky);
  // Tilted by 60 degrees it sees three quarters of the sky: (1 + cos 60) / 2.
  const glm::dvec3 tilted(std::sin(kPi / 3.0), 0.0, std::cos(kPi / 3.0));
  const SampleSignal s = model.sample(plate(800.0, tilted), model.beam(kDown), night());
  EXPECT_NEAR(s.passive.sky, 0.75 * 0.8 * 0.3 * 2.5 * kPixel, 1e-6 * s.passive.sky);
  // A ray that meets nothing above the horizon sees the sky itself.
  SurfaceSample up = plate(NAN);
  up.direction = glm::normalize(glm::dvec3(0.0, 1.0, 1.0));
  EXPECT_NEAR(model.sample(up, model.beam(kDown), night()).passive.sky, 0.8 * 2.5 * kPixel, 1e-6 * kPixel);
}

TEST(SignalModelTest, BlackbodyPlateEmitsThePlanckBandIntegral) {
  LadarConfig config = noiseless();
  config.wavelength_um = 10.6;
  config.filter_width_nm = 100.0;
  config.default_reflectance = 0.0;  // no class: Lambertian of reflectance 0, a blackbody
  config.sky_emissivity = 0.0;
  const SignalModel model(sensor_with(config), config, materials());
  SurfaceSample s = plate(600.0);
  s.blend.temperature_k = 300.0;
  const double planck = radiometry::band_radiance(10.55e-6, 10.65e-6, 300.0);
  const SampleSignal signal = model.sample(s, model.beam(kDown), night());
  EXPECT_NEAR(signal.passive.emission, planck * kPixel, 1e-9 * planck * kPixel);
  EXPECT_NEAR(signal.passive_w_m2, planck * kPixel, 1e-9 * planck * kPixel);  // nothing else
  // About 1.0 W m^-2 sr^-1: 300 K peaks near 9.7 um at ~9.9 W m^-2 sr^-1 um^-1.
  EXPECT_GT(planck, 0.9);
  EXPECT_LT(planck, 1.0);
  // A class emits (1 - rho_d - k_s) B at its own temperature model (sand at night).
  const int sand = static_cast<int>(lcc::Material::kSand);
  const lcc::MaterialProperties& row = *materials().find(sand);
  const SampleSignal grain = model.sample(plate(600.0, kUp, sand), model.beam(kDown), night());
  const double night_elevation = std::asin(-0.2 / std::sqrt(1.04)) * 180.0 / kPi;
  const double expected = (1.0 - row.laser_reflectance(10.6e-6) - row.specular) *
                          radiometry::band_radiance(10.55e-6, 10.65e-6, row.temperature(night_elevation));
  EXPECT_NEAR(grain.passive.emission, expected * kPixel, 1e-6 * expected * kPixel);
}

TEST(SignalModelTest, BeerLambertPathRadianceTendsToTheAirsBandRadiance) {
  LadarConfig config = noiseless();
  config.wavelength_um = 10.6;
  config.filter_width_nm = 100.0;
  config.scale_height_m = 1.0e5;
  BackgroundConditions background;
  background.air_temperature_k = 280.0;
  const double air = radiometry::band_radiance(10.55e-6, 10.65e-6, 280.0);
  FrameGeometry level = night();
  level.sensor_altitude_m = 0.0;
  SurfaceSample s = plate(2000.0, glm::dvec3(0.0, -1.0, 0.0));
  s.direction = glm::dvec3(0.0, 1.0, 0.0);  // a horizontal path at sea level
  for (const double per_km : {0.1, 1.0, 10.0, 100.0}) {
    config.extinction_per_km = per_km;
    const SignalModel model(sensor_with(config), config, materials(), background);
    const SampleSignal signal = model.sample(s, model.beam(kDown), level);
    const double tau = model.atmosphere().path(0.0, 0.0, 2000.0).transmission;
    EXPECT_NEAR(signal.passive.path, (1.0 - tau) * air * kPixel, 1e-9 * air * kPixel) << per_km;
  }
  // At 100 per km the path is 200 optical depths: the plate is gone, the air alone remains.
  config.extinction_per_km = 100.0;
  const SignalModel opaque(sensor_with(config), config, materials(), background);
  const SampleSignal signal = opaque.sample(s, opaque.beam(kDown), level);
  EXPECT_NEAR(signal.passive_w_m2, air * kPixel, 1e-12 * air * kPixel);
}

TEST(SignalModelTest, DetectionRangeOfTheRangeEquation) {
  LadarConfig config = noiseless();
  config.threshold_w_m2 = 1e-7;
  const SignalModel model = model_with(config, materials());
  const double i0 = model.beam(kDown).on_axis_intensity_w_sr();
  const double expected = std::sqrt(i0 * 0.3 / kPi * kPixel / 1e-7);
  const auto range = model.detection_range_m(0.3, kPixel, 0.0);
  ASSERT_TRUE(range.has_value());
  EXPECT_NEAR(*range, expected, 1e-9 * expected);
  config.threshold_w_m2 = 1e6;  // not even at the near plane
  EXPECT_FALSE(model_with(config, materials()).detection_range_m(0.3, kPixel, 0.0));
}

// Detection probability against Q((T - S) / sigma2) = erfc((T - S) / (sigma2 sqrt 2)) / 2.
TEST(SignalModelTest, DetectionProbabilityIsTheGaussianTail) {
  LadarConfig config = noiseless();
  config.noise_sigma_w_m2 = 1e-8;
  config.threshold_w_m2 = 1e-7;
  const SignalModel model = model_with(config, materials());
  constexpr int kTrials = 20000;
  for (const double z : {-1.5, -0.5, 0.0, 0.7, 2.0}) {
    const double mean = config.threshold_w_m2 + z * config.noise_sigma_w_m2;
    const SampleSignal s{100.0, mean, 0.0};
    int detected = 0;
    for (int i = 0; i < kTrials; ++i) {
      detected += model.detect({&s, 1}, RandomKey{7, 1, 0, static_cast<std::uint64_t>(i), 0}).valid;
    }
    const double expected = 0.5 * std::erfc(-z / std::sqrt(2.0));
    const double tolerance = 4.0 * std::sqrt(expected * (1.0 - expected) / kTrials) + 1e-4;
    EXPECT_NEAR(static_cast<double>(detected) / kTrials, expected, tolerance) << z;
  }
}

TEST(SignalModelTest, RangeErrorHasStandardDeviationSigma3) {
  LadarConfig config = noiseless();
  config.range_sigma_m = 0.15;
  const SignalModel model = model_with(config, materials());
  const SampleSignal s{250.0, 1.0, 0.0};
  constexpr int kTrials = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kTrials; ++i) {
    const DetectorReading r = model.detect({&s, 1}, RandomKey{3, 9, 0, static_cast<std::uint64_t>(i), 0});
    ASSERT_TRUE(r.valid);
    const double e = r.range_m - 250.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / kTrials, sd = std::sqrt(sum2 / kTrials - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.15 / std::sqrt(kTrials) + 1e-5);  // float ranges
  EXPECT_NEAR(sd / 0.15, 1.0, 4.0 / std::sqrt(2.0 * kTrials));
}

TEST(SignalModelTest, PoissonDeviatesHaveTheirMeanAndVariance) {
  constexpr int kTrials = 40000;
  for (const double mean : {0.5, 4.0, 30.0, 1000.0, 1.0e6}) {
    double sum = 0.0, sum2 = 0.0;
    int zeros = 0;
    for (int i = 0; i < kTrials; ++i) {
      const double k = random_poisson(mean, RandomKey{11, 2, static_cast<std::uint64_t>(i), 0, 0}, 0);
      ASSERT_EQ(k, std::floor(k));
      sum += k;
      sum2 += k * k;
      zeros += k == 0.0;
    }
    const double m = sum / kTrials, var = sum2 / kTrials - m * m;
    EXPECT_NEAR(m, mean, 4.0 * std::sqrt(mean / kTrials)) << mean;
    EXPECT_NEAR(var / mean, 1.0, 4.0 * std::sqrt(2.0 / kTrials) + 4.0 / std::sqrt(mean * kTrials))
        << mean;
    if (mean < 1.0) {
      const double p0 = std::exp(-mean);
      EXPECT_NEAR(static_cast<double>(zeros) / kTrials, p0, 4.0 * std::sqrt(p0 * (1 - p0) / kTrials));
    }
  }
  EXPECT_EQ(random_poisson(0.0, RandomKey{}, 0), 0.0);
}

TEST(SignalModelTest, PoissonMeasurementIsUnbiasedShotNoise) {
  LadarConfig config = noiseless();
  config.noise = LadarNoise::kPoisson;
  const SignalModel model = model_with(config, materials());
  // Photons a pulse width for 1e-7 W/m^2 at a 5 cm aperture: E A tau / (h c / lambda).
  const double photons_per_w_m2 = model.aperture_area_m2() * 5e-9 /
                                  (radiometry::kPlanck * radiometry::kLightSpeed / 1.064e-6);
  const double mean = 100.0 / photons_per_w_m2;  // 100 photons
  constexpr int kTrials = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kTrials; ++i) {
    const double v = model.measure(mean, RandomKey{5, 5, static_cast<std::uint64_t>(i), 0, 0});
    sum += v;
    sum2 += v * v;
  }
  const double m = sum / kTrials, sd = std::sqrt(sum2 / kTrials - m * m);
  EXPECT_NEAR(m / mean, 1.0, 4.0 * 0.1 / std::sqrt(kTrials));
  EXPECT_NEAR(sd / mean, 0.1, 0.005);  // sqrt(100) / 100
}

TEST(SignalModelTest, ExtremesStayFiniteAndDocumented) {
  LadarConfig config = noiseless();
  config.threshold_w_m2 = 0.0;
  const SignalModel model = model_with(config, materials());
  const GaussianBeam beam = model.beam(kDown);
  // Grazing incidence and a surface seen from behind: no laser return, finite numbers.
  const SampleSignal grazing = model.sample(plate(100.0, glm::dvec3(1.0, 0.0, 0.0)), beam, night());
  EXPECT_EQ(grazing.laser_w_m2, 0.0);
  EXPECT_EQ(model.sample(plate(100.0, kDown), beam, night()).laser_w_m2, 0.0);
  // Zero range (inside the near plane), beyond the maximum range, nothing at all: no surface.
  for (const double range : {0.0, 0.5, 25000.0, std::nan("")}) {
    const SampleSignal s = model.sample(plate(range), beam, night());
    EXPECT_TRUE(std::isnan(s.range_m)) << range;
    EXPECT_TRUE(std::isfinite(s.passive_w_m2) && std::isfinite(s.laser_w_m2)) << range;
    // sigma2 = 0 and threshold 0: a zero signal is not above the threshold.
    const DetectorReading r = model.detect({&s, 1}, RandomKey{});
    EXPECT_FALSE(r.valid) << range;
    EXPECT_TRUE(std::isnan(r.range_m));
    EXPECT_EQ(r.intensity_w_m2, 0.0f);
  }
  // Threshold 0 detects the faintest positive return.
  const SampleSignal faint{19999.0, 1e-30, 0.0};
  EXPECT_TRUE(model.detect({&faint, 1}, RandomKey{}).valid);
}

TEST(SignalModelTest, FalseAlarmsFallWithinTheRangeGate) {
  LadarConfig config = noiseless();
  config.noise_sigma_w_m2 = 1e-7;
  config.threshold_w_m2 = 1e-7;  // one sigma: 16 % of empty pixels fire
  const SignalModel model = model_with(config, materials());
  const SampleSignal sky{};
  int alarms = 0;
  for (int i = 0; i < 5000; ++i) {
    const DetectorReading r = model.detect({&sky, 1}, RandomKey{1, 1, static_cast<std::uint64_t>(i), 0, 0});
    if (!r.valid) continue;
    ++alarms;
    EXPECT_GE(r.range_m, 1.0f);
    EXPECT_LE(r.range_m, 20000.0f);
  }
  EXPECT_NEAR(alarms / 5000.0, 0.5 * std::erfc(1.0 / std::sqrt(2.0)), 0.02);
}

TEST(SignalModelTest, ReturnsSplitAtTheRangeResolution) {
  const SignalModel model = model_with(noiseless(), materials());
  EXPECT_NEAR(model.range_resolution_m(), 0.5 * 299792458.0 * 5e-9, 1e-9);
  // Within 0.75 m: one return at the signal-weighted range.
  const std::vector<SampleSignal> close{{100.0, 3e-6, 0.0}, {100.4, 1e-6, 0.0}};
  const DetectorReading one = model.detect(close, RandomKey{});
  EXPECT_EQ(one.returns, 1);
  EXPECT_NEAR(one.range_m, 100.1, 1e-4);
  EXPECT_NEAR(one.intensity_w_m2, 4e-6, 1e-12);
  // An edge: a near weak return and a far strong one.
  const std::vector<SampleSignal> edge{{150.0, 5e-6, 0.0}, {100.0, 1e-6, 0.0}, {150.2, 5e-6, 0.0},
                                       {}};
  const DetectorReading two = model.detect(edge, RandomKey{});
  EXPECT_EQ(two.returns, 2);
  EXPECT_NEAR(two.first_m, 100.0, 1e-4);
  EXPECT_NEAR(two.last_m, 150.1, 1e-4);
  EXPECT_NEAR(two.strongest_m, 150.1, 1e-4);
  EXPECT_EQ(two.range_m, two.first_m);  // the default return is the first
  // A slope sampled every 0.5 m: bins 0.75 m deep from the nearest sample, not one chain.
  std::vector<SampleSignal> slope;
  for (int i = 0; i < 8; ++i) slope.push_back({200.0 + 0.5 * i, 1e-6, 0.0});
  const DetectorReading train = model.detect(slope, RandomKey{});
  EXPECT_EQ(train.returns, 4);  // {200, 200.5}, {201, 201.5}, {202, 202.5}, {203, 203.5}
  EXPECT_NEAR(train.first_m, 200.25, 1e-4);
  EXPECT_NEAR(train.last_m, 203.25, 1e-4);
}

TEST(SignalModelTest, NoiseIsAPureFunctionOfTheKey) {
  LadarConfig config = noiseless();
  config.noise_sigma_w_m2 = 1e-8;
  config.range_sigma_m = 0.1;
  const SignalModel model = model_with(config, materials());
  const SampleSignal s{500.0, 1e-6, 1e-9};
  const RandomKey key{42, 3, 7, 1234, 0};
  const DetectorReading a = model.detect({&s, 1}, key), b = model.detect({&s, 1}, key);
  EXPECT_EQ(a.range_m, b.range_m);
  EXPECT_EQ(a.intensity_w_m2, b.intensity_w_m2);
  RandomKey other = key;
  other.b = 1235;
  EXPECT_NE(model.detect({&s, 1}, other).range_m, a.range_m);
}

}  // namespace
}  // namespace littoral::ladar
