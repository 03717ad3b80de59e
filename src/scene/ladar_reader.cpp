#include "scene/detail/ladar_reader.hpp"

#include <array>
#include <string>
#include <string_view>

namespace littoral::detail {
namespace {

constexpr std::array<std::string_view, 2> kNoiseNames{"gaussian", "poisson"};
constexpr std::array<std::string_view, 3> kReturnNames{"first", "strongest", "last"};

}  // namespace

LadarConfig read_ladar(TomlTableReader& table, const std::filesystem::path& scene_dir,
                       double fov_x_deg) {
  LadarConfig ladar;
  ladar.wavelength_um = table.number_or("wavelength_um", 1.064, {0.4, 12.0, "micrometres"});
  ladar.pulse_energy_mj =
      table.number_or("pulse_energy_mj", 10.0, {0.0, 1.0e4, "millijoules", true, false});
  ladar.pulse_width_ns =
      table.number_or("pulse_width_ns", 5.0, {0.0, 1.0e6, "nanoseconds", true, false});
  ladar.beam_sigma_deg =
      table.optional_number("beam_sigma_deg", {0.0, 60.0, "degrees", true, false});
  ladar.beam_right_deg = table.number_or("beam_right_deg", 0.0, {-45.0, 45.0, "degrees"});
  ladar.beam_up_deg = table.number_or("beam_up_deg", 0.0, {-45.0, 45.0, "degrees"});
  ladar.aperture_m = table.number_or("aperture_m", 0.05, {0.0, 10.0, "metres", true, false});
  ladar.optics_transmission =
      table.number_or("optics_transmission", 1.0, {0.0, 1.0, "", true, false});
  ladar.filter_width_nm =
      table.number_or("filter_width_nm", 1.0, {0.0, 1000.0, "nanometres", true, false});
  ladar.extinction_per_km = table.number_or("extinction_per_km", 0.1, {0.0, 100.0, "per km"});
  ladar.scale_height_m =
      table.number_or("scale_height_m", 1200.0, {0.0, 1.0e5, "metres", true, false});
  if (table.has("atmosphere_table")) {
    ladar.atmosphere_table = existing_file(
        table, "atmosphere_table", "a CSV atmosphere table (docs/scene-file.md)", scene_dir);
  }
  ladar.default_reflectance = table.number_or("default_reflectance", 0.3, {0.0, 1.0, ""});
  ladar.sky_emissivity = table.optional_number("sky_emissivity", {0.0, 1.0, ""});
  ladar.sky_diffuse_ratio = table.number_or("sky_diffuse_ratio", 0.1, {0.0, 10.0, ""});
  if (table.has("sky_map")) {
    ladar.sky_map = existing_file(
        table, "sky_map", "a latitude-longitude image of the sky's in-band radiance", scene_dir);
  }
  ladar.noise = static_cast<LadarNoise>(table.choice("noise", kNoiseNames, 0));
  ladar.noise_sigma_w_m2 = table.number_or("noise_sigma_w_m2", 2.0e-8, {0.0, 1.0e6, "W/m^2"});
  ladar.threshold_w_m2 = table.number_or("threshold_w_m2", 1.0e-7, {0.0, 1.0e6, "W/m^2"});
  ladar.range_sigma_m = table.number_or("range_sigma_m", 0.05, {0.0, 1.0e4, "metres"});
  ladar.subsamples = static_cast<int>(table.integer_or("subsamples", 1, 1, 8));
  ladar.range_return = static_cast<LadarReturn>(table.choice("range_return", kReturnNames, 0));
  if (ladar.beam_sigma_deg && *ladar.beam_sigma_deg > fov_x_deg) {
    table.fail_value("beam_sigma_deg", "a width no larger than the sensor's fov_x_deg = " +
                                           std::to_string(fov_x_deg));
  }
  table.finish();
  return ladar;
}

}  // namespace littoral::detail
