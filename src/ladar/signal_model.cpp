#include "ladar/signal_model.hpp"

#include "core/check.hpp"
#include "radiometry/planck.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace littoral::ladar {
namespace {

constexpr double kSunTemperatureK = 5772.0;
constexpr double kSunRadiusM = 6.957e8;
constexpr double kAstronomicalUnitM = 1.495978707e11;
constexpr std::size_t kMaxSamples = 64;  // subsamples <= 8
constexpr int kSkyMapFace = 32;          // texels a side of a user's sky map, resampled

double filter_lo_m(const LadarConfig& c) { return (c.wavelength_um - 0.5e-3 * c.filter_width_nm) * 1e-6; }
double filter_hi_m(const LadarConfig& c) { return (c.wavelength_um + 0.5e-3 * c.filter_width_nm) * 1e-6; }

// Beer-Lambert's path radiance is the air's own band radiance: (1 - T) B_filter(T_air).
radiometry::SlantPath make_atmosphere(const LadarConfig& config, double air_temperature_k) {
  if (config.atmosphere_table) {
    return radiometry::SlantPath(radiometry::AtmosphereTable::read_csv(*config.atmosphere_table));
  }
  return radiometry::SlantPath(radiometry::BeerLambert{
      config.extinction_per_km / 1000.0, config.scale_height_m,
      radiometry::band_radiance(filter_lo_m(config), filter_hi_m(config), air_temperature_k)});
}

// The scene's conditions with the ladar's own sky keys on top.
BackgroundConditions with_sky_keys(BackgroundConditions b, const LadarConfig& config) {
  if (config.sky_emissivity) b.sky_emissivity = *config.sky_emissivity;
  b.sky_diffuse_ratio = config.sky_diffuse_ratio;
  if (config.sky_map && !b.sky) {
    b.sky = std::make_shared<const radiometry::SkyMap>(
        radiometry::SkyMap::from_lat_long(*config.sky_map, kSkyMapFace, 1));
  }
  return b;
}

double sun_band_irradiance(double wavelength_m, double filter_width_m) {
  const double radiance = radiometry::band_radiance(wavelength_m - 0.5 * filter_width_m,
                                                    wavelength_m + 0.5 * filter_width_m,
                                                    kSunTemperatureK);
  const double angular = kSunRadiusM / kAstronomicalUnitM;
  return std::numbers::pi * radiance * angular * angular;
}

}  // namespace

SignalModel::SignalModel(const geo::CameraConfig& sensor, const LadarConfig& config,
                         const lcc::MaterialTable& materials, const BackgroundConditions& background)
    : config_(config),
      near_m_(sensor.near_m),
      max_range_m_(sensor.max_range_m),
      peak_power_w_(config_.pulse_energy_mj * 1e-3 / (config_.pulse_width_ns * 1e-9)),
      beam_sigma_rad_(config_.beam_sigma_deg.value_or(sensor.fov_x_deg / 6.0) *
                      std::numbers::pi / 180.0),
      aperture_area_m2_(std::numbers::pi / 4.0 * config_.aperture_m * config_.aperture_m),
      sun_w_m2_(sun_band_irradiance(config_.wavelength_um * 1e-6, config_.filter_width_nm * 1e-9)),
      photon_energy_j_(radiometry::kPlanck * radiometry::kLightSpeed /
                       (config_.wavelength_um * 1e-6)),
      surfaces_(materials, config_.wavelength_um * 1e-6, config_.default_reflectance),
      atmosphere_(make_atmosphere(config_, background.air_temperature_k)),
      background_(materials, filter_lo_m(config_), filter_hi_m(config_),
                  with_sky_keys(background, config_)) {}

double SignalModel::range_resolution_m() const {
  return 0.5 * radiometry::kLightSpeed * config_.pulse_width_ns * 1e-9;
}

