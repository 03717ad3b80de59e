#pragma once
// A DEM resampled onto a regular grid of the scene's map frame (geo/scene_frame.hpp): heights in
// metres above the WGS84 ellipsoid at cell centres, NaN where the source has no data. Row 0 is
// the northern edge, as in a raster.

#include "core/positions.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace littoral::terrain {

struct DemGrid {
  int width = 0;           // columns, west to east
  int height = 0;          // rows, north to south
  double x_min_m = 0.0;    // western edge of the grid, map frame
  double y_max_m = 0.0;    // northern edge of the grid, map frame
  double spacing_m = 0.0;  // cell size, both axes
  std::vector<float> heights_m;  // width * height, row-major

  std::size_t index(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(column);
  }
  float at(int column, int row) const { return heights_m[index(column, row)]; }
  bool has_data(int column, int row) const { return !std::isnan(at(column, row)); }

  double node_x_m(int column) const { return x_min_m + (column + 0.5) * spacing_m; }
  double node_y_m(int row) const { return y_max_m - (row + 0.5) * spacing_m; }
  LocalPosition node(int column, int row) const {
    return {node_x_m(column), node_y_m(row), static_cast<double>(at(column, row))};
  }

  // Bilinear height between node centres at map coordinates (x, y); NaN outside the nodes or
  // next to a node without data.
  double sample_bilinear(double x_m, double y_m) const;
  std::size_t count_with_data() const;
};

}  // namespace littoral::terrain
