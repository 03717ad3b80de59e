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

}  // namespace littoral::output
