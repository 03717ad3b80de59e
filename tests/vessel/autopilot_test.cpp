// The waypoint autopilot (vessel/autopilot.hpp): a 10 m Wigley hull with a 2 kN thruster, started
// at rest heading north, steers to a waypoint 400 m east and then one 400 m north of that along
// geodesics, holds its cruise speed on the way, and stops steering after the last one.

#include "vessel/autopilot.hpp"
#include "vessel/fleet.hpp"
#include "vessel/water_surface.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace littoral::vessel {
namespace {

constexpr GeodeticPosition kAnchor{19.30, -155.20, 0.0};

GeodeticPosition offset(const GeodeticPosition& from, double azimuth_deg, double distance_m) {
  GeodeticPosition to = from;
  GeographicLib::Geodesic::WGS84().Direct(from.lat_deg, from.lon_deg, azimuth_deg, distance_m,
                                          to.lat_deg, to.lon_deg);
  return to;
}

TEST(AutopilotTest, SteersAlongGeodesicsToEachWaypointAtCruiseSpeed) {
  const geo::SceneFrame frame(kAnchor);
  BoatConfig boat;
  boat.hull = HullShape::kWigley;
  boat.length_m = 10.0;
  boat.beam_m = 1.5;
  boat.draft_m = 0.6;
  boat.freeboard_m = 0.6;
  boat.max_thrust_n = 2000.0;
  VesselState start;
  start.orientation = glm::angleAxis(std::numbers::pi / 2.0, glm::dvec3(0.0, 0.0, 1.0));  // north
  Vessel vessel(vessel_config(boat), start);
  const GeodeticPosition first = offset(kAnchor, 90.0, 400.0);
  const GeodeticPosition second = offset(first, 0.0, 400.0);
  AutopilotConfig config;
  config.waypoints = {first, second};
  config.cruise_speed_mps = 3.0;
  Autopilot pilot(config, frame);
  const CalmWater calm;
  double time_to_first = -1.0, time_to_second = -1.0, speed_sum = 0.0;
  int cruising = 0;
  for (int step = 0; step < 30 * 600 && !pilot.finished(); ++step) {
    pilot.steer(vessel, kFleetStep_s);
    vessel.step(kFleetStep_s, calm);
    const double t = (step + 1) * kFleetStep_s;
    if (pilot.next_waypoint() >= 1 && time_to_first < 0.0) time_to_first = t;
    if (pilot.finished()) time_to_second = t;
    if (t > 60.0 && pilot.next_waypoint() == 0 && pilot.distance_to_next_m() > 60.0) {
      speed_sum += glm::length(vessel.state().velocity);
      ++cruising;
    }
    ASSERT_TRUE(std::isfinite(vessel.state().position.x));
  }
  ASSERT_GT(time_to_first, 0.0) << "never reached the first waypoint";
  ASSERT_GT(time_to_second, 0.0) << "never reached the second waypoint";
  std::printf("waypoints reached at %.0f s and %.0f s; cruise speed %.2f m/s\n", time_to_first,
              time_to_second, cruising ? speed_sum / cruising : 0.0);
  // 400 m at 3 m/s is 133 s, plus the turn and the acceleration.
  EXPECT_LT(time_to_first, 220.0);
  EXPECT_LT(time_to_second - time_to_first, 220.0);
  ASSERT_GT(cruising, 0);
  EXPECT_NEAR(speed_sum / cruising, 3.0, 0.3);
  // Done: the thruster is off and the rudder amidships.
  pilot.steer(vessel, kFleetStep_s);
  EXPECT_EQ(vessel.thruster().throttle, 0.0);
  EXPECT_EQ(vessel.thruster().rudder_rad, 0.0);
  // It ended within the arrival radius of the last waypoint.
  const GeodeticPosition end = frame.to_geodetic({vessel.state().position.x, vessel.state().position.y, 0.0});
  double distance = 0.0, a1 = 0.0, a2 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(end.lat_deg, end.lon_deg, second.lat_deg, second.lon_deg,
                                           distance, a1, a2);
  EXPECT_LT(distance, 25.0);
}

}  // namespace
}  // namespace littoral::vessel
