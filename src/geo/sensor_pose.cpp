#include "geo/sensor_pose.hpp"

#include "core/check.hpp"

#include <GeographicLib/Math.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

namespace littoral::geo {
namespace {

double sind(double degrees) { return GeographicLib::Math::sind(degrees); }
double cosd(double degrees) { return GeographicLib::Math::cosd(degrees); }

}  // namespace

double PinholeIntrinsics::focal_length_px() const {
  LITTORAL_CHECK(width_px > 0 && fov_x_deg > 0.0 && fov_x_deg < 180.0, "invalid intrinsics");
  return 0.5 * width_px / GeographicLib::Math::tand(0.5 * fov_x_deg);
}

double PinholeIntrinsics::fov_y_deg() const {
  return 2.0 * GeographicLib::Math::atan2d(0.5 * height_px, focal_length_px());
}

glm::dmat3 camera_axes_in_level_frame(const Attitude& attitude) {
  const double sh = sind(attitude.heading_deg), ch = cosd(attitude.heading_deg);
  const double sp = sind(attitude.pitch_deg), cp = cosd(attitude.pitch_deg);
  const double sr = sind(attitude.roll_deg), cr = cosd(attitude.roll_deg);
  const glm::dvec3 forward(sh * cp, ch * cp, sp);
  const glm::dvec3 right0(ch, -sh, 0.0);
  const glm::dvec3 up0 = glm::cross(right0, forward);
  const glm::dvec3 right = cr * right0 - sr * up0;
  const glm::dvec3 up = sr * right0 + cr * up0;
  return glm::dmat3(right, up, -forward);
}

SensorPose make_sensor_pose(const SceneFrame& frame, const GeodeticPosition& position,
                            const Attitude& attitude) {
  SensorPose pose;
  pose.geodetic = position;
  pose.position_enu = frame.to_enu(position);
  pose.camera_to_enu = frame.level_frame_in_enu(position) * camera_axes_in_level_frame(attitude);
  return pose;
}

SensorPose make_sensor_pose(const SceneFrame& frame, const CameraConfig& sensor) {
  const GeodeticPosition position = std::visit(
      [&frame](const auto& given) -> GeodeticPosition {
        if constexpr (std::is_same_v<std::decay_t<decltype(given)>, LocalPosition>) {
          return frame.to_geodetic(given);
        } else {
          return given;
        }
      },
      sensor.position);
  return make_sensor_pose(frame, position, sensor.attitude);
}

PinholeIntrinsics intrinsics_of(const CameraConfig& sensor) {
  return {sensor.width_px, sensor.height_px, sensor.fov_x_deg, sensor.distortion};
}

std::optional<PinholeIntrinsics> lens_base_intrinsics(const PinholeIntrinsics& lens, double max_scale) {
  const double f = lens.focal_length_px();
  const double cx = 0.5 * lens.width_px, cy = 0.5 * lens.height_px;
  double reach_x = 0.0, reach_y = 0.0;  // the largest |x| and |y| of the undistorted border
  const auto visit = [&](double u, double v) {
    const auto p = undistort(lens.distortion, {(u - cx) / f, (v - cy) / f});
    if (!p) return false;
    reach_x = std::max(reach_x, std::abs(p->x));
    reach_y = std::max(reach_y, std::abs(p->y));
    return true;
  };
  for (int u = 0; u <= lens.width_px; ++u) {
    if (!visit(u, 0.0) || !visit(u, lens.height_px)) return std::nullopt;
  }
  for (int v = 0; v <= lens.height_px; ++v) {
    if (!visit(0.0, v) || !visit(lens.width_px, v)) return std::nullopt;
  }
  PinholeIntrinsics base;
  base.width_px = 2 * static_cast<int>(std::ceil(reach_x * f)) + 2;
  base.height_px = 2 * static_cast<int>(std::ceil(reach_y * f)) + 2;
  if (base.width_px > max_scale * lens.width_px || base.height_px > max_scale * lens.height_px) return std::nullopt;
  base.fov_x_deg = 2.0 * std::atan(0.5 * base.width_px / f) * 180.0 / std::numbers::pi;
  return base;
}


PixelRays::PixelRays(const PinholeIntrinsics& intrinsics, const SensorPose& pose)
    : intrinsics_(intrinsics), pose_(pose), focal_px_(intrinsics.focal_length_px()),
      distorted_(is_distorted(intrinsics.distortion)) {}

glm::dvec3 PixelRays::operator()(glm::dvec2 uv) const {
  const double f = focal_px_;
  if (distorted_) {  // OpenCV's normalized coordinates: y down
    const glm::dvec2 distorted((uv.x - 0.5 * intrinsics_.width_px) / f, (uv.y - 0.5 * intrinsics_.height_px) / f);
    const glm::dvec2 p = undistort(intrinsics_.distortion, distorted).value_or(distorted);
    return glm::normalize(pose_.camera_to_enu * glm::dvec3(p.x, -p.y, -1.0));
  }
  const glm::dvec3 camera_direction(uv.x - 0.5 * intrinsics_.width_px, 0.5 * intrinsics_.height_px - uv.y, -f);
  return glm::normalize(pose_.camera_to_enu * camera_direction);
}

glm::dvec3 pixel_ray(const PinholeIntrinsics& intrinsics, const SensorPose& pose, glm::dvec2 uv) {
  return PixelRays(intrinsics, pose)(uv);
}

glm::dvec2 project_direction(const PinholeIntrinsics& intrinsics, const SensorPose& pose,
                             const glm::dvec3& direction_enu) {
  const glm::dvec3 c = glm::transpose(pose.camera_to_enu) * direction_enu;
  const double f = intrinsics.focal_length_px();
  if (is_distorted(intrinsics.distortion)) {
    const glm::dvec2 p = distort(intrinsics.distortion, {c.x / -c.z, -c.y / -c.z});
    return {0.5 * intrinsics.width_px + f * p.x, 0.5 * intrinsics.height_px + f * p.y};
  }
  return {0.5 * intrinsics.width_px + f * c.x / -c.z, 0.5 * intrinsics.height_px - f * c.y / -c.z};
}

glm::dmat4 camera_relative_view_projection(const PinholeIntrinsics& intrinsics,
                                           const SensorPose& pose, double near_m) {
  LITTORAL_CHECK(near_m > 0.0, "near plane must be positive");
  const glm::dmat3 enu_to_camera = glm::transpose(pose.camera_to_enu);
  const glm::dmat4 view(glm::dvec4(enu_to_camera[0], 0.0), glm::dvec4(enu_to_camera[1], 0.0),
                        glm::dvec4(enu_to_camera[2], 0.0), glm::dvec4(0.0, 0.0, 0.0, 1.0));
  const double f = intrinsics.focal_length_px();
  const double sx = 2.0 * f / intrinsics.width_px;
  const double sy = 2.0 * f / intrinsics.height_px;
  // Column-major: clip = (sx x, sy y, near, -z); depth = near / -z in (0, 1] for -z >= near.
  glm::dmat4 projection(0.0);
  projection[0][0] = sx;
  projection[1][1] = sy;
  projection[3][2] = near_m;
  projection[2][3] = -1.0;
  return projection * view;
}

}  // namespace littoral::geo
