#include "ladar/ladar_record.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::ladar {
namespace {

const char* noise_name(LadarNoise noise) {
  return noise == LadarNoise::kPoisson ? "poisson" : "gaussian";
}

const char* return_name(LadarReturn chosen) {
  switch (chosen) {
    case LadarReturn::kFirst: return "first";
    case LadarReturn::kStrongest: return "strongest";
    case LadarReturn::kLast: return "last";
  }
  return "?";
}

nlohmann::json config_json(const LadarConfig& c, double sigma_rad) {
  nlohmann::json j = {{"wavelength_um", c.wavelength_um},
                      {"pulse_energy_mj", c.pulse_energy_mj},
                      {"pulse_width_ns", c.pulse_width_ns},
                      {"beam_sigma_deg", sigma_rad * 180.0 / std::numbers::pi},
                      {"beam_right_deg", c.beam_right_deg},
                      {"beam_up_deg", c.beam_up_deg},
                      {"aperture_m", c.aperture_m},
                      {"optics_transmission", c.optics_transmission},
                      {"filter_width_nm", c.filter_width_nm},
                      {"default_reflectance", c.default_reflectance},
                      {"noise", noise_name(c.noise)},
                      {"noise_sigma_w_m2", c.noise_sigma_w_m2},
                      {"threshold_w_m2", c.threshold_w_m2},
                      {"range_sigma_m", c.range_sigma_m},
                      {"subsamples", c.subsamples},
                      {"range_return", return_name(c.range_return)}};
  if (c.atmosphere_table) {
    j["atmosphere_table"] = c.atmosphere_table->string();
  } else {
    j["extinction_per_km"] = c.extinction_per_km;
    j["scale_height_m"] = c.scale_height_m;
  }
  return j;
}

}  // namespace

std::optional<double> reference_detection_range_m(const SignalModel& model,
                                                  const geo::PinholeIntrinsics& detector,
                                                  double sensor_altitude_m, double reflectance) {
  const double f = detector.focal_length_px();
  return model.detection_range_m(reflectance, 1.0 / (f * f), sensor_altitude_m);
}

nlohmann::json ladar_record(const SignalModel& model, const geo::PinholeIntrinsics& detector,
                            const FrameGeometry& frame, const LadarImages& images) {
  std::size_t detected = 0;
  double intensity = 0.0, passive = 0.0;
  for (std::size_t p = 0; p < images.valid.size(); ++p) {
    detected += images.valid[p] > 0.5f;
    intensity += images.intensity[p];
    passive += images.passive[p];
  }
  const double pixels = std::max<double>(1.0, static_cast<double>(images.valid.size()));
  const auto range = reference_detection_range_m(model, detector, frame.sensor_altitude_m);
  const glm::dvec3& axis = frame.beam_axis_enu;
  return {
      {"parameters", config_json(model.config(), model.beam_sigma_rad())},
      {"derived",
       {{"peak_power_w", model.peak_power_w()},
        {"beam_sigma_rad", model.beam_sigma_rad()},
        {"on_axis_intensity_w_sr", model.beam(axis).on_axis_intensity_w_sr()},
        {"beam_axis_enu", {axis.x, axis.y, axis.z}},
        {"range_resolution_m", model.range_resolution_m()},
        {"aperture_area_m2", model.aperture_area_m2()},
        {"sun_band_irradiance_w_m2", model.sun_band_irradiance_w_m2()},
        {"detection_range_m_30pct_lambertian", range ? nlohmann::json(*range) : nlohmann::json()}}},
      {"statistics",
       {{"detected_pixels", detected},
        {"detected_fraction", static_cast<double>(detected) / pixels},
        {"mean_intensity_w_m2", intensity / pixels},
        {"mean_passive_w_m2", passive / pixels}}},
  };
}

}  // namespace littoral::ladar
