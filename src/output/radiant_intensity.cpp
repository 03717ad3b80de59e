#include "output/radiant_intensity.hpp"

#include "core/check.hpp"

#include <fmt/format.h>

#include <cmath>

namespace littoral::output {

RadiantIntensity radiant_intensity(std::span<const float> radiance, std::span<const float> background,
                                   std::span<const float> range_m, std::span<const std::uint8_t> target,
                                   const geo::PinholeIntrinsics& intrinsics, std::span<const float> veil_range_m,
                                   std::array<double, 2> window_m) {
  const std::size_t pixels = static_cast<std::size_t>(intrinsics.width_px) * intrinsics.height_px;
  LITTORAL_CHECK(radiance.size() == pixels && background.size() == pixels && range_m.size() == pixels &&
                     target.size() == pixels,
                 "an image, its background, range and target mask of the sensor's size");
  LITTORAL_CHECK(veil_range_m.empty() || veil_range_m.size() == pixels, "a veil range per pixel");
  const double f = intrinsics.focal_length_px();
  const double cx = 0.5 * intrinsics.width_px, cy = 0.5 * intrinsics.height_px;
  RadiantIntensity out;
  for (std::size_t p = 0; p < pixels; ++p) {
    const bool veiled = !veil_range_m.empty() && veil_range_m[p] >= window_m[0] && veil_range_m[p] <= window_m[1];
    if (target[p] == 0 && !veiled) continue;
    const double range = target[p] == 0 ? veil_range_m[p] : range_m[p];
    if (!std::isfinite(range)) continue;
    const double u = (static_cast<double>(p % static_cast<std::size_t>(intrinsics.width_px)) + 0.5 - cx) / f;
    const double v = (static_cast<double>(p / static_cast<std::size_t>(intrinsics.width_px)) + 0.5 - cy) / f;
    const double cos_alpha = 1.0 / std::sqrt(1.0 + u * u + v * v);
    const double area = cos_alpha * cos_alpha * cos_alpha / (f * f) * range * range;
    out.puffs_contrast_w_sr += (radiance[p] - background[p]) * area;
    if (target[p] == 0) continue;
    out.intensity_w_sr += radiance[p] * area;
    out.contrast_w_sr += (radiance[p] - background[p]) * area;
    out.projected_area_m2 += area;
    ++out.pixels;
  }
  return out;
}

std::string polar_csv(std::span<const PolarSample> samples, const std::string& title, const std::string& unit) {
  std::string csv = "# " + title + "; intensity and contrast in " + unit + "\n" +
                    "azimuth_deg,elevation_deg,intensity_w_sr,contrast_w_sr,projected_area_m2,pixels,puffs_contrast_w_sr\n";
  for (const PolarSample& s : samples) {
    csv += fmt::format("{:.3f},{:.3f},{:.6g},{:.6g},{:.6g},{},{:.6g}\n", s.azimuth_deg, s.elevation_deg,
                       s.value.intensity_w_sr, s.value.contrast_w_sr, s.value.projected_area_m2, s.value.pixels,
                       s.value.puffs_contrast_w_sr);
  }
  return csv;
}

std::string polar_gnuplot(const std::string& csv, const std::string& polar_png, const std::string& surface_png,
                          const std::string& title, const std::string& unit, std::span<const double> elevations_deg) {
  std::string rings, curves;
  for (const double e : elevations_deg) {
    const std::string separator = curves.empty() ? "" : ", \\\n     ";
    curves += fmt::format("{}'{}' using (($2 == {:.3f}) ? 90 - $1 : 1/0):3 with linespoints title 'elevation {:g} deg'",
                          separator, csv, e, e);
    rings += fmt::format("{}'{}' using (($2 == {:.3f}) ? $3*cos($2)*sin($1) : 1/0):($3*cos($2)*cos($1)):($3*sin($2)):3 "
                         "with linespoints pointtype 7 pointsize 0.8 palette title 'elevation {:g} deg'",
                         separator, csv, e, e);
  }
  return fmt::format(
      "# The radiant intensity of {0} by direction (littoral polar): azimuth from the bow, clockwise.\n"
      "set datafile separator ','\n"
      "set terminal pngcairo size 720,720 noenhanced\n"
      "set output '{1}'\n"
      "set title '{0}'\n"
      "set polar\nset angles degrees\nset size square\nset grid polar 30\n"
      "set key outside bottom center\n"
      "set xlabel 'intensity ({3}); bow up, starboard right'\n"
      "unset border\nset xtics axis\nset ytics axis\n"
      "plot {4}\n"
      "set output '{2}'\n"
      "unset polar\nset key off\nset title '{0}: the intensity along each direction ({3}), colour the intensity'\n"
      "set xlabel 'starboard'\nset ylabel 'ahead'\nset zlabel 'up'\nset ticslevel 0\nset view 60, 30, 1, 1\n"
      "set view equal xyz\nset xtics auto\nset ytics auto\nset border\n"
      "splot {5}\n",
      title, polar_png, surface_png, unit, curves, rings);
}

}  // namespace littoral::output
