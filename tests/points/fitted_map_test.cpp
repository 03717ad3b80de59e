// The fitted CRS map (points/fitted_map.hpp): exact for cubic polynomials (a closed form),
// refused where a map is not cubic enough for the tolerance, and, through PointTransform, within
// its tolerance of the exact transform for a frame's points in UTM, the map frame and PROJ CRSs,
// falling back to the exact transform for a set too wide to fit.

#include "points/fitted_map.hpp"
#include "points/point_crs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace littoral::points {
namespace {

std::vector<glm::dvec3> box_points(std::size_t count, const glm::dvec3& lo, const glm::dvec3& hi, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<glm::dvec3> points(count);
  for (glm::dvec3& p : points) p = lo + (hi - lo) * glm::dvec3(unit(random), unit(random), unit(random));
  return points;
}

glm::dvec3 cubic(const glm::dvec3& p) {
  return {4.0e6 + 0.9996 * p.x - 2e-7 * p.x * p.y + 3e-12 * p.x * p.x * p.z,
          -7.5 + p.y + 1e-6 * p.z * p.z - 4e-11 * p.y * p.y * p.y, p.z + 8e-8 * (p.x * p.x + p.y * p.y)};
}

TEST(FittedMapTest, ReproducesACubicAndRefusesAQuartic) {
  const std::vector<glm::dvec3> points = box_points(1000, {-2500, -2500, -3000}, {2500, 2500, 50}, 1);
  const auto apply = [](glm::dvec3 (*f)(const glm::dvec3&)) {
    return [f](std::span<glm::dvec3> p) {
      for (glm::dvec3& q : p) q = f(q);
    };
  };
  const auto fitted = FittedMap::fit(apply(cubic), points, glm::dvec3(1e-9));
  ASSERT_TRUE(fitted.has_value());
  for (const glm::dvec3& p : box_points(200, {-2500, -2500, -3000}, {2500, 2500, 50}, 2)) {
    const glm::dvec3 error = glm::abs((*fitted)(p) - cubic(p));
    EXPECT_LT(std::max({error.x, error.y, error.z}), 1e-9);
  }
  const auto quartic = [](const glm::dvec3& p) { return glm::dvec3(p.x, p.y, 1e-12 * p.x * p.x * p.y * p.y); };
  EXPECT_FALSE(FittedMap::fit(apply(quartic), points, glm::dvec3(1e-5)).has_value());
  EXPECT_FALSE(FittedMap::fit(apply(cubic), {}, glm::dvec3(1e-5)).has_value());
}

TEST(FittedMapTest, AFramesPointsInEveryCrsWithinTheToleranceOfTheExactTransform) {
  const geo::SceneFrame frame({36.958, -3.459, 100.0});
  // A 3 km high sensor's footprint, oblique: 6 x 4 km, 1.5 km of relief and the sea below.
  const std::vector<glm::dvec3> enu = box_points(20000, {-1000, 2000, -160}, {5000, 6000, 1400}, 3);
  for (const CrsConfig crs : std::vector<CrsConfig>{{CrsKind::kUtm, 0}, {CrsKind::kLocal, 0},
                                                    {CrsKind::kEpsg, 25830}, {CrsKind::kEpsg, 4326}}) {
    const PointTransform transform(crs, frame);
    std::vector<glm::dvec3> fitted = enu, exact = enu;
    transform.transform(fitted);
    transform.transform_exactly(exact);
    const double horizontal = transform.geographic() ? PointTransform::kFitTolerance_deg : PointTransform::kFitTolerance_m;
    glm::dvec3 worst(0.0);
    for (std::size_t i = 0; i < enu.size(); ++i) worst = glm::max(worst, glm::abs(fitted[i] - exact[i]));
    EXPECT_LE(worst.x, horizontal) << to_string(crs);
    EXPECT_LE(worst.y, horizontal) << to_string(crs);
    EXPECT_LE(worst.z, PointTransform::kFitTolerance_m) << to_string(crs);
    EXPECT_GT(worst.x + worst.y + worst.z, 0.0) << to_string(crs) << ": the fit was used, not the exact map";
  }
}

TEST(FittedMapTest, ASetTooWideToFitIsTransformedExactly) {
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  const std::vector<glm::dvec3> enu = box_points(5000, {-200000, -200000, 0}, {200000, 200000, 100}, 4);
  const PointTransform utm({CrsKind::kUtm, 0}, frame);
  std::vector<glm::dvec3> points = enu;
  utm.transform(points);
  for (std::size_t i = 0; i < enu.size(); i += 97) EXPECT_EQ(points[i], utm(enu[i]));
}

}  // namespace
}  // namespace littoral::points
