#include "clipmap/sea_levels.hpp"

#include "clipmap/level_store.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace littoral::clipmap {

std::uint64_t count_sea_cells(const package::TerrainPackage& package) {
  const auto& levels = package.manifest().levels;
  std::size_t level = 0;
  while (level + 1 < levels.size() &&
         static_cast<std::uint64_t>(levels[level].width_px) * levels[level].height_px > (4u << 20)) {
    ++level;
  }
  const package::Window all{0, 0, levels[level].width_px, levels[level].height_px};
  const auto cells = static_cast<std::size_t>(all.width) * all.height;
  std::vector<float> heights(cells);
  std::vector<std::uint8_t> water(cells);
  package::WindowReader reader(package);
  reader.read_elevation(static_cast<int>(level), all, heights);
  reader.read_water(static_cast<int>(level), all, water);
  std::uint64_t sea = 0;
  for (std::size_t i = 0; i < cells; ++i) {
    if (heights[i] < -kSeaTolerance_m || (water[i] == 1 && !(heights[i] > kSeaTolerance_m))) ++sea;
  }
  return sea;
}

int water_levels_finer(double spacing_m, double finest_cell_m) {
  return std::max(0, static_cast<int>(std::ceil(std::log2(spacing_m / finest_cell_m) - 1e-9)));
}

int water_level_count(double spacing_m, int n, int land_levels, int finer, double reach_m) {
  const double finest_half_extent = 0.5 * (n - 1) * spacing_m * std::ldexp(1.0, -finer);
  int levels = land_levels + finer;
  if (reach_m > finest_half_extent) {
    levels = std::max(levels, 1 + static_cast<int>(std::ceil(std::log2(reach_m / finest_half_extent))));
  }
  return std::min(levels, 20);
}

}  // namespace littoral::clipmap
