#pragma once
// What a frame says about its flash ladar: every parameter as configured, what the model
// derives from them (peak power, beam width and intensity, range resolution, the sun's in-band
// irradiance, the detection range of a reference target) and the frame's detection statistics:
// deterministic, like the rest of the frame's record (timings go elsewhere). Plain C++; the
// sidecar writes it (world/sidecar.hpp).

#include "geo/sensor_pose.hpp"
#include "ladar/ladar_images.hpp"
#include "ladar/signal_model.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <optional>

namespace littoral::ladar {

struct LadarTimings {
  double gbuffer_ms = 0.0;  // the extra G-buffer draw of subsampled ladars (0 otherwise)
  double signal_ms = 0.0;   // signal model, noise and detection
  double total_ms = 0.0;
};

// The on-axis detection range of a Lambertian plate of `reflectance` at normal incidence
// filling the centre pixel (solid angle 1 / f^2), from the sensor's altitude.
std::optional<double> reference_detection_range_m(const SignalModel& model,
                                                  const geo::PinholeIntrinsics& detector,
                                                  double sensor_altitude_m,
                                                  double reflectance = 0.3);

struct LadarSummary {
  LadarConfig config;
  // Derived by the model.
  double beam_sigma_rad = 0.0;
  double peak_power_w = 0.0;
  double on_axis_intensity_w_sr = 0.0;
  glm::dvec3 beam_axis_enu{0.0, 0.0, -1.0};
  double range_resolution_m = 0.0;
  double aperture_area_m2 = 0.0;
  double sun_band_irradiance_w_m2 = 0.0;
  std::optional<double> detection_range_m_30pct_lambertian;
  // The frame's statistics.
  std::size_t detected_pixels = 0;
  double detected_fraction = 0.0;
  double mean_intensity_w_m2 = 0.0;
  double mean_passive_w_m2 = 0.0;
  PassiveTerms mean_passive;  // by source: sun, sky, emission, path
  // Derived: the air's radiance in the filter band, the sky's irradiance on a level surface.
  double air_band_radiance_w_m2_sr = 0.0;
  double sky_irradiance_level_w_m2 = 0.0;
};

LadarSummary ladar_summary(const SignalModel& model, const geo::PinholeIntrinsics& detector,
                           const FrameGeometry& frame, const LadarImages& images);

}  // namespace littoral::ladar
