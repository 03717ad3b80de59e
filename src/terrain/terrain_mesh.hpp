#pragma once
// The reference terrain mesh: every node of a DemGrid becomes a vertex, placed exactly (map
// frame -> geodetic -> ENU through GeographicLib, so earth curvature is exact), and every cell
// whose corners have data becomes two triangles. It is deliberately brute force: the clipmap's
// error is measured against it.

#include "geo/scene_frame.hpp"
#include "terrain/dem_grid.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace littoral::terrain {

struct TerrainMesh {
  std::vector<glm::dvec3> positions_enu;  // metres, one per grid node (unused where no data)
  std::vector<glm::vec3> normals_enu;     // unit surface normals
  std::vector<float> heights_m;           // height above the ellipsoid per node
  std::vector<float> slopes_deg;          // terrain slope per node, 0 = level
  std::vector<std::uint32_t> indices;     // counter-clockwise seen from above

  std::size_t vertex_count() const { return positions_enu.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

TerrainMesh build_terrain_mesh(const DemGrid& grid, const geo::SceneFrame& frame);

}  // namespace littoral::terrain
