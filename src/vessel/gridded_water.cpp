#include "vessel/gridded_water.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <cmath>

namespace littoral::vessel {

GriddedWater::GriddedWater(const WaterSurface& source, double x0_m, double y0_m, double x1_m,
                           double y1_m, double spacing_m)
    : source_(&source), x0_(x0_m), y0_(y0_m), spacing_(spacing_m) {
  LITTORAL_CHECK(spacing_m > 0.0 && x1_m >= x0_m && y1_m >= y0_m, "a grid over a box");
  nx_ = static_cast<int>(std::ceil((x1_m - x0_m) / spacing_m)) + 1;
  ny_ = static_cast<int>(std::ceil((y1_m - y0_m) / spacing_m)) + 1;
  nodes_.reserve(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) nodes_.push_back(source.at(x0_ + i * spacing_, y0_ + j * spacing_));
  }
}

WaterState GriddedWater::at(double x_m, double y_m) const {
  const double u = (x_m - x0_) / spacing_, v = (y_m - y0_) / spacing_;
  if (!(u >= 0.0 && v >= 0.0 && u <= nx_ - 1 && v <= ny_ - 1)) return source_->at(x_m, y_m);
  const int i = std::min(static_cast<int>(u), std::max(nx_ - 2, 0));
  const int j = std::min(static_cast<int>(v), std::max(ny_ - 2, 0));
  const double fx = nx_ > 1 ? u - i : 0.0, fy = ny_ > 1 ? v - j : 0.0;
  const auto node = [&](int di, int dj) -> const WaterState& {
    const int ii = std::min(i + di, nx_ - 1), jj = std::min(j + dj, ny_ - 1);
    return nodes_[static_cast<std::size_t>(jj) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ii)];
  };
  const WaterState &a = node(0, 0), &b = node(1, 0), &c = node(0, 1), &d = node(1, 1);
  const double w00 = (1.0 - fx) * (1.0 - fy), w10 = fx * (1.0 - fy), w01 = (1.0 - fx) * fy, w11 = fx * fy;
  return {w00 * a.height_m + w10 * b.height_m + w01 * c.height_m + w11 * d.height_m,
          w00 * a.velocity + w10 * b.velocity + w01 * c.velocity + w11 * d.velocity};
}

}  // namespace littoral::vessel
