#include "terrain/dem_grid.hpp"

#include <algorithm>
#include <limits>

namespace littoral::terrain {

double DemGrid::sample_bilinear(double x_m, double y_m) const {
  const double u = (x_m - x_min_m) / spacing_m - 0.5;  // column coordinate of node centres
  const double v = (y_max_m - y_m) / spacing_m - 0.5;  // row coordinate
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(u >= 0.0 && v >= 0.0 && u <= width - 1 && v <= height - 1)) return nan;
  const int c0 = std::min(static_cast<int>(u), std::max(width - 2, 0));
  const int r0 = std::min(static_cast<int>(v), std::max(height - 2, 0));
  const int c1 = std::min(c0 + 1, width - 1);
  const int r1 = std::min(r0 + 1, height - 1);
  const double fu = u - c0, fv = v - r0;
  const double top = (1.0 - fu) * at(c0, r0) + fu * at(c1, r0);
  const double bottom = (1.0 - fu) * at(c0, r1) + fu * at(c1, r1);
  return (1.0 - fv) * top + fv * bottom;  // NaN propagates from any node without data
}

std::size_t DemGrid::count_with_data() const {
  return static_cast<std::size_t>(std::count_if(heights_m.begin(), heights_m.end(),
                                                [](float h) { return !std::isnan(h); }));
}

}  // namespace littoral::terrain
