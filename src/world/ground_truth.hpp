#pragma once
// What the world is at a frame's time, as the frame records it: each boat's pose (scene frame
// and geodetic), attitude, velocity, the still water's depth under it and its parts' material
// codes in the G-buffer. Plain data (world/sidecar.hpp writes it).

#include "core/positions.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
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
  std::optional<std::size_t> wake_particles;  // with wakes: the particles it launched, alive
  std::optional<double> swept_volume_m3;      // with wakes: |volume| its hull swept so far
  std::optional<double> foam_area_m2;         // with wake foam: its patches' coverage x area
  std::optional<std::size_t> foam_patches;    // with wake foam: its patches alive
  std::optional<std::size_t> spray_puffs;     // with puffs: its spray alive
  std::optional<std::uint64_t> spray_launched;  // with puffs: its spray launched since the start
  std::optional<std::size_t> plume_puffs;     // with puffs: its plumes' puffs alive
};

// The billboard puffs at the frame's time (emitters/particle_cloud.hpp).
struct PuffTruth {
  std::size_t alive = 0;    // spray, plumes and free emitters
  std::size_t emitters = 0; // free emitters' puffs alive
  std::size_t dropped = 0;  // by the budget since the start
};

// The wave particles at the frame's time (wake/wave_particles.hpp's counters).
struct WakeTruth {
  std::size_t particles = 0;
  double volume_m3 = 0.0;          // their envelope volumes, signed
  double launched_abs_m3 = 0.0;
  double unlaunched_m3 = 0.0;      // swept with no wave to carry it
  double broken_m3 = 0.0;          // taken by the breaking cap
  std::uint64_t split = 0, died_shore = 0, died_faded = 0, died_age = 0, died_budget = 0;
  // The wakes' foam (wake/foam_patches.hpp); none with it off.
  struct Foam {
    std::size_t patches = 0;
    std::uint64_t laid_breaking = 0, laid_trail = 0, died_faded = 0, died_budget = 0;
  };
  std::optional<Foam> foam;
};

struct GroundTruth {
  double time_s = 0.0;
  std::vector<BoatTruth> boats;  // empty without boats
  std::optional<WakeTruth> wakes;  // none without wakes
  std::optional<PuffTruth> puffs;  // none without the puffs pass
};

}  // namespace littoral::world
