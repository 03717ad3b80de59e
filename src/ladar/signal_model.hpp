#pragma once
// The flash-ladar signal model (docs/design.md, "Flash ladar"), per G-buffer sample
// and per detector. A sample at range R along unit direction d, seeing a surface of normal n
// and BRDF f, within solid angle Omega of the focal plane, gives at the receiver aperture
//   laser    E_L = eta I(phi) f_mono cos(theta_i) Omega T(R)^2 / R^2            (W/m^2)
//   passive  E_B = eta ((L_sun + L_sky + L_emit) T(R) + L_path) Omega,
//            L_sun = E_sun T_sun cos(theta_s) f(s, -d)
// (I: beam intensity, beam.hpp; eta: optics transmission; T, L_path: the in-band atmosphere;
// E_sun: the sun's in-band irradiance, a 5772 K blackbody at 1 au; L_sky and L_emit, the sky
// reflected and the surface's own emission, passive_background.hpp; a ray that meets no surface
// sees the sky's radiance above the horizon, the path radiance out to the maximum range below
// it; the path radiance in Beer-Lambert mode is (1 - T) B_filter(T_air)). Over a Lambertian plate
// this is the ladar range equation P = P_t rho A cos(theta) T^2 / (pi R^2) per unit beam.
// A detector gathers its n x n samples into returns (range bins c tau / 2 deep, each from its
// nearest sample: one return at the bin's signal-weighted mean range), adds the
// noise to each return's total E_L + E_B (Gaussian sigma2, or Poisson photon counts over the
// pulse width plus Gaussian sigma2), and detects a return whose measured total exceeds the
// threshold, giving it range R + N(0, sigma3^2). Where no surface is seen, noise alone can
// still cross the threshold: a false alarm at a uniform range within [near, max range].
// Every random number is counter-based, keyed by (seed, sensor, frame, pixel, return).

#include "core/counter_rng.hpp"
#include "geo/camera_config.hpp"
#include "ladar/ladar_config.hpp"
#include "ladar/beam.hpp"
#include "ladar/laser_surface.hpp"
#include "ladar/passive_background.hpp"
#include "radiometry/atmosphere.hpp"

#include <glm/vec3.hpp>

#include <cmath>
#include <optional>
#include <span>

namespace littoral::ladar {

// What the renderer's G-buffer gives for one sample.
struct SurfaceSample {
  double range_m = NAN;       // NaN: nothing within the sensor's range
  glm::dvec3 direction{0.0};  // unit, ENU, from the sensor
  glm::dvec3 normal{0.0, 0.0, 1.0};
  lcc::SurfaceBlend blend;  // the class (or the two splatted classes) and region variations
  double solid_angle_sr = 0.0;
};

struct SampleSignal {
  double range_m = NAN;   // NaN: no surface
  double laser_w_m2 = 0.0;
  double passive_w_m2 = 0.0;
  PassiveTerms passive{};  // passive_w_m2 by source
  int tag = -1;           // the caller's label of the sample; a return carries its dominant
                          // sample's (the one giving most of its laser signal)
};

// One detected return of a detector.
struct Echo {
  float range_m = NAN;        // measured, with noise
  float ideal_range_m = NAN;  // noise-free: the range bin's signal-weighted mean; NaN for a
                              // false alarm (no surface)
  float intensity_w_m2 = 0.0f;
  int number = 0;             // 1-based among the detector's detected returns, nearest first
  int tag = -1;               // the dominant sample's tag; -1 for a false alarm
};

struct DetectorReading {
  float range_m = NAN;      // the scene's chosen return (first, strongest or last), with noise
  float first_m = NAN;
  float strongest_m = NAN;
  float last_m = NAN;
  float intensity_w_m2 = 0.0f;  // measured total of the chosen return (or of the strongest
                                // candidate when nothing is detected); Gaussian noise can
                                // make it negative
  float passive_w_m2 = 0.0f;    // the noise-free passive background of the detector
  PassiveTerms passive;         // passive_w_m2 by source
  bool valid = false;
  int returns = 0;              // detected returns
  Echo chosen, first, strongest, last;  // with valid; the same return may fill several
};

// The per-frame state: where the sensor is and what lights the scene.
struct FrameGeometry {
  glm::dvec3 beam_axis_enu{0.0, 0.0, -1.0};
  double sensor_altitude_m = 0.0;  // above the ellipsoid
  glm::dvec3 sun_direction_enu{0.0, 0.0, 1.0};
};

// What sample() needs of a frame that stays the same from sample to sample, worked out once a
// frame (SignalModel::frame_light).
struct FrameLight {
  FrameGeometry geometry;
  radiometry::SunPath sun;    // the sun's path down to a surface
  double sky_daylight = 0.0;  // the sky's daylight (PassiveBackground::daylight_radiance) of
                              // the sun on level ground at sea level
};

inline constexpr std::uint64_t kLadarNoiseStream = 0x6c616461722d6e6fULL;  // "ladar-no"

class SignalModel {
 public:
  // The ladar `config` at a camera of `sensor`'s field of view and clip distances, under the
  // scene's `background` (the config's sky keys override it). Throws DataError for a broken
  // atmosphere table or sky map.
  SignalModel(const geo::CameraConfig& sensor, const LadarConfig& config,
              const lcc::MaterialTable& materials, const BackgroundConditions& background = {});

