#pragma once
// What the world is at a frame's time, as the frame records it: each boat's pose (scene frame
// and geodetic), attitude, velocity, the still water's depth under it and its parts' material
// codes in the G-buffer. Plain data (world/sidecar.hpp writes it).

#include "core/positions.hpp"

#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace littoral::world {

struct BoatTruth {
  std::string name;
  glm::dvec3 local_m{0.0};         // scene frame: x east, y north, z above the ellipsoid
  GeodeticPosition geodetic;
  double heading_deg = 0.0;        // clockwise from north, [0, 360)
  double pitch_deg = 0.0;          // bow up
  double roll_deg = 0.0;           // port up
  glm::dvec3 velocity_mps{0.0};    // scene frame
  std::optional<double> water_depth_m;  // the still water the boat felt; none: deep or no data
  std::map<std::string, int> part_material_codes;  // the G-buffer's class code of each part
};

struct GroundTruth {
  double time_s = 0.0;
  std::vector<BoatTruth> boats;  // empty without boats
};

}  // namespace littoral::world
