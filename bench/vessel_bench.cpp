// Boat dynamics, error against run time: a 10 m Wigley hull under way with its rudder
// over (thrust 2 kN, rudder 10 degrees) for 10 s in calm water and in a 10 m/s wind sea (FFT
// ocean, N = 64, through OceanWater), swept over
//   the frame step dt (1/15 ... 1/1000 s; the body sub-steps inside as it needs), against a
//   reference at dt = 1/2000 s, with the 1,088-facet hull; and
//   the hull's facet count (288 ... 4,224) at dt = 1/250 s, against a 12,768-facet hull;
// then the target, a ~5,000-facet hull (4,224) at 1 kHz physics for 2 s, in waves also
// with the water sampled once a step on a grid under the hull (vessel/gridded_water.hpp) of
// 1 ... 0.125 m, against the per-vertex query.
// Error: distance between the final positions and difference of the final headings; cost: CPU
// time of the dynamics per simulated second on one thread (the ocean's own update excluded).
// CSV on stdout. Run through scripts/bench-vessel.sh.

#include "ocean/ocean_surface.hpp"
#include "vessel/ocean_water.hpp"
#include "vessel/vessel.hpp"

#include <glm/gtc/quaternion.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace littoral::vessel {
namespace {

constexpr double kRho = 1025.0;

VesselConfig wigley(int stations) {
  VesselConfig c;
  const double l = 10.0, b = 1.5, t = 0.6, f = 0.6;
  c.hull = wigley_hull(l, b, t, f, stations, std::max(4, stations / 4));
  c.mass_kg = kRho * 4.0 / 9.0 * l * b * t;  // floats at the design draft
  c.cog_body = {0.0, 0.0, 0.0};
  c.inertia_body = gyration_inertia(c.mass_kg, {0.35 * b, 0.25 * l, 0.25 * l});
  c.added_mass_kg = {0.05 * c.mass_kg, 0.5 * c.mass_kg, 0.5 * c.mass_kg};
  c.thruster = {{-0.5 * l, 0.0, -0.4 * t}, 2000.0, 1.0, 10.0 * std::numbers::pi / 180.0, 0.0};
  return c;
}

struct Run {
  glm::dvec3 position;
  double heading_rad;
  double cpu_s;
  double substeps_per_s;
};

Run simulate(const VesselConfig& config, double dt, bool waves, double duration = 10.0) {
  ocean::OceanConfig sea_config;
  sea_config.sea.wind_speed_mps = waves ? 10.0 : 0.0;
  sea_config.n = 64;
  sea_config.cascades = 1;
  sea_config.foam = false;
  sea_config.seed = 9;
  ocean::OceanSurface sea(sea_config);
  const OceanWater ocean_water(sea);
  const CalmWater calm;
  const WaterSurface& water = waves ? static_cast<const WaterSurface&>(ocean_water) : calm;
  VesselState start;
  start.position = {0.0, 0.0, 0.0};
  Vessel boat(config, start);
  double cpu = 0.0;
  long substeps = 0;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 1; i <= steps; ++i) {
    if (waves) sea.update(i * dt);
    const auto t0 = std::chrono::steady_clock::now();
    boat.step(dt, water);
    cpu += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    substeps += boat.last_substeps();
  }
  const glm::dvec3 forward = boat.state().orientation * glm::dvec3(1.0, 0.0, 0.0);
  return {boat.state().position, std::atan2(forward.y, forward.x), cpu / duration,
          static_cast<double>(substeps) / duration};
}

void row(const char* sweep, bool waves, std::size_t facets, double dt, const Run& run,
         const Run& reference, double water_grid_m = 0.0) {
  double dh = std::remainder(run.heading_rad - reference.heading_rad, 2.0 * std::numbers::pi);
  std::printf("%s,%s,%zu,%.6f,%.0f,%.4f,%.5f,%.4f,%.3f\n", sweep, waves ? "waves" : "calm", facets,
              dt, run.substeps_per_s, run.cpu_s * 1e3, glm::length(run.position - reference.position),
              std::abs(dh) * 180.0 / std::numbers::pi, water_grid_m);
  std::fflush(stdout);
}

int run() {
  std::printf("sweep,water,facets,dt_s,substeps_per_s,cpu_ms_per_simulated_s,position_error_m,"
              "heading_error_deg,water_grid_m\n");
  for (const bool waves : {false, true}) {
    const VesselConfig hull = wigley(32);
    const Run reference = simulate(hull, 1.0 / 2000.0, waves);
    for (const double dt : {1.0 / 15, 1.0 / 30, 1.0 / 60, 1.0 / 120, 1.0 / 250, 1.0 / 500, 1.0 / 1000}) {
      row("dt", waves, hull.hull.triangles.size(), dt, simulate(hull, dt, waves), reference);
    }
    const VesselConfig finest = wigley(112);
    const Run fine = simulate(finest, 1.0 / 250.0, waves);
    for (const int stations : {16, 32, 64}) {
      const VesselConfig c = wigley(stations);
      row("facets", waves, c.hull.triangles.size(), 1.0 / 250.0, simulate(c, 1.0 / 250.0, waves), fine);
    }
    VesselConfig target = wigley(64);
    const Run kilohertz = simulate(target, 1.0 / 1000.0, waves, 2.0);
    row("target_1khz", waves, target.hull.triangles.size(), 1.0 / 1000.0, kilohertz, kilohertz);
    if (!waves) continue;  // calm water is the same everywhere: no grid to sample
    // The same run with the water sampled once a step on a grid under the hull (error against
    // the per-vertex query above).
    for (const double spacing : {1.0, 0.5, 0.25, 0.125}) {
      target.water_grid_m = spacing;
      const Run gridded = simulate(target, 1.0 / 1000.0, waves, 2.0);
      row("water_grid_1khz", waves, target.hull.triangles.size(), 1.0 / 1000.0, gridded, kilohertz, spacing);
    }
  }
  return 0;
}

}  // namespace
}  // namespace littoral::vessel

int main() { return littoral::vessel::run(); }
