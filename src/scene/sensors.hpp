#pragma once
// A scene's sensors at a time: a sensor with a trajectory posed at its interpolated keyframes
// (geo/trajectory.hpp).

#include "geo/scene_frame.hpp"
#include "scene/scene.hpp"

namespace littoral {

// The sensor with its fixed pose at `time_s`: itself if it has no trajectory.
SensorConfig sensor_at(const geo::SceneFrame& frame, const SensorConfig& sensor, double time_s);

}  // namespace littoral
