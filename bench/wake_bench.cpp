// Wakes, error against run time (wake/wave_particles.hpp, vessel/fleet.hpp):
//   sweep "particles": a 10 m slender hull at 4 m/s for 100 s in deep water (wake_metrics.hpp),
//     over the fan's directions and the launch interval: the envelope's half-angle against
//     Kelvin's 19.47 deg, the transverse wavelength against 2 pi U^2 / g, the particles' cost per
//     simulated second (one thread), their count, and a query's cost;
//   sweep "fleet": 1, 10 and 50 Wigley hulls (10 m, 4 m/s) spread over a 500 m harbour, calm
//     water, 20 s, wakes off and on: the fleet's CPU per simulated second, particles, budget drops;
//   sweep "facets_1khz": one ~5,000-facet hull (4,224) stepped at 1 kHz for 2 s across a wake (a
//     slender hull's, 60 s old), its water sampled on a 0.25 m grid each step (as in calm water,
//     the baseline); the wake, which moves on the fleet's 1/30 s step, sampled once a 1/30 s on
//     a 0.25 m grid over the hull's footprint and 0.5 m around.
// CSV on stdout. Run through scripts/bench-wake.sh.

#include "ocean/dispersion.hpp"
#include "vessel/fleet.hpp"
#include "vessel/gridded_water.hpp"
#include "wake/wake_metrics.hpp"

#include <glm/gtc/quaternion.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <numbers>
#include <optional>
#include <vector>

