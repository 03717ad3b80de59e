#pragma once
// A target's radiant intensity from one pinhole image (docs/design.md, "Radiant-intensity polar
// plots"): pixel p subtends Omega_p = cos^3(alpha) / f^2 at the sensor (alpha off the optical axis,
// f the focal length in pixels) and, at range r_p, the area Omega_p r_p^2 across its line of sight,
// so over the target's pixels
//   I = sum L_p Omega_p r_p^2,   Delta I = sum (L_p - L_bg,p) Omega_p r_p^2,   A = sum Omega_p r_p^2
// (W/sr for radiance in W m^-2 sr^-1): the intensity, the contrast against the background the
// same view shows without the target, and the projected area. Of a target far against its size,
// uniform radiance L gives I = L A. The contrast with puffs adds the pixels of the puffs in front
// of anything within a range window around the target (its plume, its spray) at the puffs' range:
// the target with the plume it makes. Plain C++.

#include "geo/camera_config.hpp"
#include "geo/sensor_pose.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace littoral::output {

struct RadiantIntensity {
  double intensity_w_sr = 0.0;
  double contrast_w_sr = 0.0;
  double projected_area_m2 = 0.0;
  std::size_t pixels = 0;
  double puffs_contrast_w_sr = 0.0;  // the contrast, plus the puffs' within the window
};

// `radiance`, `background` and `range_m` per pixel (rows from the top); `target` nonzero on the
// target's pixels; `veil_range_m` the puffs' range (NaN or empty: none), counted between
// `window_m[0]` and `window_m[1]`. The image is the pinhole `intrinsics` (no distortion).
RadiantIntensity radiant_intensity(std::span<const float> radiance, std::span<const float> background,
                                   std::span<const float> range_m, std::span<const std::uint8_t> target,
                                   const geo::PinholeIntrinsics& intrinsics,
                                   std::span<const float> veil_range_m = {}, std::array<double, 2> window_m = {0.0, 0.0});

// One direction of a polar plot: azimuth from the bow clockwise seen from above (90: starboard
// beam), elevation above the horizontal.
struct PolarSample {
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  RadiantIntensity value;
};

// The samples as CSV: azimuth_deg, elevation_deg, intensity_w_sr, contrast_w_sr,
// projected_area_m2, pixels, puffs_contrast_w_sr; `unit` names the intensity's unit in the header
// comment.
std::string polar_csv(std::span<const PolarSample> samples, const std::string& title, const std::string& unit);

// A gnuplot script drawing `csv` as a 2D polar plot of the intensity per elevation into
// `polar_png` and a 3D surface (the intensity along each direction) into `surface_png`.
std::string polar_gnuplot(const std::string& csv, const std::string& polar_png, const std::string& surface_png,
                          const std::string& title, const std::string& unit, std::span<const double> elevations_deg);

}  // namespace littoral::output
