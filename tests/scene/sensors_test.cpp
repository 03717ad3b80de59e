// A scene's sensor at a time: its fixed pose without a trajectory, the interpolated keyframes
// with one (geo/trajectory.hpp holds the interpolation's own closed-form tests).

#include "scene/sensors.hpp"

#include <gtest/gtest.h>

namespace littoral {
namespace {

const geo::SceneFrame kFrame(GeodeticPosition{36.958, -3.459, 0.0});

Keyframe local_key(double t, double x, double y, double z) {
  return Keyframe{t, LocalPosition{x, y, z}, Attitude{0.0, -10.0, 0.0}};
}

TEST(SensorsTest, SensorWithoutTrajectoryKeepsItsPose) {
  SensorConfig sensor;
  sensor.position = GeodeticPosition{36.9, -3.4, 900.0};
  const SensorConfig posed = sensor_at(kFrame, sensor, 123.0);
  EXPECT_EQ(std::get<GeodeticPosition>(posed.position).height_m, 900.0);
  sensor.trajectory = {local_key(0.0, 0.0, 0.0, 100.0), local_key(10.0, 100.0, 0.0, 100.0)};
  EXPECT_NEAR(std::get<LocalPosition>(sensor_at(kFrame, sensor, 5.0).position).x_m, 50.0, 1e-9);
}

}  // namespace
}  // namespace littoral