namespace littoral {
namespace {

constexpr double kPi = std::numbers::pi;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void particles_sweep() {
  const double kelvin = std::asin(1.0 / 3.0) * 180.0 / kPi;
  for (const int directions : {4, 8, 16, 32}) {
    for (const double interval : {0.1, 0.2, 0.4, 0.8}) {
      wake::WakeConfig config;
      config.directions = directions;
      config.launch_interval_s = interval;
      wake::SlenderHullRun run;
      const auto t0 = std::chrono::steady_clock::now();
      const wake::WaveParticles wake = wake::run_slender_hull(run, config);
      const double cost = seconds_since(t0) / run.time_s;
      const double bow = run.speed_mps * run.time_s + 0.5 * run.length_m;
      const double wavelength = 2.0 * kPi * run.speed_mps * run.speed_mps / ocean::kGravity;
      long queries = 0;
      const wake::HeightField height = [&](double x, double y) {
        ++queries;
        return wake.at(x, y).height_m;
      };
      const auto q0 = std::chrono::steady_clock::now();
      const double angle = wake::envelope_angle_deg(height, bow, wavelength, 150.0, 250.0);
      const double query_us = seconds_since(q0) / static_cast<double>(queries) * 1e6;
      const double measured = wake::track_wavelength_m(height, bow, 20.0, 120.0);
      std::printf("particles,%d,%.2f,%zu,%.3f,%.3f,%.3f,%.2f,,,\n", directions, interval,
                  wake.particles().size(), cost * 1e3, angle - kelvin,
                  100.0 * (measured - wavelength) / wavelength, query_us);
    }
  }
}

std::vector<vessel::BoatStart> harbour(int boats) {
  std::vector<vessel::BoatStart> starts;
  const int side = static_cast<int>(std::ceil(std::sqrt(boats)));
  for (int i = 0; i < boats; ++i) {
    vessel::BoatStart s;
    s.config.name = "boat" + std::to_string(i);
    s.config.length_m = 10.0;
    s.config.beam_m = 2.5;
    s.config.draft_m = 0.8;
    s.config.speed_mps = 4.0;
    s.config.heading_deg = 37.0 * i;
    s.config.water_grid_m = 0.5;
    s.x_m = -250.0 + 500.0 * (i % side + 0.5) / side;
    s.y_m = -250.0 + 500.0 * (i / side + 0.5) / side;
    starts.push_back(s);
  }
  return starts;
}

void fleet_sweep() {
  const geo::SceneFrame frame(GeodeticPosition{45.4, 12.3, 0.0});
  for (const int boats : {1, 10, 50}) {
    for (const bool wakes : {false, true}) {
      vessel::Fleet fleet(harbour(boats), std::nullopt, 0.0, frame);
      if (wakes) fleet.enable_wakes({});
      const double duration = 20.0;
      const auto t0 = std::chrono::steady_clock::now();
      fleet.advance_to(duration);
      const double cost = seconds_since(t0) / duration;
      const wake::WaveParticles* w = fleet.wakes();
      std::printf("fleet,%d,%d,%zu,%.3f,,,,%llu,,\n", boats, wakes ? 1 : 0, w ? w->particles().size() : 0,
                  cost * 1e3, w ? static_cast<unsigned long long>(w->counters().died_budget) : 0ULL);
    }
  }
}

void facets_sweep() {
  // The wake another hull left: 60 s of a slender hull along y = 0.
  wake::SlenderHullRun run;
  run.time_s = 60.0;
  const wake::WaveParticles wake = wake::run_slender_hull(run, wake::WakeConfig{});
  struct WithWake final : vessel::WaterSurface {
    const wake::WaveParticles* wake = nullptr;
    vessel::WaterState at(double x, double y) const override {
      const wake::WakeSample s = wake->at(x, y);
      return {s.height_m, glm::dvec3(s.vx, s.vy, s.vz)};
    }
  };
  WithWake with;
  with.wake = &wake;
  const vessel::CalmWater calm;
  for (const bool wakes : {false, true}) {
    vessel::VesselConfig c;
    c.hull = vessel::wigley_hull(10.0, 1.5, 0.6, 0.6, 64, 16);  // 4,224 facets
    c.mass_kg = 1025.0 * 4.0 / 9.0 * 10.0 * 1.5 * 0.6;
    c.inertia_body = vessel::gyration_inertia(c.mass_kg, {0.35 * 1.5, 2.5, 2.5});
    c.added_mass_kg = {0.05 * c.mass_kg, 0.5 * c.mass_kg, 0.5 * c.mass_kg};
    c.water_grid_m = 0.25;
    vessel::VesselState state;
    state.position = {120.0, -40.0, 0.0};  // heading north across the wake
    state.orientation = glm::angleAxis(kPi / 2.0, glm::dvec3(0.0, 0.0, 1.0));
    state.velocity = {0.0, 3.0, 0.0};
    vessel::Vessel boat(c, state);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) {
      if (!wakes) {
        boat.step(1e-3, calm);
        continue;
      }
      // The wake moves on the fleet's 1/30 s step: sampled then on a 0.25 m grid over the
      // ground the hull covers in that step (its footprint and 0.5 m around), which its 1 kHz
      // steps read.
      static std::optional<vessel::GriddedWater> sampled;
      if (i % 33 == 0) {
        const vessel::HullPose pose = boat.pose();
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (const glm::dvec3& v : c.hull.vertices) {
          const glm::dvec3 p = pose.origin + pose.orientation * v;
          x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
        }
        sampled.emplace(with, x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5, 0.25);
      }
      boat.step(1e-3, *sampled);
    }
    const double cost = seconds_since(t0) / 2.0;
    std::printf("facets_1khz,%zu,%d,%zu,%.3f,,,,,%.4f,%.4f\n", c.hull.triangles.size(), wakes ? 1 : 0,
                wakes ? wake.particles().size() : 0, cost * 1e3, boat.state().position.y,
                boat.state().position.z);
  }
}

}  // namespace
}  // namespace littoral

int main() {
  std::printf("sweep,n,option,particles,cpu_ms_per_simulated_s,angle_error_deg,wavelength_error_pct,"
              "query_us,budget_drops,final_y_m,final_z_m\n");
  littoral::particles_sweep();
  littoral::fleet_sweep();
  littoral::facets_sweep();
  return 0;
}
