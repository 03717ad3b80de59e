#pragma once
// Pinhole sensor geometry: intrinsics, pose in the anchor's ENU frame, pixel rays and the
// reversed-Z projection the renderer uses. Camera axes follow OpenGL: x right, y up, looking
// along -z. Image rows are counted from the top, pixel (i, j) covers [i, i+1) x [j, j+1) and its
// centre is (i + 0.5, j + 0.5).

#include "core/positions.hpp"
#include "geo/camera_config.hpp"
#include "geo/lens_distortion.hpp"
#include "geo/scene_frame.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace littoral::geo {

struct PinholeIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fov_x_deg = 0.0;  // full horizontal field of view of the pinhole, (0, 180)
  DistortionCoefficients distortion{};  // lens_distortion.hpp; zeros: an ideal pinhole

  double focal_length_px() const;  // width / (2 tan(fov_x / 2))
  double fov_y_deg() const;        // square pixels
  bool operator==(const PinholeIntrinsics&) const = default;
};

struct SensorPose {
  glm::dvec3 position_enu{0.0};     // metres, anchor ENU frame
  glm::dmat3 camera_to_enu{1.0};    // columns: camera x (right), y (up), z (backwards) in ENU
  GeodeticPosition geodetic;        // the same position, geodetic

  glm::dvec3 forward() const { return -camera_to_enu[2]; }
};

// Camera axes in the local level frame (east, north, up) for a heading/pitch/roll attitude:
// forward = (sin h cos p, cos h cos p, sin p); roll turns right and up about forward.
glm::dmat3 camera_axes_in_level_frame(const Attitude& attitude);

SensorPose make_sensor_pose(const SceneFrame& frame, const GeodeticPosition& position,
                            const Attitude& attitude);

// The pose and intrinsics of a camera as a scene gives it (position geodetic or in the local frame).
SensorPose make_sensor_pose(const SceneFrame& frame, const CameraConfig& camera);
PinholeIntrinsics intrinsics_of(const CameraConfig& camera);

// The pinhole camera (no distortion, the same focal length, square pixels, centred) whose image
// holds the undistorted ray of every pixel of `lens` with a pixel to spare; nullopt when a
// border pixel does not undistort or the base would exceed `max_scale` times the lens's image
// on either axis.
std::optional<PinholeIntrinsics> lens_base_intrinsics(const PinholeIntrinsics& lens, double max_scale = 3.0);

// Unit direction (ENU) through image point (u, v) in pixels from the top-left corner, through
// the lens's distortion where it has one (the ray whose distorted image is (u, v)).
glm::dvec3 pixel_ray(const PinholeIntrinsics& intrinsics, const SensorPose& pose, glm::dvec2 uv);

// pixel_ray for the many pixels of one image: the focal length worked out once.
class PixelRays {
 public:
  PixelRays(const PinholeIntrinsics& intrinsics, const SensorPose& pose);
  glm::dvec3 operator()(glm::dvec2 uv) const;

 private:
  const PinholeIntrinsics& intrinsics_;
  const SensorPose& pose_;
  double focal_px_;
  bool distorted_;
};

// Image point (u, v) of a camera-relative ENU direction, distorted by the lens; only meaningful
// in front of the camera.
glm::dvec2 project_direction(const PinholeIntrinsics& intrinsics, const SensorPose& pose,
                             const glm::dvec3& direction_enu);

// World-to-clip of the pinhole (the distortion left out: a distorted sensor is drawn through
// its lens_base_intrinsics and resampled) for camera-relative ENU positions (the camera at the
// origin): rotation into the camera frame, then a reversed-Z perspective with an infinite far
// plane for clip depth in [0, 1] (glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)):
// depth = near / distance along -z.
glm::dmat4 camera_relative_view_projection(const PinholeIntrinsics& intrinsics,
                                           const SensorPose& pose, double near_m);

}  // namespace littoral::geo
