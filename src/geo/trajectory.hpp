#pragma once
// A sensor's pose over time: keyframes of position and attitude interpolated
// by cubic Hermite splines in the scene frame (x, y east/north on the transverse Mercator grid,
// z the ellipsoidal height) with tangents from the weighted secants of the neighbouring keys
// (exact for motion of constant acceleration; one-sided at the ends, so two keys give constant
// velocity). Heading, pitch and roll are splined the same way, heading unwrapped to the nearest
// turn between keys (350 -> 10 degrees passes through north). Before the first key and after
// the last the pose holds. Positions stay in double throughout.

#include "core/positions.hpp"
#include "geo/scene_frame.hpp"

#include <span>
#include <variant>

namespace littoral::geo {

// A pose of a sensor's trajectory at a time (scene time, seconds).
struct Keyframe {
  double time_s = 0.0;
  std::variant<GeodeticPosition, LocalPosition> position;
  Attitude attitude;
};

struct TrajectoryPoint {
  LocalPosition position;
  Attitude attitude;  // heading in [0, 360)
};

TrajectoryPoint interpolate_trajectory(const SceneFrame& frame, std::span<const Keyframe> keys,
                                       double time_s);

}  // namespace littoral::geo
