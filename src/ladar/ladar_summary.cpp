#include "ladar/ladar_summary.hpp"

#include <algorithm>

namespace littoral::ladar {

std::optional<double> reference_detection_range_m(const SignalModel& model,
                                                  const geo::PinholeIntrinsics& detector,
                                                  double sensor_altitude_m, double reflectance) {
  const double f = detector.focal_length_px();
  return model.detection_range_m(reflectance, 1.0 / (f * f), sensor_altitude_m);
}

LadarSummary ladar_summary(const SignalModel& model, const geo::PinholeIntrinsics& detector,
                           const FrameGeometry& frame, const LadarImages& images) {
  LadarSummary s;
  s.config = model.config();
  s.beam_sigma_rad = model.beam_sigma_rad();
  s.peak_power_w = model.peak_power_w();
  s.on_axis_intensity_w_sr = model.beam(frame.beam_axis_enu).on_axis_intensity_w_sr();
  s.beam_axis_enu = frame.beam_axis_enu;
  s.range_resolution_m = model.range_resolution_m();
  s.aperture_area_m2 = model.aperture_area_m2();
  s.sun_band_irradiance_w_m2 = model.sun_band_irradiance_w_m2();
  s.detection_range_m_30pct_lambertian =
      reference_detection_range_m(model, detector, frame.sensor_altitude_m);
  double intensity = 0.0, passive = 0.0;
  for (std::size_t p = 0; p < images.valid.size(); ++p) {
    s.detected_pixels += images.valid[p] > 0.5f;
    intensity += images.intensity[p];
    passive += images.passive[p];
  }
  const double pixels = std::max<double>(1.0, static_cast<double>(images.valid.size()));
  s.detected_fraction = static_cast<double>(s.detected_pixels) / pixels;
  s.mean_intensity_w_m2 = intensity / pixels;
  s.mean_passive_w_m2 = passive / pixels;
  const PassiveTerms& sum = images.passive_sum;
  s.mean_passive = {sum.sun / pixels, sum.sky / pixels, sum.emission / pixels, sum.path / pixels};
  s.air_band_radiance_w_m2_sr = model.background().air_radiance();
  s.sky_irradiance_level_w_m2 = model.background().sky_irradiance(glm::dvec3(0.0, 0.0, 1.0));
  return s;
}

}  // namespace littoral::ladar
