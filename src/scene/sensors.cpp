#include "scene/sensors.hpp"

namespace littoral {

SensorConfig sensor_at(const geo::SceneFrame& frame, const SensorConfig& sensor, double time_s) {
  if (sensor.trajectory.empty()) return sensor;
  SensorConfig posed = sensor;
  const geo::TrajectoryPoint point = geo::interpolate_trajectory(frame, sensor.trajectory, time_s);
  posed.position = point.position;
  posed.attitude = point.attitude;
  return posed;
}

}  // namespace littoral
