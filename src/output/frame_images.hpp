#pragma once
// The images of one sensor frame, as the renderer reads them back: row 0 is the top row.

#include <cstddef>
#include <vector>

namespace littoral::output {

struct FrameImages {
  int width = 0;
  int height = 0;
  std::vector<float> range_m;     // sensor-to-surface distance, metres; NaN where nothing is seen
  std::vector<float> visual_rgb;  // linear RGB, relative radiance (1 = white Lambertian under a
                                  // zenith sun); empty when the scene asks for no visual image

  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
  bool has_range() const { return !range_m.empty(); }
  bool has_visual() const { return !visual_rgb.empty(); }
};

struct RangeStatistics {
  std::size_t valid_pixels = 0;
  double min_m = 0.0;
  double max_m = 0.0;
  double mean_m = 0.0;
};

}  // namespace littoral::output
