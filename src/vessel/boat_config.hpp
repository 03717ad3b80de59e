#pragma once
// A boat as a scene describes it (docs/scene-file.md, "[[boat]]"): hull, mass, start, propulsion,
// autopilot, the water sampling grid, and each part's material and hot spots. Plain data.

#include "core/positions.hpp"
#include "emitters/emitter_config.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace littoral::vessel {

// A boat (src/vessel/): a faceted hull floating on the scene's sea (the [ocean]'s waves, else
// calm water at the sea level), moved by its own 6-DOF dynamics from scene.time_s on, and drawn
// in every pass. Body frame: x to the bow, y to port, z up, z = 0 the design waterline.
enum class HullShape { kBox, kWigley, kPlaning, kObj };

// A boat part's material for every sensor: the row of the material class
// `base` (data/materials/materials.csv; default vessel_hull) with any of these replaced; an OBJ
// part's visual albedo, specular and shininess default to its .mtl's Kd, Ks and Ns. Checked
// against the hull's parts (and `base` against the classes) when the fleet is built.
struct BoatPartConfig {
  std::string part;                    // "hull", "deck" or an OBJ usemtl material
  std::string base = "vessel_hull";
  std::optional<std::array<double, 3>> albedo;
  std::optional<double> temperature_k, sun_heating_k, emissivity_mwir, emissivity_lwir,
      reflectance_1064, reflectance_1550, specular, shininess;
  int line = 0;                        // of the table in the scene file, for errors
};

// A hot spot on a boat (engine, exhaust): the surface near the body-frame point is heated
// towards temperature_k, T = T_part + (T_hot - T_part) exp(-d^2 / r^2) at distance d (the
// hottest spot where several overlap).
struct HotSpotConfig {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;  // body frame: x to the bow, y to port, z up
  double radius_m = 0.5;
  double temperature_k = 350.0;
};

struct BoatConfig {
  std::string name;                       // unique among the boats
  HullShape hull = HullShape::kWigley;
  std::filesystem::path obj;              // kObj: the mesh (metres, body frame)
  double length_m = 10.0;
  double beam_m = 3.0;
  double draft_m = 0.8;                   // design draft: below the waterline
  double freeboard_m = 1.0;               // above it
  double deadrise_deg = 15.0;             // planing hull: the V bottom's angle
  std::optional<double> mass_kg;          // default: floats at the design draft (box, Wigley)
  // Horizontal start: geodetic (height ignored) or the scene frame; the boat starts on the
  // still water at its design draft.
  std::variant<GeodeticPosition, LocalPosition> position;
  double heading_deg = 0.0;               // clockwise from north
  double speed_mps = 0.0;                 // initial speed ahead
  double max_thrust_n = 0.0;              // the stern thruster; 0: none
  double throttle = 0.0;                  // [-1, 1]
  double rudder_deg = 0.0;                // thrust deflected to port: the boat turns to starboard
  // A waypoint autopilot (vessel/autopilot.hpp) when non-empty: it sets throttle and rudder.
  std::vector<std::variant<GeodeticPosition, LocalPosition>> waypoints;
  double cruise_speed_mps = 5.0;
  double arrival_radius_m = 20.0;
  // The physics samples the water under the hull on a grid of this spacing once a step
  // (vessel/gridded_water.hpp); 0: at every vertex. Default: the hull's length / 20.
  std::optional<double> water_grid_m;
  std::vector<BoatPartConfig> parts;      // [[boat.part]]: materials other than vessel_hull
  std::vector<HotSpotConfig> hot_spots;   // [[boat.hot_spot]]
  // [[boat.plume]]: exhausts and smoke, body frame, launched relative to the boat
  // (emitters/emitter_config.hpp).
  std::vector<emitters::EmitterConfig> plumes;
};

}  // namespace littoral::vessel
