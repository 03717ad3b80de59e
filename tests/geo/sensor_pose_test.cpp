// Pinhole geometry: attitude conventions, pixel rays, projection, closed forms.

#include "geo/sensor_pose.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace littoral::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_vector_near(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

struct AttitudeCase {
  const char* name;
  Attitude attitude;
  glm::dvec3 forward;  // in the level frame (east, north, up)
  glm::dvec3 up;
};

const AttitudeCase kAttitudes[] = {
    {"north_level", {0.0, 0.0, 0.0}, {0, 1, 0}, {0, 0, 1}},
    {"east_level", {90.0, 0.0, 0.0}, {1, 0, 0}, {0, 0, 1}},
    {"south_up_45", {180.0, 45.0, 0.0}, {0, -std::sqrt(0.5), std::sqrt(0.5)}, {0, std::sqrt(0.5), std::sqrt(0.5)}},
    {"nadir_north_up", {0.0, -90.0, 0.0}, {0, 0, -1}, {0, 1, 0}},
    {"roll_right_down", {0.0, 0.0, 90.0}, {0, 1, 0}, {1, 0, 0}},
};

class AttitudeTest : public ::testing::TestWithParam<AttitudeCase> {};

TEST_P(AttitudeTest, AxesFollowHeadingPitchRoll) {
  const glm::dmat3 axes = camera_axes_in_level_frame(GetParam().attitude);
  expect_vector_near(-axes[2], GetParam().forward, 1e-12);
  expect_vector_near(axes[1], GetParam().up, 1e-12);
  expect_vector_near(glm::cross(axes[0], axes[1]), axes[2], 1e-12);  // right-handed
}

INSTANTIATE_TEST_SUITE_P(Conventions, AttitudeTest, ::testing::ValuesIn(kAttitudes),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(SensorPoseTest, FocalLengthAndVerticalFieldOfView) {
  const PinholeIntrinsics camera{640, 480, 90.0};
  EXPECT_NEAR(camera.focal_length_px(), 320.0, 1e-9);
  EXPECT_NEAR(camera.fov_y_deg(), 2.0 * std::atan(240.0 / 320.0) * 180.0 / kPi, 1e-9);
}

TEST(SensorPoseTest, PixelRaysAndProjectionAreInverse) {
  const SceneFrame frame({36.9, -3.4, 0.0});
  const SensorPose pose = make_sensor_pose(frame, {36.95, -3.45, 2000.0}, {30.0, -20.0, 5.0});
  const PinholeIntrinsics camera{64, 48, 60.0};
  expect_vector_near(pixel_ray(camera, pose, {32.0, 24.0}), pose.forward(), 1e-12);
  for (const glm::dvec2 uv : {glm::dvec2(0.5, 0.5), glm::dvec2(63.5, 10.25), glm::dvec2(7.0, 47.9)}) {
    const glm::dvec2 back = project_direction(camera, pose, pixel_ray(camera, pose, uv));
    EXPECT_NEAR(back.x, uv.x, 1e-9);
    EXPECT_NEAR(back.y, uv.y, 1e-9);
  }
  // The left and right image edges are fov/2 off the axis; rows grow downwards.
  const double half_fov = std::acos(glm::dot(pixel_ray(camera, pose, {0.0, 24.0}), pose.forward()));
  EXPECT_NEAR(half_fov * 180.0 / kPi, 30.0, 1e-9);
  EXPECT_GT(glm::dot(pixel_ray(camera, pose, {32.0, 0.0}), pose.camera_to_enu[1]), 0.0);
}

TEST(SensorPoseTest, ReversedZProjectionDepthIsNearOverDistance) {
  const SceneFrame frame({0.0, 0.0, 0.0});
  const SensorPose pose = make_sensor_pose(frame, {0.0, 0.0, 100.0}, {45.0, -10.0, 0.0});
  const PinholeIntrinsics camera{100, 50, 40.0};
  const glm::dmat4 clip_from_world = camera_relative_view_projection(camera, pose, 2.0);
  for (const double distance : {2.0, 10.0, 20000.0}) {
    const glm::dvec4 clip = clip_from_world * glm::dvec4(pose.forward() * distance, 1.0);
    EXPECT_NEAR(clip.x / clip.w, 0.0, 1e-12);
    EXPECT_NEAR(clip.y / clip.w, 0.0, 1e-12);
    EXPECT_NEAR(clip.z / clip.w, 2.0 / distance, 1e-15);
  }
  // The top-right pixel corner direction lands on clip (1, 1).
  const glm::dvec3 corner = pixel_ray(camera, pose, {100.0, 0.0});
  const glm::dvec4 clip = clip_from_world * glm::dvec4(corner * 50.0, 1.0);
  EXPECT_NEAR(clip.x / clip.w, 1.0, 1e-12);
  EXPECT_NEAR(clip.y / clip.w, 1.0, 1e-12);
}

TEST(SensorPoseTest, LocalAndGeodeticPositionsAgree) {
  const SceneFrame frame({36.958, -3.459, 0.0});
  CameraConfig sensor;
  sensor.position = LocalPosition{1500.0, -2500.0, 3000.0};
  sensor.attitude = {0.0, -90.0, 0.0};
  const SensorPose from_local = make_sensor_pose(frame, sensor);
  sensor.position = frame.to_geodetic({1500.0, -2500.0, 3000.0});
  const SensorPose from_geodetic = make_sensor_pose(frame, sensor);
  expect_vector_near(from_local.position_enu, from_geodetic.position_enu, 1e-6);
  // Nadir is the ellipsoid normal at the sensor, not the anchor's down axis.
  expect_vector_near(from_local.forward(), -frame.level_frame_in_enu(from_local.geodetic)[2], 1e-12);
}

}  // namespace
}  // namespace littoral::geo