  const LadarConfig& config() const { return config_; }
  double peak_power_w() const { return peak_power_w_; }
  double beam_sigma_rad() const { return beam_sigma_rad_; }
  double range_resolution_m() const;
  double aperture_area_m2() const { return aperture_area_m2_; }
  double sun_band_irradiance_w_m2() const { return sun_w_m2_; }
  const LaserSurfaces& surfaces() const { return surfaces_; }
  const radiometry::SlantPath& atmosphere() const { return atmosphere_; }
  const PassiveBackground& background() const { return background_; }

  GaussianBeam beam(const glm::dvec3& axis_enu) const {
    return GaussianBeam(peak_power_w_, beam_sigma_rad_, axis_enu);
  }

  FrameLight frame_light(const FrameGeometry& frame) const;
  // `beam_w_sr`: the beam's intensity toward s.direction (a table of them is SampleOptics,
  // ladar_frame.hpp).
  SampleSignal sample(const SurfaceSample& s, double beam_w_sr, const FrameLight& light) const;
  SampleSignal sample(const SurfaceSample& s, const GaussianBeam& beam,
                      const FrameLight& light) const {
    return sample(s, beam.intensity_w_sr(s.direction), light);
  }
  SampleSignal sample(const SurfaceSample& s, const GaussianBeam& beam, const FrameGeometry& frame) const {
    return sample(s, beam, frame_light(frame));
  }

  // The return of a veil of puffs (render/puff_pass.hpp) covering `coverage` of a sample at
  // `range_m`, seen face on with diffuse `reflectance`: E_L = eta I(phi) (A rho / pi) Omega T^2 / R^2.
  // Its own passive radiance at the laser line is left out (the puffs are thin or cool there);
  // the surface behind it is dimmed by the caller: (1 - A)^2 its laser, (1 - A) its passive.
  SampleSignal veil_sample(double range_m, const glm::dvec3& direction, double reflectance,
                           double coverage, double solid_angle_sr, double beam_w_sr,
                           const FrameGeometry& frame) const;
  SampleSignal veil_sample(double range_m, const glm::dvec3& direction, double reflectance,
                           double coverage, double solid_angle_sr, const GaussianBeam& beam,
                           const FrameGeometry& frame) const {
    return veil_sample(range_m, direction, reflectance, coverage, solid_angle_sr,
                       beam.intensity_w_sr(direction), frame);
  }

  // `key` names the detector (its stream, a, b); the return index goes into key.c.
  DetectorReading detect(std::span<const SampleSignal> samples, const RandomKey& key) const;

  // The measured irradiance for a noise-free total `mean_w_m2`, with draw index base `draw`.
  double measure(double mean_w_m2, const RandomKey& key) const;

  // On axis, at normal incidence, a Lambertian plate of `reflectance` filling a pixel of
  // `pixel_solid_angle_sr` at the sensor's altitude: the range where the mean laser signal
  // falls to the threshold (nullopt: never within [near, max range]; max range if it is
  // above the threshold there).
  std::optional<double> detection_range_m(double reflectance, double pixel_solid_angle_sr,
                                          double sensor_altitude_m) const;

 private:
  LadarConfig config_;
  double near_m_, max_range_m_;
  double peak_power_w_, beam_sigma_rad_, aperture_area_m2_, sun_w_m2_, photon_energy_j_;
  // measure() given the first of draws.normal_pair(0), which detect() also uses for the range.
  double measure(double mean_w_m2, const RandomDraws& draws, double normal) const;

  LaserSurfaces surfaces_;
  radiometry::SlantPath atmosphere_;
  PassiveBackground background_;
};

// A Poisson deviate of mean `mean` >= 0 from the counter-based stream `key` (draws from
// `first_draw` on): inversion below a mean of 10, Hormann's transformed rejection (PTRS, 1993)
// above.
double random_poisson(double mean, const RandomKey& key, std::uint64_t first_draw);
double random_poisson(double mean, const RandomDraws& draws, std::uint64_t first_draw);

}  // namespace littoral::ladar
