#pragma once
// A pinhole camera as a scene gives it: image size, horizontal field of view, the nearest and
// farthest distance it sees, and its fixed pose (geodetic or in the scene frame, with an
// attitude relative to the local level frame). sensor_pose.hpp turns it into intrinsics and a
// pose. Plain data.

#include "core/positions.hpp"

#include <array>
#include <variant>

namespace littoral::geo {

struct CameraConfig {
  int width_px = 640;
  int height_px = 480;
  double fov_x_deg = 60.0;  // full horizontal field of view of the pinhole camera
  double near_m = 1.0;      // nothing nearer than this is seen
  double max_range_m = 100000.0;  // nothing farther than this is seen
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3 (lens_distortion.hpp); zeros: none
  // The fixed pose; with a trajectory, its first keyframe's.
  std::variant<GeodeticPosition, LocalPosition> position;
  Attitude attitude;
};

}  // namespace littoral::geo
