#include "output/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace littoral::output {

std::array<float, 3> jet(double t) {
  const double x = std::clamp(t, 0.0, 1.0);
  auto channel = [x](double centre) {
    return static_cast<float>(std::clamp(1.5 - std::abs(4.0 * x - centre), 0.0, 1.0));
  };
  return {channel(3.0), channel(2.0), channel(1.0)};
}

float srgb_encode(float linear) {
  const float x = std::clamp(linear, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

}  // namespace littoral::output
