// The sensor as OpenCV and ROS describe it, against littoral's own geometry: K's pinhole
// projection of a pixel ray lands on the pixel's centre in OpenCV's convention (littoral's
// (i + 0.5, j + 0.5) is OpenCV's (i, j)); the ENU and ECEF extrinsics carry the camera's
// position and turn its rays exactly as the scene frame does; the UTM extrinsics put the camera
// where PROJ puts it (EPSG:326zz) and its axes along the grid.

#include "geo/camera_model.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <random>

namespace littoral::geo {
namespace {

const SceneFrame kFrame(GeodeticPosition{19.30, -155.20, 0.0});

SensorPose oblique_pose() {
  CameraConfig camera;
  camera.position = LocalPosition{9000.0, -1500.0, 300.0};
  camera.attitude = {200.0, -6.0, 2.0};
  return make_sensor_pose(kFrame, camera);
}

TEST(CameraModelTest, KProjectsEachPixelRayOntoThePixelCentre) {
  const PinholeIntrinsics intrinsics{640, 360, 60.0};
  const CameraInfo info = camera_info(intrinsics);
  EXPECT_EQ(info.distortion_model, "plumb_bob");
  EXPECT_DOUBLE_EQ(info.K[2], 319.5);
  EXPECT_DOUBLE_EQ(info.K[5], 179.5);
  EXPECT_DOUBLE_EQ(info.K[0], intrinsics.focal_length_px());
  EXPECT_DOUBLE_EQ(info.P[3], 0.0);
  for (const double d : info.D) EXPECT_EQ(d, 0.0);
  const SensorPose pose = oblique_pose();
  const glm::dmat3 axes = opencv_axes_in_enu(pose);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(0.0, 640.0), v(0.0, 360.0);
  for (int k = 0; k < 50; ++k) {
    const glm::dvec2 pixel(u(random), v(random));  // littoral's image coordinates
    const glm::dvec3 camera = glm::transpose(axes) * pixel_ray(intrinsics, pose, pixel);
    ASSERT_GT(camera.z, 0.0);  // in front: OpenCV's z forward
    const double x = info.K[0] * camera.x / camera.z + info.K[2];
    const double y = info.K[4] * camera.y / camera.z + info.K[5];
    EXPECT_NEAR(x, pixel.x - 0.5, 1e-9);
    EXPECT_NEAR(y, pixel.y - 0.5, 1e-9);
  }
}

TEST(CameraModelTest, EnuAndEcefExtrinsicsPlaceAndTurnTheCamera) {
  const SensorPose pose = oblique_pose();
  const CameraExtrinsics e = camera_extrinsics(kFrame, pose);
  const glm::dvec3 origin_enu(e.enu[3]);
  EXPECT_LT(glm::length(origin_enu - pose.position_enu), 1e-9);
  const glm::dvec3 origin_ecef(e.ecef[3]);
  EXPECT_LT(glm::length(origin_ecef - kFrame.to_ecef(pose.geodetic)), 1e-6);
  // A point 1 km along the camera's z axis: the same place through either extrinsic.
  const glm::dvec4 ahead(0.0, 0.0, 1000.0, 1.0);
  const glm::dvec3 in_enu(e.enu * ahead), in_ecef(e.ecef * ahead);
  EXPECT_LT(glm::length(in_enu - (pose.position_enu + 1000.0 * pose.forward())), 1e-9);
  const glm::dvec3 expected = kFrame.to_ecef(kFrame.enu_to_geodetic(in_enu));
  EXPECT_LT(glm::length(in_ecef - expected), 1e-6);
  // Rotations are rotations.
  for (const glm::dmat4* m : {&e.enu, &e.ecef, &e.map, &e.utm}) {
    const glm::dmat3 r(*m);
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-12);
    const glm::dmat3 rrt = r * glm::transpose(r);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(rrt[i][j], i == j ? 1.0 : 0.0, 1e-12);
    }
  }
}

TEST(CameraModelTest, UtmExtrinsicsAgreeWithProj) {
  const SensorPose pose = oblique_pose();
  const CameraExtrinsics e = camera_extrinsics(kFrame, pose);
  EXPECT_EQ(e.utm_epsg, 32605);  // Kilauea: UTM zone 5 north
  EXPECT_EQ(e.utm_zone, "5N");
  OGRSpatialReference wgs84, utm;
  wgs84.importFromEPSG(4326);
  utm.importFromEPSG(32605);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> to_utm(OGRCreateCoordinateTransformation(&wgs84, &utm));
  ASSERT_NE(to_utm, nullptr);
  double x = pose.geodetic.lon_deg, y = pose.geodetic.lat_deg;
  ASSERT_TRUE(to_utm->Transform(1, &x, &y));
  EXPECT_NEAR(e.utm[3][0], x, 1e-3);
  EXPECT_NEAR(e.utm[3][1], y, 1e-3);
  EXPECT_DOUBLE_EQ(e.utm[3][2], pose.geodetic.height_m);
  // The camera's forward axis in the grid: towards where PROJ puts a point 10 m ahead (within
  // the grid's point scale, which turns nothing: the projection is conformal).
  const glm::dvec3 ahead_enu = pose.position_enu + 10.0 * pose.forward();
  const GeodeticPosition ahead = kFrame.enu_to_geodetic(ahead_enu);
  double ax = ahead.lon_deg, ay = ahead.lat_deg;
  ASSERT_TRUE(to_utm->Transform(1, &ax, &ay));
  const glm::dvec3 forward_grid(e.utm[2]);
  const glm::dvec2 horizontal(ax - x, ay - y);
  EXPECT_NEAR(std::atan2(forward_grid.y, forward_grid.x), std::atan2(horizontal.y, horizontal.x), 1e-6);
}

}  // namespace
}  // namespace littoral::geo
