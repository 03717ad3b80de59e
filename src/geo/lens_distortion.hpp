#pragma once
// Brown–Conrady lens distortion in OpenCV's convention (the "plumb_bob" model of ROS
// CameraInfo; OpenCV's projectPoints): for normalized image coordinates (x, y) = (X/Z, Y/Z) of
// a camera point (x right, y down, z forward) and r^2 = x^2 + y^2,
//   x' = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2)
//   y' = y (1 + k1 r^2 + k2 r^4 + k3 r^6) + p1 (r^2 + 2 y^2) + 2 p2 x y
// and the pixel is (cx + f x', cy + f y'). Undistorting inverts it by Newton's method on the
// 2 x 2 Jacobian. A distorted sensor is rendered as a pinhole image that covers every ray of
// its pixels (sensor_pose.hpp, lens_base_intrinsics) and resampled (output/lens_remap.hpp).
// Plain C++.

#include <glm/vec2.hpp>

#include <array>
#include <optional>

namespace littoral::geo {

using DistortionCoefficients = std::array<double, 5>;  // k1, k2, p1, p2, k3 (OpenCV's order)

inline bool is_distorted(const DistortionCoefficients& d) {
  return d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0 || d[3] != 0.0 || d[4] != 0.0;
}

glm::dvec2 distort(const DistortionCoefficients& d, glm::dvec2 undistorted);

// The undistorted point whose distortion is `distorted`; nullopt when Newton's method does not
// reach 1e-12 (a lens too strong for the point, or past its fold).
std::optional<glm::dvec2> undistort(const DistortionCoefficients& d, glm::dvec2 distorted);

}  // namespace littoral::geo
