#include "data-prep/prep_grid.hpp"

#include "core/error.hpp"
#include "terrain/dem_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace littoral::prep::detail {

Input open_input(const std::string& path, const std::string& role, const PrepOptions& options,
                 const geo::SceneFrame& frame) {
  // --src-srs only stands in for a missing CRS; a file's own CRS always wins.
  const std::optional<std::string> src_srs = terrain::prep_src_srs(path, options.src_srs);
  const auto kind = role == "dem" || role == "bathymetry" ? terrain::detail::ValueKind::kHeight
                                                          : terrain::detail::ValueKind::kClass;
  Input input{role, terrain::detail::open_raster_source(path, 1, src_srs, frame, kind),
              src_srs.has_value()};
  return input;
}

Grid plan_grid(std::span<const Input> dems, const PrepOptions& options) {
  double spacing = std::numeric_limits<double>::max();
  LocalWindow box{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const Input& dem : dems) {
    spacing = std::min(spacing, dem.source.native_resolution_m);
    box.x_min_m = std::min(box.x_min_m, dem.source.footprint.x_min_m);
    box.y_min_m = std::min(box.y_min_m, dem.source.footprint.y_min_m);
    box.x_max_m = std::max(box.x_max_m, dem.source.footprint.x_max_m);
    box.y_max_m = std::max(box.y_max_m, dem.source.footprint.y_max_m);
  }
  if (options.resolution_m) spacing = *options.resolution_m;
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw InputError("the package resolution " + std::to_string(spacing) +
                     " m is not a positive length; pass --resolution in metres");
  }
  // Overview levels halve the grid until it fits one 256-cell tile; the grid is padded to a
  // multiple of the coarsest cell so that every level halves exactly and nests at the anchor.
  int halvings = 0;
  const double extent = std::max(box.x_max_m - box.x_min_m, box.y_max_m - box.y_min_m);
  while (extent / (spacing * std::ldexp(1.0, halvings)) > kTileCells && halvings < 30) ++halvings;
  const double unit = spacing * std::ldexp(1.0, halvings);
  Grid grid;
  grid.spacing = spacing;
  grid.x_min = std::floor(box.x_min_m / unit) * unit;
  grid.y_max = std::ceil(box.y_max_m / unit) * unit;
  const double columns = (std::ceil(box.x_max_m / unit) * unit - grid.x_min) / spacing;
  const double rows = (grid.y_max - std::floor(box.y_min_m / unit) * unit) / spacing;
  if (columns * rows > static_cast<double>(options.max_cells) || columns > 2e9 || rows > 2e9) {
    throw InputError("the package would be " + std::to_string(static_cast<long long>(columns)) +
                     " x " + std::to_string(static_cast<long long>(rows)) + " cells at " +
                     std::to_string(spacing) + " m, over the limit of " +
                     std::to_string(options.max_cells) +
                     " cells; pass a coarser --resolution or raise --max-cells");
  }
  grid.width = std::max(1, static_cast<int>(std::lround(columns)));
  grid.height = std::max(1, static_cast<int>(std::lround(rows)));
  return grid;
}

bool overlaps(const Grid& grid, const LocalWindow& footprint) {
  return footprint.x_min_m < grid.x_max() && footprint.x_max_m > grid.x_min &&
         footprint.y_min_m < grid.y_max && footprint.y_max_m > grid.y_min();
}

void footprint_row(std::span<const Input> inputs, const Grid& grid, int row,
                   std::span<std::uint8_t> inside) {
  std::fill(inside.begin(), inside.end(), std::uint8_t{0});
  const double y = grid.row_centre(row);
  std::vector<double> crossings;
  for (const Input& input : inputs) {
    const auto& outline = input.source.outline;
    crossings.clear();
    for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
      const auto& [xi, yi] = outline[i];
      const auto& [xj, yj] = outline[j];
      if ((yi > y) != (yj > y)) crossings.push_back(xi + (y - yi) * (xj - xi) / (yj - yi));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Cells whose centre lies in [crossings[k], crossings[k + 1]).
      const double first = std::ceil((crossings[k] - grid.x_min) / grid.spacing - 0.5);
      const double last = std::ceil((crossings[k + 1] - grid.x_min) / grid.spacing - 0.5);
      const int begin = static_cast<int>(std::clamp(first, 0.0, double(grid.width)));
      const int end = static_cast<int>(std::clamp(last, 0.0, double(grid.width)));
      std::fill(inside.begin() + begin, inside.begin() + end, std::uint8_t{1});
    }
  }
}

}  // namespace littoral::prep::detail