SampleSignal SignalModel::veil_sample(double range_m, const glm::dvec3& direction,
                                      double reflectance, double coverage, double solid_angle_sr,
                                      double beam_w_sr, const FrameGeometry& frame) const {
  SampleSignal out;
  if (!(range_m >= near_m_ && range_m <= max_range_m_) || !(coverage > 0.0)) return out;
  const double z_sensor = frame.sensor_altitude_m;
  const radiometry::PathOptics path = atmosphere_.path(z_sensor, z_sensor + range_m * direction.z, range_m);
  out.range_m = range_m;
  out.laser_w_m2 = config_.optics_transmission * beam_w_sr * coverage * reflectance /
                   std::numbers::pi * solid_angle_sr * path.transmission * path.transmission /
                   (range_m * range_m);
  return out;
}

FrameLight SignalModel::frame_light(const FrameGeometry& frame) const {
  FrameLight light;
  light.geometry = frame;
  const glm::dvec3& sun = frame.sun_direction_enu;
  light.sun = atmosphere_.sun_path(std::asin(std::clamp(sun.z, -1.0, 1.0)));
  const double level_sun = sun.z > 0.0 ? sun_w_m2_ * sun.z * atmosphere_.sun_transmission(0.0, light.sun) : 0.0;
  light.sky_daylight = background_.daylight_radiance(level_sun);
  return light;
}

SampleSignal SignalModel::sample(const SurfaceSample& s, double beam_w_sr,
                                 const FrameLight& light) const {
  SampleSignal out;
  const double scale = config_.optics_transmission * s.solid_angle_sr;  // radiance to W/m^2
  const double z_sensor = light.geometry.sensor_altitude_m;
  const glm::dvec3& sun = light.geometry.sun_direction_enu;
  if (!(s.range_m >= near_m_ && s.range_m <= max_range_m_)) {
    if (s.direction.z > 0.0) {  // the sky, as the sky map holds it
      out.passive.sky = scale * background_.sky_radiance(s.direction, light.sky_daylight);
    } else {
      const double z_end = z_sensor + max_range_m_ * s.direction.z;
      out.passive.path = scale * atmosphere_.path(z_sensor, z_end, max_range_m_).path_radiance;
    }
    out.passive_w_m2 = out.passive.total();
    return out;
  }
  const double range = s.range_m;
  const glm::dvec3 to_sensor = -s.direction;
  const double z_target = z_sensor + range * s.direction.z;
  const radiometry::LitPath lit = atmosphere_.lit_path(z_sensor, z_target, range, light.sun);
  const radiometry::PathOptics& path = lit.sensor;
  out.range_m = range;
  const double cos_incidence = glm::dot(s.normal, to_sensor);
  if (cos_incidence > 0.0) {
    out.laser_w_m2 = config_.optics_transmission * beam_w_sr *
                     surfaces_.monostatic_brdf(s.blend, cos_incidence) * cos_incidence *
                     s.solid_angle_sr * path.transmission * path.transmission / (range * range);
  }
  PassiveTerms leaving;
  const double cos_sun = glm::dot(s.normal, sun);
  const double sun_here = sun.z > 0.0 ? sun_w_m2_ * lit.sun_transmission : 0.0;
  if (cos_sun > 0.0 && cos_incidence > 0.0) {
    leaving.sun = sun_here * cos_sun * surfaces_.brdf(s.blend, s.normal, sun, to_sensor);
  }
  background_.add_surface(surfaces_, s.blend, s.normal, s.direction,
                          background_.daylight_radiance(sun_here * std::max(0.0, sun.z)), leaving);
  const double through = scale * path.transmission;
  out.passive = {through * leaving.sun, through * leaving.sky, through * leaving.emission,
                 scale * path.path_radiance};
  out.passive_w_m2 = out.passive.total();
  return out;
}

double SignalModel::measure(double mean_w_m2, const RandomKey& key) const {
  const RandomDraws draws(key);
  return measure(mean_w_m2, draws,
                 config_.noise_sigma_w_m2 > 0.0 ? draws.normal_pair(0).first : 0.0);
}

double SignalModel::measure(double mean_w_m2, const RandomDraws& draws, double normal) const {
  double value = mean_w_m2;
  if (config_.noise == LadarNoise::kPoisson) {
    const double joules_per_w_m2 = aperture_area_m2_ * config_.pulse_width_ns * 1e-9;
    const double photons = random_poisson(mean_w_m2 * joules_per_w_m2 / photon_energy_j_, draws, 3);
    value = photons * photon_energy_j_ / joules_per_w_m2;
  }
  if (config_.noise_sigma_w_m2 > 0.0) value += config_.noise_sigma_w_m2 * normal;
  return value;
}

