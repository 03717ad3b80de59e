#pragma once
// The infrared images' atmosphere and sky (infrared.hpp): air temperature, the procedural sky's
// emissivity and Beer-Lambert extinction per band, or tables and sky maps that replace them.
// Plain data.

#include <optional>
#include <string>

namespace littoral::lcc {

struct InfraredConfig {
  double air_temperature_k = 288.15;
  double sky_emissivity_mwir = 0.55;   // downwelling sky radiance / B_band(T_air)
  double sky_emissivity_lwir = 0.75;
  double extinction_mwir_per_km = 0.25;  // Beer-Lambert at sea level
  double extinction_lwir_per_km = 0.15;
  // Tables of transmission and path radiance over sensor altitude, target altitude and slant
  // range (radiometry/atmosphere.hpp) that replace Beer-Lambert in a band; absolute paths.
  std::optional<std::string> atmosphere_table_mwir;
  std::optional<std::string> atmosphere_table_lwir;
  // Latitude-longitude images of the sky's in-band radiance (radiometry/sky_map.hpp) that
  // replace the procedural clear sky (and sky_emissivity) in a band; absolute paths.
  std::optional<std::string> sky_map_mwir;
  std::optional<std::string> sky_map_lwir;
};

}  // namespace littoral::lcc
