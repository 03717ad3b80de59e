#include "output/range_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace littoral::output {

RangeStatistics range_statistics(std::span<const float> range_m) {
  RangeStatistics statistics;
  double sum = 0.0;
  statistics.min_m = std::numeric_limits<double>::max();
  statistics.max_m = 0.0;
  for (const float range : range_m) {
    if (std::isnan(range)) continue;
    ++statistics.valid_pixels;
    sum += range;
    statistics.min_m = std::min(statistics.min_m, static_cast<double>(range));
    statistics.max_m = std::max(statistics.max_m, static_cast<double>(range));
  }
  if (statistics.valid_pixels == 0) {
    statistics.min_m = 0.0;
  } else {
    statistics.mean_m = sum / static_cast<double>(statistics.valid_pixels);
  }
  return statistics;
}

RangeStatistics range_statistics(const FrameImages& images) {
  return range_statistics(images.range_m);
}

}  // namespace littoral::output
