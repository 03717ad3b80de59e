// Error against run time of the sky-irradiance precomputation (radiometry/sky_irradiance.hpp):
// the passive background's E_sky(n) on a cube map over normals of M x M texels a face, for M in
// {2 .. 32}, against the direct quadrature over every sky texel at 2,000 normals spread over the
// sphere (a Fibonacci lattice). Two skies of 32 x 32 faces: the procedural clear LWIR sky
// (B(288 K) in 8-12 um, hemispherical emissivity 0.75: bright at the horizon) and a daylight sky
// with a circumsolar aureole (a uniform sky plus a Gaussian peak 50 times as bright, 8 degrees
// wide, about the sun at 30 degrees elevation) that stresses the interpolation. Columns:
//   sky, size (M), normals (6 M^2: directions precomputed), precompute_ms (median of 5),
//   lookup_ns (one lookup: 2,000 timed together, median of 5 runs), max_error and mean_error (|map - direct| over
//   the level-surface irradiance), direct_us (one direct quadrature, its texel list built each call).
// CSV on stdout. Run through scripts/bench-sky.sh.

#include "radiometry/planck.hpp"
#include "radiometry/sky_irradiance.hpp"
#include "radiometry/sky_map.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace littoral::radiometry {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = std::numbers::pi;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::vector<glm::dvec3> fibonacci_normals(int count) {
  std::vector<glm::dvec3> normals;
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - (k + 0.5) * 2.0 / count, r = std::sqrt(1.0 - z * z);
    const double phi = k * kPi * (3.0 - std::sqrt(5.0));
    normals.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return normals;
}

SkyMap aureole_sky() {
  const double elevation = 30.0 * kPi / 180.0, width = 8.0 * kPi / 180.0;
  const glm::dvec3 sun(0.0, std::cos(elevation), std::sin(elevation));
  return SkyMap::from_function(32, 1, [&](const glm::dvec3& d, float* out) {
    const double angle = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
    out[0] = static_cast<float>(1.0 + 50.0 * std::exp(-0.5 * angle * angle / (width * width)));
  });
}

void run(const char* name, const SkyMap& sky, const std::vector<glm::dvec3>& normals) {
  std::vector<double> direct(normals.size());
  const auto direct_start = Clock::now();
  for (std::size_t k = 0; k < normals.size(); ++k) direct[k] = sky_irradiance(sky, normals[k]);
  const double direct_us = ms_since(direct_start) * 1000.0 / static_cast<double>(normals.size());
  const double level = sky_irradiance(sky, glm::dvec3(0.0, 0.0, 1.0));
  for (const int size : {2, 4, 8, 16, 32}) {
    std::vector<double> times;
    for (int run = 0; run < 5; ++run) {
      const auto start = Clock::now();
      const SkyIrradiance map(sky, size);
      times.push_back(ms_since(start));
    }
    const SkyIrradiance map(sky, size);
    std::vector<double> values(normals.size()), lookups;
    for (int run = 0; run < 5; ++run) {
      const auto start = Clock::now();
      for (std::size_t k = 0; k < normals.size(); ++k) values[k] = map.at(normals[k]);
      lookups.push_back(ms_since(start) * 1e6 / static_cast<double>(normals.size()));
    }
    double worst = 0.0, sum = 0.0, sink = 0.0;
    for (std::size_t k = 0; k < normals.size(); ++k) {
      const double value = values[k];
      sink += value;
      const double error = std::abs(value - direct[k]) / level;
      worst = std::max(worst, error);
      sum += error;
    }
    std::printf("%s,%d,%d,%.3f,%.1f,%.3e,%.3e,%.1f\n", name, size, 6 * size * size, median(times),
                median(lookups), worst, sum / static_cast<double>(normals.size()), direct_us);
    if (sink < 0.0) std::printf("# never\n");
  }
}

}  // namespace
}  // namespace littoral::radiometry

int main() {
  using namespace littoral::radiometry;
  std::printf("sky,size,normals,precompute_ms,lookup_ns,max_error,mean_error,direct_us\n");
  const std::vector<glm::dvec3> normals = fibonacci_normals(2000);
  const double air = band_radiance(8e-6, 12e-6, 288.15);
  run("lwir_clear", procedural_infrared_sky(air, 0.75, 32), normals);
  run("aureole", aureole_sky(), normals);
  return 0;
}
