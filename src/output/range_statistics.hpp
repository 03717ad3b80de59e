#pragma once
// The valid pixels of a range image and their extent (sidecars, previews' colour scales).

#include "output/frame_images.hpp"

#include <span>

namespace littoral::output {

struct RangeStatistics {
  std::size_t valid_pixels = 0;
  double min_m = 0.0;
  double max_m = 0.0;
  double mean_m = 0.0;
};

RangeStatistics range_statistics(const FrameImages& images);
RangeStatistics range_statistics(std::span<const float> range_m);  // NaN: no return

}  // namespace littoral::output
