#include "output/lens_remap.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <cmath>

namespace littoral::output {
namespace {

void copy_pixels(const std::vector<float>& from, std::vector<float>& to, std::size_t channels,
                 const std::vector<std::size_t>& source) {
  if (from.empty()) return;
  to.resize(source.size() * channels);
  for (std::size_t p = 0; p < source.size(); ++p) {
    std::copy_n(from.begin() + static_cast<std::ptrdiff_t>(source[p] * channels), channels,
                to.begin() + static_cast<std::ptrdiff_t>(p * channels));
  }
}

}  // namespace

FrameImages remap_through_lens(const FrameImages& base_images, const geo::PinholeIntrinsics& base,
                               const geo::PinholeIntrinsics& lens) {
  LITTORAL_CHECK(base_images.width == base.width_px && base_images.height == base.height_px,
                 "base images of the base's size");
  const double f = lens.focal_length_px(), f_base = base.focal_length_px();
  std::vector<std::size_t> source(static_cast<std::size_t>(lens.width_px) * lens.height_px);
  for (int row = 0; row < lens.height_px; ++row) {
    for (int column = 0; column < lens.width_px; ++column) {
      const glm::dvec2 distorted((column + 0.5 - 0.5 * lens.width_px) / f, (row + 0.5 - 0.5 * lens.height_px) / f);
      const glm::dvec2 p = geo::undistort(lens.distortion, distorted).value_or(distorted);
      const int u = std::clamp(static_cast<int>(std::floor(0.5 * base.width_px + f_base * p.x)), 0, base.width_px - 1);
      const int v = std::clamp(static_cast<int>(std::floor(0.5 * base.height_px + f_base * p.y)), 0, base.height_px - 1);
      source[static_cast<std::size_t>(row) * lens.width_px + column] = static_cast<std::size_t>(v) * base.width_px + u;
    }
  }
  FrameImages images;
  images.width = lens.width_px;
  images.height = lens.height_px;
  copy_pixels(base_images.range_m, images.range_m, 1, source);
  copy_pixels(base_images.visual_rgb, images.visual_rgb, 3, source);
  copy_pixels(base_images.surface, images.surface, 4, source);
  copy_pixels(base_images.blend, images.blend, 4, source);
  copy_pixels(base_images.veil, images.veil, 4, source);
  copy_pixels(base_images.veil_range_m, images.veil_range_m, 1, source);
  copy_pixels(base_images.mwir, images.mwir, 1, source);
  copy_pixels(base_images.lwir, images.lwir, 1, source);
  return images;
}

}  // namespace littoral::output
