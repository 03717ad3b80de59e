#pragma once
// The sensor modes' spectral bands: visual, MWIR (3-5 um), LWIR (8-12 um) and the laser band
// (a configurable line, e.g. 1.064 or 1.55 um, with the receiver's filter width).

#include <string>
#include <string_view>

namespace littoral::radiometry {

enum class BandKind { kVisual, kMwir, kLwir, kLaser };

struct SpectralBand {
  BandKind kind = BandKind::kVisual;
  double lo_m = 0.0;
  double hi_m = 0.0;
  double centre_m() const { return 0.5 * (lo_m + hi_m); }
  std::string name() const;  // e.g. "lwir 8-12 um", "laser 1.064 um"
};

SpectralBand visual_band();  // 0.4-0.7 um
SpectralBand mwir_band();    // 3-5 um
SpectralBand lwir_band();    // 8-12 um
// A laser line of `wavelength_m` seen through a filter `filter_width_m` wide (default 1 nm).
SpectralBand laser_band(double wavelength_m, double filter_width_m = 1e-9);

std::string_view to_string(BandKind kind);

}  // namespace littoral::radiometry
