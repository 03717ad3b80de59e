#include "terrain/terrain_mesh.hpp"

#include "core/check.hpp"
#include "core/parallel.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace littoral::terrain {
namespace {

constexpr double kRadiansToDegrees = 57.295779513082320876798;

// The nodes either side of (column, row) along each axis, falling back to the node itself at
// the grid's edge or next to missing data.
struct Neighbours {
  int east, west, north, south;  // columns (east, west) and rows (north, south)
};

Neighbours neighbours(const DemGrid& grid, int column, int row) {
  auto column_or_self = [&](int c) {
    return c >= 0 && c < grid.width && grid.has_data(c, row) ? c : column;
  };
  auto row_or_self = [&](int r) {
    return r >= 0 && r < grid.height && grid.has_data(column, r) ? r : row;
  };
  return {column_or_self(column + 1), column_or_self(column - 1), row_or_self(row - 1),
          row_or_self(row + 1)};
}

void place_vertices(const DemGrid& grid, const geo::SceneFrame& frame, TerrainMesh& mesh) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  parallel_for(static_cast<std::size_t>(grid.height), [&](std::size_t r) {
    const int row = static_cast<int>(r);
    for (int column = 0; column < grid.width; ++column) {
      const std::size_t i = grid.index(column, row);
      mesh.heights_m[i] = grid.heights_m[i];
      mesh.positions_enu[i] = grid.has_data(column, row)
                                  ? frame.local_to_enu(grid.node(column, row))
                                  : glm::dvec3(nan);
    }
  });
}

// Normals from central differences of the ENU positions; slope from the map-frame gradient.
void shade_vertices(const DemGrid& grid, TerrainMesh& mesh) {
  parallel_for(static_cast<std::size_t>(grid.height), [&](std::size_t r) {
    const int row = static_cast<int>(r);
    for (int column = 0; column < grid.width; ++column) {
      const std::size_t i = grid.index(column, row);
      if (!grid.has_data(column, row)) {
        mesh.normals_enu[i] = glm::vec3(0.0f, 0.0f, 1.0f);
        continue;
      }
      const Neighbours n = neighbours(grid, column, row);
      const glm::dvec3 along_east =
          mesh.positions_enu[grid.index(n.east, row)] - mesh.positions_enu[grid.index(n.west, row)];
      const glm::dvec3 along_north = mesh.positions_enu[grid.index(column, n.north)] -
                                     mesh.positions_enu[grid.index(column, n.south)];
      const glm::dvec3 normal = glm::cross(along_east, along_north);
      const double length = glm::length(normal);
      mesh.normals_enu[i] = length > 0.0 ? glm::vec3(normal / length) : glm::vec3(0.0f, 0.0f, 1.0f);

      const double rise_east = grid.at(n.east, row) - grid.at(n.west, row);
      const double rise_north = grid.at(column, n.north) - grid.at(column, n.south);
      const double run_east = grid.spacing_m * std::max(1, n.east - n.west);
      const double run_north = grid.spacing_m * std::max(1, n.south - n.north);
      const double gradient = std::hypot(rise_east / run_east, rise_north / run_north);
      mesh.slopes_deg[i] = static_cast<float>(std::atan(gradient) * kRadiansToDegrees);
    }
  });
}

void triangulate(const DemGrid& grid, TerrainMesh& mesh) {
  mesh.indices.reserve(static_cast<std::size_t>(grid.width - 1) * (grid.height - 1) * 6);
  auto emit = [&](std::size_t a, std::size_t b, std::size_t c) {
    if (std::isnan(grid.heights_m[a]) || std::isnan(grid.heights_m[b]) ||
        std::isnan(grid.heights_m[c])) {
      return;
    }
    mesh.indices.insert(mesh.indices.end(), {static_cast<std::uint32_t>(a),
                                             static_cast<std::uint32_t>(b),
                                             static_cast<std::uint32_t>(c)});
  };
  for (int row = 0; row + 1 < grid.height; ++row) {
    for (int column = 0; column + 1 < grid.width; ++column) {
      const std::size_t north_west = grid.index(column, row);
      const std::size_t north_east = grid.index(column + 1, row);
      const std::size_t south_west = grid.index(column, row + 1);
      const std::size_t south_east = grid.index(column + 1, row + 1);
      emit(north_west, south_west, north_east);
      emit(north_east, south_west, south_east);
    }
  }
}

}  // namespace

TerrainMesh build_terrain_mesh(const DemGrid& grid, const geo::SceneFrame& frame) {
  LITTORAL_CHECK(grid.width > 0 && grid.height > 0 &&
                     grid.heights_m.size() == static_cast<std::size_t>(grid.width) * grid.height,
                 "grid size and height count disagree");
  LITTORAL_CHECK(grid.heights_m.size() <= std::numeric_limits<std::uint32_t>::max(),
                 "grid too large for 32-bit indices");
  TerrainMesh mesh;
  const std::size_t nodes = grid.heights_m.size();
  mesh.positions_enu.resize(nodes);
  mesh.normals_enu.resize(nodes);
  mesh.heights_m.resize(nodes);
  mesh.slopes_deg.resize(nodes, 0.0f);
  place_vertices(grid, frame, mesh);
  shade_vertices(grid, mesh);
  triangulate(grid, mesh);
  return mesh;
}

}  // namespace littoral::terrain
