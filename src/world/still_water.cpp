#include "world/still_water.hpp"

#include <cmath>

namespace littoral::world {

StillWater::StillWater(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                       bool sea_beyond_data)
    : layout_(7, 1), store_(package, frame, layout_, clipmap::StoreLayer::kWater) {
  store_.set_sea_beyond_data(sea_beyond_data);
}

double StillWater::depth_m(double x_m, double y_m) const {
  const double cell = store_.cell_size_m(0);
  const auto node_x = static_cast<std::int64_t>(std::llround((x_m - store_.lattice_offset_m()) / cell));
  const auto node_y = static_cast<std::int64_t>(std::llround((y_m - store_.lattice_offset_m()) / cell));
  const std::uint64_t key = (static_cast<std::uint64_t>(node_x) << 32) ^ static_cast<std::uint32_t>(node_y);
  const std::lock_guard lock(mutex_);
  auto found = depths_.find(key);
  if (found == depths_.end()) {
    const float depth = store_.texel_at(0, node_x, node_y)[3];
    found = depths_.emplace(key, std::isnan(depth) ? 0.0f : depth).first;
  }
  return found->second;
}

}  // namespace littoral::world
