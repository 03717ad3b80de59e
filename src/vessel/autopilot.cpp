#include "vessel/autopilot.hpp"

#include <GeographicLib/Geodesic.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::vessel {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Wrapped into (-180, 180].
double wrapped_deg(double angle) {
  angle = std::fmod(angle, 360.0);
  if (angle > 180.0) angle -= 360.0;
  if (angle <= -180.0) angle += 360.0;
  return angle;
}

}  // namespace

Autopilot::Autopilot(AutopilotConfig config, const geo::SceneFrame& frame)
    : config_(std::move(config)), frame_(&frame) {}

double Autopilot::true_heading_deg(const Vessel& boat) const {
  const VesselState& s = boat.state();
  glm::dvec3 bow = s.orientation * glm::dvec3(1.0, 0.0, 0.0);
  bow.z = 0.0;
  const double length = std::max(glm::length(bow), 1e-9);
  const glm::dvec3 ahead = s.position + 10.0 * bow / length;
  const GeodeticPosition from = frame_->to_geodetic({s.position.x, s.position.y, 0.0});
  const GeodeticPosition to = frame_->to_geodetic({ahead.x, ahead.y, 0.0});
  double distance = 0.0, azimuth = 0.0, back = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(from.lat_deg, from.lon_deg, to.lat_deg, to.lon_deg,
                                           distance, azimuth, back);
  return azimuth;
}

void Autopilot::steer(Vessel& boat, double dt_s) {
  Thruster& thruster = boat.thruster();
  const VesselState& s = boat.state();
  const GeodeticPosition here = frame_->to_geodetic({s.position.x, s.position.y, 0.0});
  double azimuth = 0.0, back = 0.0;
  while (!finished()) {
    const GeodeticPosition& target = config_.waypoints[next_];
    GeographicLib::Geodesic::WGS84().Inverse(here.lat_deg, here.lon_deg, target.lat_deg,
                                             target.lon_deg, distance_m_, azimuth, back);
    if (distance_m_ > config_.arrival_radius_m) break;
    ++next_;
  }
  if (finished()) {
    thruster.throttle = 0.0;
    thruster.rudder_rad = 0.0;
    return;
  }
  // Compass error (positive: the waypoint lies to starboard). A positive rudder deflects the
  // thrust to port, which swings the stern to port and the bow to starboard; the yaw rate about
  // the body's z (up) is positive turning to port, i.e. the compass heading falling.
  const double error = wrapped_deg(azimuth - true_heading_deg(boat)) * kDegree;
  const double yaw_rate = s.angular_velocity.z;
  thruster.rudder_rad = std::clamp(config_.heading_gain * error + config_.yaw_rate_gain * yaw_rate,
                                   -config_.max_rudder_rad, config_.max_rudder_rad);
  const glm::dvec3 bow = s.orientation * glm::dvec3(1.0, 0.0, 0.0);
  const double speed_error = config_.cruise_speed_mps - glm::dot(s.velocity, bow);
  const double limit = 1.0 / std::max(config_.speed_integral_gain, 1e-9);
  speed_integral_ = std::clamp(speed_integral_ + speed_error * dt_s, -limit, limit);
  thruster.throttle = std::clamp(
      config_.speed_gain * speed_error + config_.speed_integral_gain * speed_integral_, -1.0, 1.0);
}

}  // namespace littoral::vessel
