#pragma once
// A waypoint autopilot for a boat: it steers along the geodesic from the boat
// to its next waypoint (GeographicLib's WGS84 geodesic azimuth, so waypoints may be far apart and
// far from the scene's anchor) and holds a cruise speed with the stern thruster. Rudder: a PD law
// on the heading error (true headings, the boat's from a point on its bow line) and the yaw rate;
// throttle: a PI law on the speed error, the integral clamped (no wind-up). A waypoint counts as
// reached within the arrival radius; after the last one the throttle goes to zero and the rudder
// amidships. Plain C++.

#include "core/positions.hpp"
#include "geo/scene_frame.hpp"
#include "vessel/vessel.hpp"

#include <vector>

namespace littoral::vessel {

struct AutopilotConfig {
  std::vector<GeodeticPosition> waypoints;
  double cruise_speed_mps = 5.0;
  double arrival_radius_m = 20.0;
  double max_rudder_rad = 0.5;       // about 30 degrees
  double heading_gain = 1.5;         // rudder (rad) per rad of heading error
  double yaw_rate_gain = 3.0;        // rudder (rad) per rad/s of yaw rate
  double speed_gain = 0.4;           // throttle per m/s of speed error
  double speed_integral_gain = 0.05; // throttle per m of accumulated speed error
};

class Autopilot {
 public:
  // `frame` must outlive the autopilot.
  Autopilot(AutopilotConfig config, const geo::SceneFrame& frame);

  // Sets the boat's throttle and rudder for its present state; `dt_s` advances the speed integral.
  void steer(Vessel& boat, double dt_s);

  std::size_t next_waypoint() const { return next_; }
  bool finished() const { return next_ >= config_.waypoints.size(); }
  double distance_to_next_m() const { return distance_m_; }
  // The boat's true heading (degrees clockwise from north) at its present state.
  double true_heading_deg(const Vessel& boat) const;

 private:
  AutopilotConfig config_;
  const geo::SceneFrame* frame_;
  std::size_t next_ = 0;
  double speed_integral_ = 0.0;
  double distance_m_ = 0.0;
};

}  // namespace littoral::vessel
