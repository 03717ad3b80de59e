#pragma once
// The images of one sensor frame, as the renderer reads them back: row 0 is the top row.

#include "ladar/ladar_images.hpp"

#include <cstddef>
#include <vector>

namespace littoral::output {

struct FrameImages {
  int width = 0;
  int height = 0;
  std::vector<float> range_m;     // sensor-to-surface distance, metres; NaN where nothing is seen
  std::vector<float> visual_rgb;  // linear RGB, relative radiance (1 = white Lambertian under a
                                  // zenith sun); empty when the scene asks for no visual image
  std::vector<float> surface;     // G-buffer: 4 per pixel, unit normal (ENU) and class code;
                                  // only when a pass asks for it
  std::vector<float> blend;       // with surface, 4 per pixel: second class code (255: none),
                                  // its weight, the two classes' region variations
                                  // (lcc/surface_blend.hpp)
  std::vector<float> veil;        // with a puffs pass and a G-buffer, 4 per pixel: the puffs'
                                  // MWIR and LWIR sources (W m^-2 sr^-1) and laser reflectance,
                                  // premultiplied, and their coverage (render/puff_pass.hpp)
  std::vector<float> veil_range_m;  // with veil: the puffs' coverage-weighted range; NaN: none
  ladar::LadarImages ladar;       // empty for a passive sensor
  std::vector<float> mwir;        // in-band radiance, W m^-2 sr^-1 (3-5 um); when asked
  std::vector<float> lwir;        // (8-12 um)

  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
  bool has_range() const { return !range_m.empty(); }
  bool has_visual() const { return !visual_rgb.empty(); }
  bool has_ladar() const { return !ladar.empty(); }
  bool has_mwir() const { return !mwir.empty(); }
  bool has_lwir() const { return !lwir.empty(); }
};

}  // namespace littoral::output