namespace {

// Trivial, so that a detector's 64 slots cost nothing until a return opens one (kNoReturn).
struct Candidate {
  double range_m;
  double laser_w_m2;
  double measured_w_m2;
  bool detected;
  double reported_m;
  double dominant_w_m2;
  int tag;
  int number;
};
constexpr Candidate kNoReturn{NAN, 0.0, 0.0, false, NAN, -1.0, -1, 0};

// Surface samples sorted by range, in range bins `gap` deep, each starting at its nearest sample:
// a continuous slope gives a train of returns (its first at the nearest surface) rather than one
// return at its mean range.
std::size_t group_returns(std::span<const SampleSignal> samples, double gap,
                          std::array<Candidate, kMaxSamples>& out) {
  std::array<const SampleSignal*, kMaxSamples> surface;  // pointers: nothing to initialise
  std::size_t count = 0;
  for (const SampleSignal& s : samples) {
    if (!std::isnan(s.range_m)) surface[count++] = &s;
  }
  std::sort(surface.begin(), surface.begin() + static_cast<std::ptrdiff_t>(count),
            [](const SampleSignal* a, const SampleSignal* b) { return a->range_m < b->range_m; });
  std::size_t groups = 0;
  double weighted = 0.0, plain = 0.0, start = 0.0;
  std::size_t members = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const SampleSignal& sample = *surface[i];
    if (i == 0 || sample.range_m - start > gap) {
      out[groups++] = kNoReturn;
      weighted = plain = 0.0;
      members = 0;
      start = sample.range_m;
    }
    Candidate& c = out[groups - 1];
    c.laser_w_m2 += sample.laser_w_m2;
    if (sample.laser_w_m2 > c.dominant_w_m2) {
      c.dominant_w_m2 = sample.laser_w_m2;
      c.tag = sample.tag;
    }
    weighted += sample.laser_w_m2 * sample.range_m;
    plain += sample.range_m;
    ++members;
    c.range_m = c.laser_w_m2 > 0.0 ? weighted / c.laser_w_m2 : plain / static_cast<double>(members);
  }
  return groups;
}

}  // namespace

DetectorReading SignalModel::detect(std::span<const SampleSignal> samples,
                                    const RandomKey& key) const {
  LITTORAL_CHECK(!samples.empty() && samples.size() <= kMaxSamples, "1 to 64 samples a detector");
  double passive = 0.0;
  PassiveTerms terms;
  for (const SampleSignal& s : samples) {
    passive += s.passive_w_m2;
    terms += s.passive;
  }
  std::array<Candidate, kMaxSamples> candidates;  // slots [0, count) set below
  std::size_t count = group_returns(samples, range_resolution_m(), candidates);
  if (count == 0) {  // nothing seen: the noise alone may still cross the threshold
    candidates[0] = kNoReturn;
    count = 1;
  }

  DetectorReading reading;
  reading.passive_w_m2 = static_cast<float>(passive);
  reading.passive = terms;
  int first = -1, last = -1, strongest = -1, loudest = 0;
  const RandomKeyPrefix detector(key);
  for (std::size_t k = 0; k < count; ++k) {
    Candidate& c = candidates[k];
    const RandomDraws draws = detector.draws(k);
    const auto [noise_normal, range_normal] = draws.normal_pair(0);  // drawn once for both
    c.measured_w_m2 = measure(c.laser_w_m2 + passive, draws, noise_normal);
    if (c.measured_w_m2 > candidates[static_cast<std::size_t>(loudest)].measured_w_m2) {
      loudest = static_cast<int>(k);
    }
    if (!(c.measured_w_m2 > config_.threshold_w_m2)) continue;
    c.detected = true;
    c.reported_m = std::isnan(c.range_m) ? near_m_ + (max_range_m_ - near_m_) * draws.uniform(2)
                                         : c.range_m + config_.range_sigma_m * range_normal;
    if (first < 0) first = static_cast<int>(k);
    last = static_cast<int>(k);
    if (strongest < 0 || c.measured_w_m2 > candidates[static_cast<std::size_t>(strongest)].measured_w_m2) {
      strongest = static_cast<int>(k);
    }
    c.number = ++reading.returns;
  }
  if (reading.returns == 0) {
    reading.intensity_w_m2 = static_cast<float>(candidates[static_cast<std::size_t>(loudest)].measured_w_m2);
    return reading;
  }
  const auto at = [&](int k) { return candidates[static_cast<std::size_t>(k)]; };
  const auto echo = [&](int k) {
    const Candidate& c = candidates[static_cast<std::size_t>(k)];
    return Echo{static_cast<float>(c.reported_m), static_cast<float>(c.range_m),
                static_cast<float>(c.measured_w_m2), c.number, c.tag};
  };
  reading.valid = true;
  reading.first_m = static_cast<float>(at(first).reported_m);
  reading.last_m = static_cast<float>(at(last).reported_m);
  reading.strongest_m = static_cast<float>(at(strongest).reported_m);
  const int chosen = config_.range_return == LadarReturn::kFirst       ? first
                     : config_.range_return == LadarReturn::kStrongest ? strongest
                                                                       : last;
  reading.range_m = static_cast<float>(at(chosen).reported_m);
  reading.first = echo(first);
  reading.strongest = echo(strongest);
  reading.last = echo(last);
  reading.chosen = echo(chosen);
  reading.intensity_w_m2 = static_cast<float>(at(chosen).measured_w_m2);
  return reading;
}

