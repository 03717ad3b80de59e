#pragma once
// Where a sensor's clipmap levels are centred (docs/design.md, "Terrain"). Losasso & Hoppe
// (2004, sec. 2) centre the levels on the viewer: a level's cells then grow with distance as a
// perspective pixel's footprint does, which suits a wide field. A narrow field looking far (a
// ladar 5 km from its target) sees nothing near itself: its pixels all lie at about one range,
// and levels centred on the viewer show them through cells of 2-4 d / (n - 1) at distance d.
//
// The rule: the view axis is marched against the surface to its first hit, and rays through a
// grid of image points meet the level plane through that hit. Levels centred at c draw a point
// p through cells of about |p - c|_inf / (n - 1) times 2 to 4 (the square rings), and the pixel
// there needs cells in proportion to its range r(p): the worst pixel's cells over its need
// scale with max_p |p - c|_inf / r(p). The centre is the point on the segment from the viewer's
// ground point to the axis's hit that minimises that ratio; the levels leave the viewer only
// when that at least halves it (the worst pixel one level finer), so wide fields keep the
// viewer-centred levels they suit. Levels already on a footprint stay there while the gain is
// at least kFocusKeepGain: a flight whose gain wanders about 2 does not move its levels back
// and forth, each move refilling every level. Plain C++.

#include "geo/sensor_pose.hpp"

#include <glm/vec3.hpp>

#include <functional>
#include <vector>

namespace littoral::clipmap {

// The levels move off the viewer when the worst pixel's ratio falls by this factor at least,
// and back to it when the factor falls below kFocusKeepGain.
inline constexpr double kFocusMinGain = 2.0;
inline constexpr double kFocusKeepGain = 1.5;

struct LevelFocus {
  glm::dvec3 centre_enu{0.0};  // on the surface plane: the viewer's ground point unless moved
  double range_m = 0.0;        // camera to centre (the height above the plane unless moved)
  double gain = 1.0;           // the worst ratio centred on the viewer over that at the centre
  bool on_footprint = false;   // the centre left the viewer's ground point
};

// The surface the sensor looks at: its ENU up at ENU (x, y).
using SurfaceUp = std::function<double(double x_m, double y_m)>;

// Where a sensor looks: its view axis marched to the surface (`axis`: whether it met it within
// reach), and the rays through a 9 x 9 grid of its image (edges included) met with the level
// plane through the axis's hit, ENU, each with its range and the sine of its angle below the
// horizontal (the grazing angle on that plane): the geometry the levels' centre is chosen
// from.
struct SightHit {
  glm::dvec3 point_enu{0.0};
  double range_m = 0.0;
  double sin_grazing = 1.0;
};
struct Sight {
  bool axis = false;
  glm::dvec3 axis_hit_enu{0.0};
  std::vector<SightHit> hits;
};

// The sight of a sensor with `intrinsics` at `pose` over `surface`, seeing to `max_range_m`;
// the axis is marched in steps of `step_m` (the surface's own cells: a ridge narrower than a
// step may be stepped over) and its hit refined by bisection. Looking above the horizon (no
// axis hit within reach), no hits.
Sight sensor_sight(const geo::PinholeIntrinsics& intrinsics, const geo::SensorPose& pose, const SurfaceUp& surface,
                   double max_range_m, double step_m);

// The same 9 x 9 rays marched to the surface itself as the axis is (those that meet it within
// reach), each with its range and its angle below the horizontal: where the range-error
// prediction places a sensor's sight lines when its levels are on its footprint
// (range_error.hpp; 81 marches a frame).
std::vector<SightHit> terrain_sight(const geo::PinholeIntrinsics& intrinsics,
                                    const geo::SensorPose& pose, const SurfaceUp& surface,
                                    double max_range_m, double step_m);

// The centre of the levels for a sensor at `pose` with `sight` over `surface`. Without an axis
// hit (looking above the horizon), the levels stay on the viewer. `was_on_footprint`: whether
// the sensor's levels were on its footprint at its last frame (the gain they need to be there
// is then kFocusKeepGain rather than kFocusMinGain).
LevelFocus level_focus(const Sight& sight, const geo::SensorPose& pose, const SurfaceUp& surface,
                       bool was_on_footprint = false);
// The same with the sight worked out here (sensor_sight()).
LevelFocus level_focus(const geo::PinholeIntrinsics& intrinsics, const geo::SensorPose& pose,
                       const SurfaceUp& surface, double max_range_m, double step_m,
                       bool was_on_footprint = false);

}  // namespace littoral::clipmap
