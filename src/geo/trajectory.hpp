#pragma once
// A sensor's pose over time (issue 7, item 3): keyframes of position and attitude interpolated
// by cubic Hermite splines in the scene frame (x, y east/north on the transverse Mercator grid,
// z the ellipsoidal height) with tangents from the weighted secants of the neighbouring keys
// (exact for motion of constant acceleration; one-sided at the ends, so two keys give constant
// velocity). Heading, pitch and roll are splined the same way, heading unwrapped to the nearest
// turn between keys (350 -> 10 degrees passes through north). Before the first key and after
// the last the pose holds. Positions stay in double throughout.

#include "core/scene.hpp"
#include "geo/scene_frame.hpp"

#include <span>

namespace littoral::geo {

struct TrajectoryPoint {
  LocalPosition position;
  Attitude attitude;  // heading in [0, 360)
};

TrajectoryPoint interpolate_trajectory(const SceneFrame& frame, std::span<const Keyframe> keys,
                                       double time_s);

// The sensor with its fixed pose at `time_s`: itself if it has no trajectory.
SensorConfig sensor_at(const SceneFrame& frame, const SensorConfig& sensor, double time_s);

}  // namespace littoral::geo
