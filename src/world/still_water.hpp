#pragma once
// The still water of a terrain package, as the drawn sea has it: the sea level (the package's
// datum zero: the EGM96 geoid, or the ellipsoid) and the depth under it at the package's
// resolution (clipmap/level_store.hpp's water layer: the still water above the bilinear terrain
// at the nearest lattice vertex; 0 where it is not sea, clipmap::kDeepWater_m beyond the
// terrain). Boats feel this depth and the water pass draws it; GL-free.

#include "clipmap/layout.hpp"
#include "clipmap/level_store.hpp"

#include <cstdint>
#include <mutex>
#include <unordered_map>

namespace littoral::world {

class StillWater {
 public:
  // `package` and `frame` must outlive this; `sea_beyond_data` as the water pass's.
  StillWater(const package::TerrainPackage& package, const geo::SceneFrame& frame,
             bool sea_beyond_data);

  // Height of the sea level above the ellipsoid at a scene-frame point.
  double sea_level_m(double x_m, double y_m) const { return store_.sea_level_m(x_m, y_m); }
  // The still water's depth (m) at a scene-frame point, read from the package once per vertex
  // and kept.
  double depth_m(double x_m, double y_m) const;

 private:
  clipmap::ClipmapLayout layout_;
  mutable clipmap::LevelStore store_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::uint64_t, float> depths_;  // by vertex
};

}  // namespace littoral::world
