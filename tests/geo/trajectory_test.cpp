// Trajectory interpolation against closed forms: through every keyframe exactly, constant
// velocity between two keys, constant acceleration reproduced exactly between interior keys,
// a continuous velocity across a key, heading through north, holding outside the keys.

#include "geo/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace littoral::geo {
namespace {

const SceneFrame kFrame(GeodeticPosition{36.958, -3.459, 0.0});

Keyframe local_key(double t, double x, double y, double z, double heading = 0.0) {
  return Keyframe{t, LocalPosition{x, y, z}, Attitude{heading, -10.0, 0.0}};
}

TEST(TrajectoryTest, PassesThroughEveryKeyframe) {
  const std::vector<Keyframe> keys{
      Keyframe{0.0, GeodeticPosition{36.90, -3.46, 2000.0}, Attitude{10.0, -5.0, 1.0}},
      Keyframe{4.0, GeodeticPosition{36.92, -3.45, 2100.0}, Attitude{20.0, -8.0, -2.0}},
      Keyframe{9.0, GeodeticPosition{36.95, -3.40, 1900.0}, Attitude{45.0, -12.0, 0.0}}};
  for (const Keyframe& key : keys) {
    const TrajectoryPoint p = interpolate_trajectory(kFrame, keys, key.time_s);
    const LocalPosition expected = kFrame.to_local(std::get<GeodeticPosition>(key.position));
    EXPECT_NEAR(p.position.x_m, expected.x_m, 1e-9);
    EXPECT_NEAR(p.position.y_m, expected.y_m, 1e-9);
    EXPECT_NEAR(p.position.z_m, expected.z_m, 1e-9);
    EXPECT_NEAR(p.attitude.heading_deg, key.attitude.heading_deg, 1e-12);
    EXPECT_NEAR(p.attitude.pitch_deg, key.attitude.pitch_deg, 1e-12);
    EXPECT_NEAR(p.attitude.roll_deg, key.attitude.roll_deg, 1e-12);
  }
}

TEST(TrajectoryTest, TwoKeysGiveConstantVelocity) {
  const std::vector<Keyframe> keys{local_key(2.0, 0.0, 0.0, 1000.0), local_key(6.0, 400.0, -80.0, 1200.0)};
  for (const double t : {2.5, 3.0, 4.0, 5.9}) {
    const double f = (t - 2.0) / 4.0;
    const TrajectoryPoint p = interpolate_trajectory(kFrame, keys, t);
    EXPECT_NEAR(p.position.x_m, 400.0 * f, 1e-9) << t;
    EXPECT_NEAR(p.position.y_m, -80.0 * f, 1e-9) << t;
    EXPECT_NEAR(p.position.z_m, 1000.0 + 200.0 * f, 1e-9) << t;
  }
}

TEST(TrajectoryTest, ConstantAccelerationIsExactBetweenInteriorKeys) {
  // x = 3 t^2 at uneven key times; [1, 3] has interior keys at both ends.
  std::vector<Keyframe> keys;
  for (const double t : {0.0, 1.0, 3.0, 4.5}) keys.push_back(local_key(t, 3.0 * t * t, 0.0, 500.0));
  for (const double t : {1.2, 2.0, 2.7}) {
    EXPECT_NEAR(interpolate_trajectory(kFrame, keys, t).position.x_m, 3.0 * t * t, 1e-9) << t;
  }
}

TEST(TrajectoryTest, VelocityIsContinuousAcrossAKey) {
  const std::vector<Keyframe> keys{local_key(0.0, 0.0, 0.0, 100.0), local_key(2.0, 100.0, 50.0, 100.0),
                                   local_key(3.0, 120.0, 200.0, 150.0)};
  const double e = 1e-5;
  const auto x = [&](double t) { return interpolate_trajectory(kFrame, keys, t).position.y_m; };
  const double left = (x(2.0) - x(2.0 - e)) / e, right = (x(2.0 + e) - x(2.0)) / e;
  EXPECT_NEAR(left, right, 5e-3);  // one-sided differences: O(step x acceleration); a kink is O(10)
}

TEST(TrajectoryTest, HeadingTurnsThroughNorthAndPoseHoldsOutsideTheKeys) {
  const std::vector<Keyframe> keys{local_key(0.0, 0.0, 0.0, 100.0, 350.0),
                                   local_key(1.0, 10.0, 0.0, 100.0, 10.0)};
  EXPECT_NEAR(interpolate_trajectory(kFrame, keys, 0.5).attitude.heading_deg, 0.0, 1e-9);
  EXPECT_NEAR(interpolate_trajectory(kFrame, keys, 0.25).attitude.heading_deg, 355.0, 1e-9);
  EXPECT_NEAR(interpolate_trajectory(kFrame, keys, 0.75).attitude.heading_deg, 5.0, 1e-9);
  EXPECT_EQ(interpolate_trajectory(kFrame, keys, -5.0).position.x_m, 0.0);
  EXPECT_EQ(interpolate_trajectory(kFrame, keys, 50.0).position.x_m, 10.0);
  EXPECT_NEAR(interpolate_trajectory(kFrame, keys, 50.0).attitude.heading_deg, 10.0, 1e-12);
}

}  // namespace
}  // namespace littoral::geo
