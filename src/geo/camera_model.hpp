#pragma once
// A sensor as the tools that consume its frames describe a camera: the OpenCV pinhole model and
// ROS sensor_msgs/CameraInfo (K, D, R, P; camera axes x right, y down, z forward; pixel centres
// at integer coordinates, (0, 0) the top-left pixel's), and its extrinsics as 4 x 4
// camera-to-frame transforms in the scene's ENU frame, ECEF, the scene's map frame (the
// transverse Mercator at the anchor) and the UTM zone of the anchor. littoral's own pixel
// convention puts pixel (i, j)'s centre at (i + 0.5, j + 0.5) (sensor_pose.hpp): the principal
// point is therefore (W/2 - 0.5, H/2 - 0.5). Plain C++.

#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"

#include <glm/mat4x4.hpp>

#include <array>
#include <string>

namespace littoral::geo {

struct CameraInfo {
  int width = 0;
  int height = 0;
  std::string distortion_model = "plumb_bob";
  std::array<double, 5> D{};   // k1, k2, p1 (t1), p2 (t2), k3: zero, an ideal pinhole
  std::array<double, 9> K{};   // row-major: fx 0 cx; 0 fy cy; 0 0 1
  std::array<double, 9> R{};   // rectification: identity (a monocular camera)
  std::array<double, 12> P{};  // row-major: fx 0 cx 0; 0 fy cy 0; 0 0 1 0
};

CameraInfo camera_info(const PinholeIntrinsics& intrinsics);

// The OpenCV camera's axes (x right, y down, z forward) in the anchor's ENU frame.
glm::dmat3 opencv_axes_in_enu(const SensorPose& pose);

// Camera-to-frame transforms (column vectors: p_frame = T p_camera, OpenCV camera axes).
struct CameraExtrinsics {
  glm::dmat4 enu{1.0};   // the scene's ENU frame at the anchor (Cartesian, metres)
  glm::dmat4 ecef{1.0};  // WGS84 ECEF (EPSG:4978)
  // The map frame at the camera: grid east, grid north (metres of the map, the point scale
  // left out) and up, the camera at its map position and height above the ellipsoid.
  glm::dmat4 map{1.0};
  glm::dmat4 utm{1.0};   // the same in the UTM zone of the anchor (utm_epsg)
  int utm_epsg = 0;      // 326zz north, 327zz south
  std::string utm_zone;  // e.g. "5N"
};

CameraExtrinsics camera_extrinsics(const SceneFrame& frame, const SensorPose& pose);

}  // namespace littoral::geo
