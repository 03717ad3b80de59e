#include "radiometry/band.hpp"

#include "core/check.hpp"

#include <cstdio>

namespace littoral::radiometry {

std::string_view to_string(BandKind kind) {
  switch (kind) {
    case BandKind::kVisual: return "visual";
    case BandKind::kMwir: return "mwir";
    case BandKind::kLwir: return "lwir";
    case BandKind::kLaser: return "laser";
  }
  return "?";
}

std::string SpectralBand::name() const {
  char text[64];
  if (kind == BandKind::kLaser) {
    std::snprintf(text, sizeof text, "laser %.4g um", centre_m() * 1e6);
  } else {
    std::snprintf(text, sizeof text, "%s %.3g-%.3g um", std::string(to_string(kind)).c_str(),
                  lo_m * 1e6, hi_m * 1e6);
  }
  return text;
}

SpectralBand visual_band() { return {BandKind::kVisual, 0.4e-6, 0.7e-6}; }
SpectralBand mwir_band() { return {BandKind::kMwir, 3.0e-6, 5.0e-6}; }
SpectralBand lwir_band() { return {BandKind::kLwir, 8.0e-6, 12.0e-6}; }

SpectralBand laser_band(double wavelength_m, double filter_width_m) {
  LITTORAL_CHECK(wavelength_m > 0.0 && filter_width_m > 0.0 && filter_width_m < wavelength_m,
                 "a positive laser wavelength and a narrower filter");
  return {BandKind::kLaser, wavelength_m - 0.5 * filter_width_m, wavelength_m + 0.5 * filter_width_m};
}

}  // namespace littoral::radiometry
