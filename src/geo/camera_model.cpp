#include "geo/camera_model.hpp"

#include <GeographicLib/Math.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace littoral::geo {
namespace {

using GeographicLib::Math;

glm::dmat4 transform(const glm::dmat3& rotation, const glm::dvec3& translation) {
  glm::dmat4 t(rotation);
  t[3] = glm::dvec4(translation, 1.0);
  return t;
}

// The anchor's east, north and up in ECEF.
glm::dmat3 enu_in_ecef(const GeodeticPosition& anchor) {
  const double sp = Math::sind(anchor.lat_deg), cp = Math::cosd(anchor.lat_deg);
  const double sl = Math::sind(anchor.lon_deg), cl = Math::cosd(anchor.lon_deg);
  return {glm::dvec3(-sl, cl, 0.0), glm::dvec3(-sp * cl, -sp * sl, cp), glm::dvec3(cp * cl, cp * sl, sp)};
}

}  // namespace

CameraInfo camera_info(const PinholeIntrinsics& intrinsics) {
  CameraInfo c;
  c.width = intrinsics.width_px;
  c.height = intrinsics.height_px;
  const double f = intrinsics.focal_length_px();
  const double cx = 0.5 * intrinsics.width_px - 0.5, cy = 0.5 * intrinsics.height_px - 0.5;
  c.K = {f, 0.0, cx, 0.0, f, cy, 0.0, 0.0, 1.0};
  c.D = intrinsics.distortion;
  c.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  c.P = {f, 0.0, cx, 0.0, 0.0, f, cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return c;
}

glm::dmat3 opencv_axes_in_enu(const SensorPose& pose) {
  return {pose.camera_to_enu[0], -pose.camera_to_enu[1], -pose.camera_to_enu[2]};
}

CameraExtrinsics camera_extrinsics(const SceneFrame& frame, const SensorPose& pose) {
  CameraExtrinsics e;
  const glm::dmat3 camera = opencv_axes_in_enu(pose);
  e.enu = transform(camera, pose.position_enu);
  e.ecef = transform(enu_in_ecef(frame.anchor()) * camera, frame.to_ecef(pose.geodetic));
  // The map frame's axes at the camera from the map-to-ENU Jacobian (conformal: orthogonal).
  const LocalPosition local = frame.to_local(pose.geodetic);
  glm::dmat3 jacobian(1.0);
  frame.local_to_enu(local, jacobian);
  const glm::dmat3 map_axes(glm::normalize(jacobian[0]), glm::normalize(jacobian[1]), glm::normalize(jacobian[2]));
  e.map = transform(glm::transpose(map_axes) * camera, {local.x_m, local.y_m, local.z_m});
  // UTM in the anchor's zone: grid north lies gamma clockwise of true north at the camera.
  const GeodeticPosition& a = frame.anchor();
  const int zone = GeographicLib::UTMUPS::StandardZone(a.lat_deg, a.lon_deg);
  const bool north = a.lat_deg >= 0.0;
  int used_zone = 0;
  bool used_north = north;
  double x = 0.0, y = 0.0, gamma = 0.0, k = 1.0;
  GeographicLib::UTMUPS::Forward(pose.geodetic.lat_deg, pose.geodetic.lon_deg, used_zone, used_north, x, y,
                                 gamma, k, zone);
  const glm::dmat3 level = frame.level_frame_in_enu(pose.geodetic);
  const double sg = Math::sind(gamma), cg = Math::cosd(gamma);
  const glm::dmat3 grid_axes(level * glm::dvec3(cg, -sg, 0.0), level * glm::dvec3(sg, cg, 0.0), level[2]);
  e.utm = transform(glm::transpose(grid_axes) * camera, {x, y, pose.geodetic.height_m});
  e.utm_epsg = zone == GeographicLib::UTMUPS::UPS ? (north ? 32661 : 32761) : (north ? 32600 : 32700) + zone;
  e.utm_zone = zone == GeographicLib::UTMUPS::UPS ? (north ? "UPS N" : "UPS S")
                                                  : std::to_string(zone) + (north ? "N" : "S");
  return e;
}

}  // namespace littoral::geo
