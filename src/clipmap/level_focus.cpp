#include "clipmap/level_focus.hpp"

#include "core/check.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace littoral::clipmap {
namespace {

constexpr int kImageSamples = 9;  // rays a side of the image grid, its edges included
constexpr int kCandidates = 32;   // centres tried along the segment, beyond the viewer's

std::optional<SightHit> hit_plane(const glm::dvec3& origin, const glm::dvec3& direction, double up_m,
                                  double max_range_m) {
  if (direction.z >= 0.0) return std::nullopt;
  const double t = (up_m - origin.z) / direction.z;
  if (t <= 0.0 || t > max_range_m) return std::nullopt;
  return SightHit{origin + t * direction, t, -direction.z / glm::length(direction)};
}

// The first point along the ray below the surface, in steps, then bisected to a millimetre.
std::optional<glm::dvec3> march(const glm::dvec3& origin, const glm::dvec3& direction,
                         const SurfaceUp& surface, double max_range_m, double step_m) {
  const auto below = [&](double t) {
    const glm::dvec3 p = origin + t * direction;
    return p.z <= surface(p.x, p.y);
  };
  if (below(0.0)) return std::nullopt;  // under the surface (a sensor below the sea)
  double above = 0.0;
  for (double t = std::min(step_m, max_range_m);; t = std::min(t + step_m, max_range_m)) {
    if (below(t)) {
      double under = t;
      while (under - above > 1e-3) {
        const double mid = 0.5 * (above + under);
        (below(mid) ? under : above) = mid;
      }
      return origin + under * direction;
    }
    if (t >= max_range_m) return std::nullopt;
    above = t;
  }
}

// Point (i, j) of the image's kImageSamples x kImageSamples grid, its edges included.
glm::dvec2 image_point(const geo::PinholeIntrinsics& intrinsics, int i, int j) {
  return {intrinsics.width_px * i / (kImageSamples - 1.0),
          intrinsics.height_px * j / (kImageSamples - 1.0)};
}

// max over the hits of |p - c|_inf / r(p), on the plane.
double worst_ratio(const std::vector<SightHit>& hits, const glm::dvec3& centre) {
  double worst = 0.0;
  for (const SightHit& h : hits) {
    const double d = std::max(std::abs(h.point_enu.x - centre.x), std::abs(h.point_enu.y - centre.y));
    worst = std::max(worst, d / h.range_m);
  }
  return worst;
}

}  // namespace

Sight sensor_sight(const geo::PinholeIntrinsics& intrinsics, const geo::SensorPose& pose, const SurfaceUp& surface,
                   double max_range_m, double step_m) {
  LITTORAL_CHECK(step_m > 0.0, "a positive step along the axis");
  const glm::dvec3& camera = pose.position_enu;
  Sight sight;
  const std::optional<glm::dvec3> axis = march(camera, pose.forward(), surface, max_range_m, step_m);
  if (!axis) return sight;
  sight.axis = true;
  sight.axis_hit_enu = *axis;
  const geo::PixelRays rays(intrinsics, pose);
  for (int j = 0; j < kImageSamples; ++j) {
    for (int i = 0; i < kImageSamples; ++i) {
      if (const auto hit =
              hit_plane(camera, rays(image_point(intrinsics, i, j)), axis->z, max_range_m))
        sight.hits.push_back(*hit);
    }
  }
  return sight;
}

std::vector<SightHit> terrain_sight(const geo::PinholeIntrinsics& intrinsics,
                                    const geo::SensorPose& pose, const SurfaceUp& surface,
                                    double max_range_m, double step_m) {
  LITTORAL_CHECK(step_m > 0.0, "a positive step along the rays");
  const glm::dvec3& camera = pose.position_enu;
  const geo::PixelRays rays(intrinsics, pose);
  std::vector<SightHit> hits;
  for (int j = 0; j < kImageSamples; ++j) {
    for (int i = 0; i < kImageSamples; ++i) {
      const glm::dvec3 ray = rays(image_point(intrinsics, i, j));
      if (const auto met = march(camera, ray, surface, max_range_m, step_m)) {
        hits.push_back({*met, glm::length(*met - camera), -ray.z / glm::length(ray)});
      }
    }
  }
  return hits;
}

LevelFocus level_focus(const geo::PinholeIntrinsics& intrinsics, const geo::SensorPose& pose,
                       const SurfaceUp& surface, double max_range_m, double step_m, bool was_on_footprint) {
  return level_focus(sensor_sight(intrinsics, pose, surface, max_range_m, step_m), pose, surface, was_on_footprint);
}

LevelFocus level_focus(const Sight& sight, const geo::SensorPose& pose, const SurfaceUp& surface,
                       bool was_on_footprint) {
  const glm::dvec3& camera = pose.position_enu;
  LevelFocus focus;
  focus.centre_enu = {camera.x, camera.y, surface(camera.x, camera.y)};
  focus.range_m = std::abs(camera.z - focus.centre_enu.z);
  if (!sight.axis) return focus;
  const std::vector<SightHit>& hits = sight.hits;
  const double at_viewer = worst_ratio(hits, focus.centre_enu);
  double best = at_viewer;
  glm::dvec3 best_centre = focus.centre_enu;
  for (int k = 1; k <= kCandidates; ++k) {
    const glm::dvec3 c =
        glm::mix(focus.centre_enu, sight.axis_hit_enu, k / static_cast<double>(kCandidates));
    const double ratio = worst_ratio(hits, c);
    if (ratio < best) {
      best = ratio;
      best_centre = c;
    }
  }
  // Every hit at the centre (a field of one ray): the gain is unbounded, or none at nadir.
  focus.gain = best > 0.0        ? at_viewer / best
               : at_viewer > 0.0 ? std::numeric_limits<double>::infinity()
                                 : 1.0;
  if (focus.gain < (was_on_footprint ? kFocusKeepGain : kFocusMinGain)) return focus;
  focus.centre_enu = best_centre;
  focus.range_m = glm::length(best_centre - camera);
  focus.on_footprint = true;
  return focus;
}

}  // namespace littoral::clipmap
