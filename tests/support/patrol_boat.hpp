#pragma once
// The boat of the tests on the Kilauea coast package (prep::test::prepare_kilauea_coast):
// a 24 m Wigley hull at 6 m/s heading west on open water, 9.5 km east and 5.2 km south of the
// anchor.

#include "vessel/boat_config.hpp"

namespace littoral::test {

inline vessel::BoatConfig patrol_boat() {
  vessel::BoatConfig boat;
  boat.name = "patrol";
  boat.length_m = 24.0;
  boat.beam_m = 5.0;
  boat.draft_m = 1.2;
  boat.freeboard_m = 2.0;
  boat.position = LocalPosition{9500.0, -5200.0, 0.0};
  boat.heading_deg = 270.0;
  boat.speed_mps = 6.0;
  return boat;
}

}  // namespace littoral::test