std::optional<double> SignalModel::detection_range_m(double reflectance, double pixel_solid_angle_sr,
                                                     double sensor_altitude_m) const {
  const GaussianBeam axis_beam = beam(glm::dvec3(0.0, 0.0, -1.0));
  const auto signal = [&](double range) {
    const double t = atmosphere_.path(sensor_altitude_m, sensor_altitude_m, range).transmission;
    return config_.optics_transmission * axis_beam.on_axis_intensity_w_sr() * reflectance /
           std::numbers::pi * pixel_solid_angle_sr * t * t / (range * range);
  };
  const double threshold = config_.threshold_w_m2;
  if (!(signal(near_m_) > threshold)) return std::nullopt;
  if (signal(max_range_m_) > threshold) return max_range_m_;
  double lo = std::log(near_m_), hi = std::log(max_range_m_);
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (signal(std::exp(mid)) > threshold ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

double random_poisson(double mean, const RandomKey& key, std::uint64_t first_draw) {
  return random_poisson(mean, RandomDraws(key), first_draw);
}

double random_poisson(double mean, const RandomDraws& draws, std::uint64_t first_draw) {
  if (!(mean > 0.0)) return 0.0;
  if (mean < 10.0) {
    const double u = draws.uniform(first_draw);
    double p = std::exp(-mean), cumulative = p;
    int k = 0;
    while (u > cumulative && k < 1000) {
      ++k;
      p *= mean / k;
      cumulative += p;
    }
    return k;
  }
  const double root = std::sqrt(mean), log_mean = std::log(mean);
  const double b = 0.931 + 2.53 * root, a = -0.059 + 0.02483 * b;
  const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4), vr = 0.9277 - 3.6224 / (b - 2.0);
  for (std::uint64_t draw = first_draw; draw < first_draw + 2000; draw += 2) {
    const double u = draws.uniform(draw) - 0.5, v = draws.uniform(draw + 1);
    const double us = 0.5 - std::abs(u);
    const double k = std::floor((2.0 * a / us + b) * u + mean + 0.43);
    if (us >= 0.07 && v <= vr) return k;
    if (k < 0.0 || (us < 0.013 && v > us)) continue;
    if (std::log(v) + std::log(inv_alpha) - std::log(a / (us * us) + b) <=
        -mean + k * log_mean - std::lgamma(k + 1.0)) {
      return k;
    }
  }
  return std::round(mean);  // not reached in practice: each try accepts with p > 0.9
}

}  // namespace littoral::ladar
