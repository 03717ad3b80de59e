#pragma once
// Colour coding of range images: the "jet" ramp (blue near, red far) that ladar range figures
// use, black where there is no return.

#include <array>

namespace littoral::output {

// t in [0, 1] (clamped) -> RGB in [0, 1].
std::array<float, 3> jet(double t);

// Linear [0, 1] (clamped) -> sRGB-encoded (IEC 61966-2-1).
float srgb_encode(float linear);

}  // namespace littoral::output
