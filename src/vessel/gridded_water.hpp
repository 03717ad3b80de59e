#pragma once
// The water under a hull, sampled once on a regular grid over the hull's footprint and
// interpolated bilinearly (height and velocity) at each vertex: what makes a fine hull at a
// fine step affordable in waves (the target of 5,000 facets at 1 kHz on one core), where querying the
// ocean at every vertex for every force evaluation dominates. Vessel::step builds one a step
// when VesselConfig::water_grid_m > 0, over the footprint the hull can reach in that step; the
// error against the exact per-vertex query is measured by bench/vessel_bench.cpp. Points
// outside the grid ask the source. Plain C++.

#include "vessel/water_surface.hpp"

#include <cstddef>
#include <vector>

namespace littoral::vessel {

class GriddedWater final : public WaterSurface {
 public:
  // Samples `source` (which must outlive this) at the nodes of a grid of `spacing_m` cells that
  // covers [x0, x1] x [y0, y1] (scene frame).
  GriddedWater(const WaterSurface& source, double x0_m, double y0_m, double x1_m, double y1_m,
               double spacing_m);

  WaterState at(double x_m, double y_m) const override;
  std::size_t node_count() const { return nodes_.size(); }

 private:
  const WaterSurface* source_;
  double x0_ = 0.0, y0_ = 0.0, spacing_ = 1.0;
  int nx_ = 0, ny_ = 0;             // nodes a row, rows
  std::vector<WaterState> nodes_;   // row-major, y rows
};

}  // namespace littoral::vessel
