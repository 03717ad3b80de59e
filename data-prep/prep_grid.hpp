#pragma once
// Internal to prep: the inputs as raster sources and the package grid they are warped onto.

#include "data-prep/prep_options.hpp"
#include "geo/scene_frame.hpp"
#include "terrain/detail/raster_source.hpp"

#include <array>
#include <span>

namespace littoral::prep::detail {

struct Input {
  std::string role;                         // "dem", "bathymetry", "lcc", "water_mask"
  terrain::detail::RasterSource source;
  bool src_srs_given = false;               // the CRS came from --src-srs
};

Input open_input(const std::string& path, const std::string& role, const PrepOptions& options,
                 const geo::SceneFrame& frame);

// Cells a side of one COG tile; the coarsest level fits in one.
inline constexpr int kTileCells = 256;

// The package grid: cells of `spacing` metres, padded so that each overview level halves it
// exactly and every level's cell edges lie on multiples of its spacing from the anchor.
struct Grid {
  double x_min = 0.0;
  double y_max = 0.0;
  double spacing = 0.0;
  int width = 0;
  int height = 0;

  double x_max() const { return x_min + width * spacing; }
  double y_min() const { return y_max - height * spacing; }
  double column_centre(int column) const { return x_min + (column + 0.5) * spacing; }
  double row_centre(int row) const { return y_max - (row + 0.5) * spacing; }
  std::array<double, 6> geotransform() const { return {x_min, spacing, 0.0, y_max, 0.0, -spacing}; }
  std::uint64_t cells() const { return static_cast<std::uint64_t>(width) * height; }
};

// The grid covering every DEM's footprint; throws InputError when it exceeds max_cells.
Grid plan_grid(std::span<const Input> dems, const PrepOptions& options);

bool overlaps(const Grid& grid, const LocalWindow& footprint);

// Marks the cells of `row` whose centres lie inside any of the outlines (1) or outside all (0).
void footprint_row(std::span<const Input> inputs, const Grid& grid, int row,
                   std::span<std::uint8_t> inside);

}  // namespace littoral::prep::detail
