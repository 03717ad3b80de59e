// The reference mesh on synthetic grids with closed-form answers.

#include "terrain/terrain_mesh.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace littoral::terrain {
namespace {

constexpr double kPi = 3.14159265358979323846;

DemGrid plane_grid(int width, int height, double spacing, double base_m, double slope_east) {
  DemGrid grid;
  grid.width = width;
  grid.height = height;
  grid.spacing_m = spacing;
  grid.x_min_m = -0.5 * width * spacing;
  grid.y_max_m = 0.5 * height * spacing;
  grid.heights_m.resize(static_cast<std::size_t>(width) * height);
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      grid.heights_m[grid.index(column, row)] =
          static_cast<float>(base_m + slope_east * grid.node_x_m(column));
    }
  }
  return grid;
}

TEST(TerrainMeshTest, TwoTrianglesPerCellAndExactPlacement) {
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  const DemGrid grid = plane_grid(11, 7, 25.0, 1500.0, 0.0);
  const TerrainMesh mesh = build_terrain_mesh(grid, frame);
  EXPECT_EQ(mesh.vertex_count(), 77u);
  EXPECT_EQ(mesh.triangle_count(), 2u * 10 * 6);
  for (int row = 0; row < grid.height; ++row) {
    for (int column = 0; column < grid.width; ++column) {
      const glm::dvec3 expected = frame.to_enu(frame.to_geodetic(grid.node(column, row)));
      EXPECT_LT(glm::length(mesh.positions_enu[grid.index(column, row)] - expected), 1e-6);
    }
  }
}

TEST(TerrainMeshTest, FlatGroundNormalsAreTheEllipsoidNormal) {
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  const DemGrid grid = plane_grid(9, 9, 1000.0, 200.0, 0.0);  // 8 km across
  const TerrainMesh mesh = build_terrain_mesh(grid, frame);
  for (int row = 1; row + 1 < grid.height; ++row) {
    for (int column = 1; column + 1 < grid.width; ++column) {
      const std::size_t i = grid.index(column, row);
      const glm::dvec3 up = frame.level_frame_in_enu(frame.to_geodetic(grid.node(column, row)))[2];
      const glm::dvec3 normal(mesh.normals_enu[i]);
      // Within float precision of the local vertical, which here differs from the anchor's
      // vertical by up to 3 km / R = 5e-4 rad.
      EXPECT_LT(glm::length(glm::cross(normal, up)), 2e-6);
      EXPECT_NEAR(mesh.slopes_deg[i], 0.0, 1e-6);
    }
  }
  const glm::dvec3 corner_normal(mesh.normals_enu[grid.index(1, 1)]);
  EXPECT_GT(glm::length(glm::cross(corner_normal, glm::dvec3(0.0, 0.0, 1.0))), 3e-4);
}

TEST(TerrainMeshTest, SlopeOfATiltedPlane) {
  const geo::SceneFrame frame({10.0, 20.0, 0.0});
  const double rise = std::tan(30.0 * kPi / 180.0);
  const TerrainMesh mesh = build_terrain_mesh(plane_grid(6, 5, 10.0, 100.0, rise), frame);
  for (const float slope : mesh.slopes_deg) EXPECT_NEAR(slope, 30.0, 1e-3);
  // The normal leans west, away from the rising ground: n = (-sin 30, 0, cos 30).
  EXPECT_NEAR(mesh.normals_enu[7].x, -0.5, 1e-4);
  EXPECT_NEAR(mesh.normals_enu[7].z, std::sqrt(3.0) / 2.0, 1e-4);
}

TEST(TerrainMeshTest, TrianglesFaceUp) {
  const geo::SceneFrame frame({0.0, 0.0, 0.0});
  const TerrainMesh mesh = build_terrain_mesh(plane_grid(5, 4, 30.0, 0.0, 0.2), frame);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::dvec3& a = mesh.positions_enu[mesh.indices[3 * t]];
    const glm::dvec3& b = mesh.positions_enu[mesh.indices[3 * t + 1]];
    const glm::dvec3& c = mesh.positions_enu[mesh.indices[3 * t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0) << "triangle " << t;
  }
}

TEST(TerrainMeshTest, NodesWithoutDataDropTheirTriangles) {
  const geo::SceneFrame frame({0.0, 0.0, 0.0});
  DemGrid grid = plane_grid(5, 5, 30.0, 0.0, 0.0);
  grid.heights_m[grid.index(2, 2)] = std::numeric_limits<float>::quiet_NaN();
  const TerrainMesh mesh = build_terrain_mesh(grid, frame);
  EXPECT_EQ(mesh.triangle_count(), 2u * 16 - 6);  // an interior node belongs to six triangles
  for (const std::uint32_t index : mesh.indices) EXPECT_NE(index, grid.index(2, 2));
  // Neighbours of the hole still get finite normals and slopes.
  EXPECT_FALSE(std::isnan(mesh.normals_enu[grid.index(1, 2)].z));
  EXPECT_FALSE(std::isnan(mesh.slopes_deg[grid.index(3, 2)]));
}

}  // namespace
}  // namespace littoral::terrain
