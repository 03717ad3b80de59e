// The water sampled on a grid under the hull (vessel/gridded_water.hpp): bilinear
// interpolation reproduces a linear surface exactly and asks the source outside the grid; a
// hull stepped on the grid follows the per-vertex query closely in waves (a 10 m Wigley hull,
// 0.5 m grid) and exactly in calm water; a grid larger than the hull's vertex count is not used.

#include "vessel/gridded_water.hpp"
#include "vessel/ocean_water.hpp"
#include "vessel/vessel.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::vessel {
namespace {

// A sloping surface moving with a uniform current: linear in x and y.
class LinearWater final : public WaterSurface {
 public:
  WaterState at(double x, double y) const override {
    ++queries;
    return {0.5 + 0.02 * x - 0.03 * y, glm::dvec3(0.1 * x, -0.2 * y, 0.05 * (x + y))};
  }
  mutable int queries = 0;
};

TEST(GriddedWaterTest, InterpolatesALinearSurfaceExactlyAndAsksTheSourceOutside) {
  const LinearWater linear;
  const GriddedWater grid(linear, -3.0, -1.0, 4.0, 2.5, 0.5);
  EXPECT_EQ(grid.node_count(), 15u * 8u);  // 7 m / 0.5 + 1 by 3.5 m / 0.5 + 1
  const int built = linear.queries;
  for (const auto& [x, y] : {std::pair{0.13, 0.77}, std::pair{-3.0, -1.0}, std::pair{3.99, 2.49}}) {
    const WaterState a = grid.at(x, y), b = linear.at(x, y);
    EXPECT_NEAR(a.height_m, b.height_m, 1e-12);
    EXPECT_NEAR(glm::length(a.velocity - b.velocity), 0.0, 1e-12);
  }
  EXPECT_EQ(linear.queries, built + 3);  // the three reference queries only
  grid.at(10.0, 0.0);
  EXPECT_EQ(linear.queries, built + 4);  // outside: the source
}

VesselConfig wigley_config() {
  VesselConfig c;
  c.hull = wigley_hull(10.0, 1.5, 0.6, 0.6, 40, 10);
  c.mass_kg = 1025.0 * 4.0 / 9.0 * 10.0 * 1.5 * 0.6;
  c.inertia_body = gyration_inertia(c.mass_kg, {0.35 * 1.5, 2.5, 2.5});
  c.added_mass_kg = {0.05 * c.mass_kg, 0.5 * c.mass_kg, 0.5 * c.mass_kg};
  c.thruster = {{-5.0, 0.0, -0.24}, 2000.0, 1.0, 10.0 * std::numbers::pi / 180.0, 0.0};
  return c;
}

glm::dvec3 final_position(VesselConfig c, double grid_m, bool waves, double dt) {
  c.water_grid_m = grid_m;
  ocean::OceanConfig config;
  config.sea.wind_speed_mps = waves ? 10.0 : 0.0;
  config.n = 64;
  config.cascades = 1;
  config.foam = false;
  config.seed = 9;
  ocean::OceanSurface sea(config);
  const OceanWater ocean_water(sea);
  const CalmWater calm;
  const WaterSurface& water = waves ? static_cast<const WaterSurface&>(ocean_water) : calm;
  Vessel boat(c, VesselState{});
  for (int i = 1; i <= static_cast<int>(std::lround(3.0 / dt)); ++i) {
    if (waves) sea.update(i * dt);
    boat.step(dt, water);
  }
  return boat.state().position;
}

TEST(GriddedWaterTest, AHullOnTheGridFollowsThePerVertexQuery) {
  const VesselConfig c = wigley_config();
  const double dt = 1.0 / 250.0;
  const glm::dvec3 exact = final_position(c, 0.0, true, dt);
  const glm::dvec3 gridded = final_position(c, 0.5, true, dt);
  EXPECT_GT(glm::length(exact - final_position(c, 0.0, false, dt)), 0.01);  // the waves move it
  EXPECT_LT(glm::length(gridded - exact), 5e-3);
  // Calm water is the same at every node: the grid changes nothing but rounding.
  EXPECT_LT(glm::length(final_position(c, 0.5, false, dt) - final_position(c, 0.0, false, dt)), 1e-9);
  // A grid finer than the hull's vertices are dense (more nodes than vertices) is not used.
  EXPECT_EQ(final_position(c, 0.01, true, dt), exact);
}

}  // namespace
}  // namespace littoral::vessel
