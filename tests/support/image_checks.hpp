#pragma once
// Checks on rendered range images shared by the render tests.

#include "output/frame_images.hpp"

#include <cmath>
#include <cstddef>

namespace littoral::test {

// Background seen through the terrain: a pixel without range that has terrain above and below
// it in its column.
inline std::size_t see_through_pixels(const output::FrameImages& images) {
  std::size_t count = 0;
  for (int column = 0; column < images.width; ++column) {
    int first = -1, last = -1;
    for (int row = 0; row < images.height; ++row) {
      if (!std::isnan(images.range_m[static_cast<std::size_t>(row) * images.width + column])) {
        if (first < 0) first = row;
        last = row;
      }
    }
    for (int row = first + 1; first >= 0 && row < last; ++row) {
      count += std::isnan(images.range_m[static_cast<std::size_t>(row) * images.width + column]);
    }
  }
  return count;
}

}  // namespace littoral::test
