#pragma once
// The land cover's splat at one G-buffer pixel (shaders/reference_terrain.frag writes it): the
// pixel's primary class (the surface attachment's class code), the second class blended into
// it and that class's weight, and both classes' region variations v in [-1, 1]
// (lcc/region_texture.hpp). Surfaces without land cover (sea, boats, sky) have one class and no
// variation. Boats' parts (codes from kFirstExtraMaterial, vessel/appearance.hpp) carry their
// own surface temperature (K) in the variation's channel instead. Plain C++, header only.

#include "lcc/material_table.hpp"

#include <cmath>
#include <cstddef>
#include <span>

namespace littoral::lcc {

struct SurfaceBlend {
  int primary = 255;
  int second = 255;          // 255: none
  double weight = 0.0;       // of the second class, in [0, 0.5]
  double variation = 0.0;    // primary's region variation
  double second_variation = 0.0;
  double temperature_k = 0.0;  // > 0: the surface's own temperature, not its class's model
};

// Pixel p of a G-buffer (4 floats a pixel in each span); an empty `blend`: the primary alone.
inline SurfaceBlend surface_blend(std::span<const float> surface, std::span<const float> blend,
                                  std::size_t p) {
  SurfaceBlend b;
  b.primary = static_cast<int>(std::lround(surface[4 * p + 3]));
  if (blend.empty()) return b;
  if (b.primary >= kFirstExtraMaterial) {
    b.temperature_k = blend[4 * p + 2];
    return b;
  }
  b.second = static_cast<int>(std::lround(blend[4 * p]));
  b.weight = b.second == 255 ? 0.0 : static_cast<double>(blend[4 * p + 1]);
  b.variation = blend[4 * p + 2];
  b.second_variation = blend[4 * p + 3];
  return b;
}

}  // namespace littoral::lcc
