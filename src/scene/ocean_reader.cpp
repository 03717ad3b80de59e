#include "scene/detail/ocean_reader.hpp"

#include <string>

namespace littoral::detail {

OceanSceneConfig read_ocean(TomlTableReader& table) {
  OceanSceneConfig ocean;
  ocean.spectrum = static_cast<OceanSpectrum>(table.choice("spectrum", kOceanSpectrumNames, 0));
  ocean.wind_speed_mps = table.number_or("wind_speed_mps", 8.0, {0.0, 60.0, "m/s"});
  ocean.wind_from_deg =
      table.number_or("wind_from_deg", 270.0, {0.0, 360.0, "degrees", false, true});
  ocean.fetch_km = table.number_or("fetch_km", 100.0, {0.1, 1.0e4, "km"});
  ocean.gamma = table.number_or("gamma", 3.3, {1.0, 10.0, ""});
  ocean.spreading = table.number_or("spreading", 8.0, {0.5, 100.0, ""});
  ocean.phillips_amplitude =
      table.number_or("phillips_amplitude", 1.0e-3, {0.0, 1.0, "", true, false});
  ocean.fft_size = static_cast<int>(table.integer_or("fft_size", 256, 64, 1024));
  if ((ocean.fft_size & (ocean.fft_size - 1)) != 0) {
    table.fail_value("fft_size", "a power of two from 64 to 1024");
  }
  ocean.cascades = static_cast<int>(table.integer_or("cascades", 2, 1, 4));
  ocean.first_patch_m = table.optional_number("first_patch_m", {1.0, 1.0e5, "metres"});
  ocean.choppiness = table.number_or("choppiness", 1.0, {0.0, 3.0, ""});
  if (auto bands = table.optional_number_array("depth_bands_m", {0.1, 1000.0, "metres"}, 6)) {
    ocean.depth_bands_m = *bands;
  }
  ocean.breaking_ratio = table.number_or("breaking_ratio", 0.55, {0.05, 2.0, ""});
  ocean.foam = table.boolean_or("foam", true);
  ocean.finest_cell_m =
      table.number_or("finest_cell_m", 1.0, {0.05, 1000.0, "metres"});
  ocean.sea_beyond_data = table.boolean_or("sea_beyond_data", true);
  table.finish();
  return ocean;
}

}  // namespace littoral::detail
