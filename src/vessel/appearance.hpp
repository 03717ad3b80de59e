#pragma once
// What the sensors see of the boats: every hull part (vessel/hull.hpp) gets a
// material of its own, a row of the scene's material table (albedo, apparent-temperature model,
// emissivity per IR band, laser reflectance, Blinn-Phong; lcc/material_table.hpp) added as an
// extra code: the row of its [[boat.part]]'s base class (vessel_hull by default) with the
// table's values replaced, an OBJ part's visual colours from its .mtl. Hot spots (engines,
// exhausts) heat the surface near a body-frame point c_k of radius r_k:
//   T(p) = max(T_part, max_k [T_part + (T_k - T_part) exp(-|p - c_k|^2 / r_k^2)]),
// evaluated per fragment by the boat pass, which writes the part's code and T(p) into the
// G-buffer (lcc/surface_blend.hpp): the IR radiates eps B(T(p)), the ladar reflects the part's
// BRDF, the visual shows its albedo with its Blinn-Phong highlight. Plain C++.

#include "vessel/boat_config.hpp"
#include "lcc/material_table.hpp"
#include "vessel/hull.hpp"

#include <glm/vec3.hpp>

#include <filesystem>
#include <span>
#include <vector>

namespace littoral::vessel {

// Hot spots of all the boats of a scene together (the boat shader's uniform array).
inline constexpr std::size_t kMaxHotSpots = 32;

struct HotSpot {
  glm::dvec3 centre_body{0.0};
  double radius_m = 0.5;
  double temperature_k = 350.0;
};

struct BoatAppearance {
  std::vector<int> part_codes;  // per hull part: its material's code in the fleet's table
  std::vector<HotSpot> hot_spots;
};

struct FleetAppearance {
  lcc::MaterialTable materials;  // the base table with every boat part added
  std::vector<BoatAppearance> boats;
};

// `hulls[i]` is boats[i]'s hull. Throws SceneError naming `scene_file` and the [[boat.part]]
// line for a part the hull does not have (listing those it has) or an unknown base class, and
// for more than kMaxHotSpots hot spots; InputError when the parts exceed the extra codes.
FleetAppearance fleet_appearance(const std::vector<BoatConfig>& boats,
                                 std::span<const HullMesh* const> hulls,
                                 const lcc::MaterialTable& base,
                                 const std::filesystem::path& scene_file);

// T(p) above for a point of the hull (body frame) of a part at `part_temperature_k`.
double surface_temperature(double part_temperature_k, std::span<const HotSpot> spots,
                           const glm::dvec3& body_point);

}  // namespace littoral::vessel
