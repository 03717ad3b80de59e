#pragma once
// A flash ladar at a sensor (signal_model.hpp): a Gaussian beam from the sensor position, a receiver
// of the sensor's pixels and field of view, the noise and detection model.

#include <filesystem>
#include <optional>

namespace littoral::ladar {

enum class LadarNoise { kGaussian, kPoisson };
enum class LadarReturn { kFirst, kStrongest, kLast };

struct LadarConfig {
  double wavelength_um = 1.064;
  double pulse_energy_mj = 10.0;
  double pulse_width_ns = 5.0;               // also the range gate: resolution c tau / 2
  std::optional<double> beam_sigma_deg;      // sigma1; default: fov_x / 6
  double beam_right_deg = 0.0;               // beam axis offset from the boresight, camera x
  double beam_up_deg = 0.0;                  // and camera y
  double aperture_m = 0.05;                  // receiver aperture diameter
  double optics_transmission = 1.0;
  double filter_width_nm = 1.0;              // receiver filter: passive background band
  double extinction_per_km = 0.1;            // Beer-Lambert at sea level (laser band)
  double scale_height_m = 1200.0;            // of the extinction (aerosol)
  std::optional<std::filesystem::path> atmosphere_table;  // CSV (radiometry/atmosphere.hpp)
  double default_reflectance = 0.3;          // Lambertian, where the terrain has no class
  // The passive background's sky (passive_background.hpp): the thermal sky's hemispherical
  // emissivity in the filter band (none: the [infrared] band's the line falls in), daylight's
  // diffuse-to-direct ratio on a level surface, or a latitude-longitude map of the sky's
  // in-band radiance that replaces both.
  std::optional<double> sky_emissivity;
  double sky_diffuse_ratio = 0.1;
  std::optional<std::filesystem::path> sky_map;
  LadarNoise noise = LadarNoise::kGaussian;
  double noise_sigma_w_m2 = 2.0e-8;          // sigma2: irradiance noise at the aperture
  double threshold_w_m2 = 1.0e-7;            // detection threshold on the total irradiance
  double range_sigma_m = 0.05;               // sigma3
  int subsamples = 1;                        // n x n G-buffer samples per detector
  LadarReturn range_return = LadarReturn::kFirst;
};

}  // namespace littoral::ladar
