#pragma once
// The first crossing of a sensor ray with the surface of constant ellipsoidal height h, found
// with GeographicLib's local Cartesian inverse by stepping and bisection: the independent
// yardstick for ranges over a flat DEM on the curved earth. NaN when the ray does not reach the
// surface within `max_range_m`.

#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"

#include <glm/vec3.hpp>

#include <cmath>

namespace littoral::test {

inline double ray_surface_distance(const geo::SceneFrame& frame, const geo::SensorPose& pose,
                                   const glm::dvec3& direction_enu, double height_m,
                                   double max_range_m = 1.0e6) {
  auto above = [&](double t) {
    return frame.enu_to_geodetic(pose.position_enu + t * direction_enu).height_m - height_m;
  };
  double lo = 0.0, hi = 10.0;
  while (above(hi) > 0.0) {
    lo = hi;
    hi += 10.0;
    if (hi > max_range_m) return std::nan("");
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (above(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace littoral::test
