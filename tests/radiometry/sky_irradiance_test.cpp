// The sky's irradiance by normal against closed forms: texel solid angles that tile the sphere,
// a uniform sky's pi L (1 + n_z) / 2 at every normal, and a sky linear in the cosine of the
// zenith angle, L = a + b mu, whose irradiance on a level surface is pi a + 2 pi b / 3; the
// precomputed map against the direct quadrature.

#include "radiometry/sky_irradiance.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::radiometry {
namespace {

constexpr double kPi = std::numbers::pi;

SkyMap linear_sky(double a, double b, int size) {
  return SkyMap::from_function(size, 1, [&](const glm::dvec3& d, float* out) {
    out[0] = static_cast<float>(a + b * std::max(0.0, d.z));
  });
}

TEST(SkyIrradianceTest, TexelSolidAnglesTileTheSphere) {
  for (const int size : {2, 7, 32}) {
    double sum = 0.0;
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) sum += 6.0 * SkyMap::texel_solid_angle(i, j, size);
    }
    EXPECT_NEAR(sum, 4.0 * kPi, 1e-12) << size;
  }
}

TEST(SkyIrradianceTest, UniformSkyGivesTheViewFactorAtEveryNormal) {
  const SkyMap sky = SkyMap::from_function(8, 1, [](const glm::dvec3&, float* out) { out[0] = 3.0f; });
  const SkyIrradiance map(sky, 4);
  for (const glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0.3, -0.5, 0.81),
                             glm::dvec3(0.2, 0.1, -0.9)}) {
    const glm::dvec3 unit = glm::normalize(n);
    const double expected = kPi * 3.0 * 0.5 * (1.0 + unit.z);
    EXPECT_NEAR(sky_irradiance(sky, unit), expected, 1e-5 * kPi) << unit.x << " " << unit.z;
    EXPECT_NEAR(map.at(unit), expected, 1e-5 * kPi) << unit.x << " " << unit.z;
  }
}

TEST(SkyIrradianceTest, LinearSkyOnALevelSurface) {
  const double a = 1.0, b = 2.0;
  const double expected = kPi * a + 2.0 * kPi * b / 3.0;
  double previous = INFINITY;
  for (const int size : {8, 16, 32, 64}) {  // the quadrature converges with the sky map's size
    const double error = std::abs(sky_irradiance(linear_sky(a, b, size), glm::dvec3(0, 0, 1)) - expected);
    EXPECT_LT(error, previous) << size;
    previous = error;
  }
  EXPECT_LT(previous / expected, 2e-3);
}

TEST(SkyIrradianceTest, PrecomputedMapFollowsTheDirectQuadrature) {
  const SkyMap sky = linear_sky(1.0, 2.0, 32);
  const SkyIrradiance map(sky, 8);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {  // normals spread over the sphere (a Fibonacci lattice)
    const double z = 1.0 - (k + 0.5) / 100.0, r = std::sqrt(1.0 - z * z);
    const double phi = k * kPi * (3.0 - std::sqrt(5.0));
    const glm::dvec3 n(r * std::cos(phi), r * std::sin(phi), z);
    const double direct = sky_irradiance(sky, n);
    worst = std::max(worst, std::abs(map.at(n) - direct) / sky_irradiance(sky, glm::dvec3(0, 0, 1)));
  }
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace littoral::radiometry
