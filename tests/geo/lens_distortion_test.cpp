// Lens distortion against OpenCV's projectPoints formula (written out here from OpenCV's
// documentation, "Camera Calibration and 3D Reconstruction", for k1, k2, p1, p2, k3) on a grid of
// rays; undistortion inverts it; the distorted camera's pixel rays and projections are each
// other's inverse; the pinhole base covers every pixel's ray; the sidecar's D is the lens's.

#include "geo/camera_model.hpp"
#include "geo/lens_distortion.hpp"
#include "geo/sensor_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace littoral::geo {
namespace {

// cv::projectPoints for one camera-frame point (x right, y down, z forward), no rotation.
glm::dvec2 opencv_project(const glm::dvec3& p, double fx, double fy, double cx, double cy,
                          const DistortionCoefficients& d) {
  const double x1 = p.x / p.z, y1 = p.y / p.z;
  const double r2 = x1 * x1 + y1 * y1, r4 = r2 * r2, r6 = r4 * r2;
  const double k1 = d[0], k2 = d[1], p1 = d[2], p2 = d[3], k3 = d[4];
  const double x2 = x1 * (1 + k1 * r2 + k2 * r4 + k3 * r6) + 2 * p1 * x1 * y1 + p2 * (r2 + 2 * x1 * x1);
  const double y2 = y1 * (1 + k1 * r2 + k2 * r4 + k3 * r6) + p1 * (r2 + 2 * y1 * y1) + 2 * p2 * x1 * y1;
  return {fx * x2 + cx, fy * y2 + cy};
}

const DistortionCoefficients kLenses[] = {
    {-0.28, 0.07, 0.001, -0.0005, 0.0},  // barrel, a wide-angle lens
    {0.12, -0.03, -0.002, 0.001, 0.004},  // pincushion with a k3
};

TEST(LensDistortionTest, ProjectionIsOpenCvsOnAGridOfRays) {
  const SceneFrame frame({36.958, -3.459, 0.0});
  const SensorPose pose = make_sensor_pose(frame, {36.958, -3.459, 100.0}, {40.0, -30.0, 5.0});
  for (const DistortionCoefficients& d : kLenses) {
    const PinholeIntrinsics lens{640, 480, 70.0, d};
    const CameraInfo info = camera_info(lens);
    EXPECT_EQ(info.D, d);
    const glm::dmat3 axes = opencv_axes_in_enu(pose);
    for (double x = -0.6; x <= 0.6; x += 0.1) {
      for (double y = -0.45; y <= 0.45; y += 0.09) {
        const glm::dvec3 camera(x, y, 1.0);  // OpenCV camera frame
        const glm::dvec2 cv = opencv_project(camera, info.K[0], info.K[4], info.K[2], info.K[5], d);
        // littoral's pixel convention puts centres at +0.5 of OpenCV's.
        const glm::dvec2 uv = project_direction(lens, pose, axes * camera);
        EXPECT_NEAR(uv.x, cv.x + 0.5, 1e-9);
        EXPECT_NEAR(uv.y, cv.y + 0.5, 1e-9);
        // And back: the pixel's ray is the ray.
        const glm::dvec3 ray = pixel_ray(lens, pose, uv);
        EXPECT_LT(glm::length(ray - glm::normalize(axes * camera)), 1e-12);
      }
    }
  }
}

TEST(LensDistortionTest, UndistortInvertsDistort) {
  for (const DistortionCoefficients& d : kLenses) {
    for (double x = -0.7; x <= 0.7; x += 0.07) {
      for (double y = -0.5; y <= 0.5; y += 0.05) {
        const auto back = undistort(d, distort(d, {x, y}));
        ASSERT_TRUE(back.has_value()) << x << ", " << y;
        EXPECT_NEAR(back->x, x, 1e-12);
        EXPECT_NEAR(back->y, y, 1e-12);
      }
    }
  }
  EXPECT_FALSE(is_distorted({}));
  EXPECT_EQ(distort({}, {0.3, -0.2}), glm::dvec2(0.3, -0.2));
}

TEST(LensDistortionTest, BaseCoversEveryPixelsRay) {
  const SceneFrame frame({36.958, -3.459, 0.0});
  const SensorPose pose = make_sensor_pose(frame, {36.958, -3.459, 100.0}, {0.0, -45.0, 0.0});
  for (const DistortionCoefficients& d : kLenses) {
    const PinholeIntrinsics lens{320, 240, 70.0, d};
    const auto base = lens_base_intrinsics(lens);
    ASSERT_TRUE(base.has_value());
    EXPECT_FALSE(is_distorted(base->distortion));
    EXPECT_NEAR(base->focal_length_px(), lens.focal_length_px(), 1e-9);
    for (const glm::dvec2 corner : {glm::dvec2(0, 0), glm::dvec2(320, 0), glm::dvec2(0, 240), glm::dvec2(320, 240),
                                    glm::dvec2(160, 0), glm::dvec2(0, 120)}) {
      const glm::dvec2 uv = project_direction(*base, pose, pixel_ray(lens, pose, corner));
      EXPECT_GT(uv.x, 0.0);
      EXPECT_LT(uv.x, base->width_px);
      EXPECT_GT(uv.y, 0.0);
      EXPECT_LT(uv.y, base->height_px);
    }
  }
  // Barrel distortion spreads the border's rays wider than the image: the base is larger.
  EXPECT_GT(lens_base_intrinsics({320, 240, 70.0, kLenses[0]})->width_px, 320);
  // A lens folding back on itself within the image has no base.
  EXPECT_FALSE(lens_base_intrinsics({320, 240, 100.0, {-2.0, 0.0, 0.0, 0.0, 0.0}}).has_value());
}

}  // namespace
}  // namespace littoral::geo
