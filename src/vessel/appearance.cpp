#include "vessel/appearance.hpp"

#include "core/error.hpp"
#include "lcc/material_class.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace littoral::vessel {
namespace {

std::string part_names(const HullMesh& hull) {
  std::string names;
  for (const HullPart& p : hull.parts) names += (names.empty() ? "\"" : ", \"") + p.name + "\"";
  return names;
}

// The part's row: its base class's, the .mtl's visual colours, then the scene's values.
lcc::MaterialProperties part_material(const HullPart& part, const BoatPartConfig* config,
                                      const lcc::MaterialTable& base,
                                      const std::filesystem::path& scene_file) {
  const std::string base_name = config ? config->base : "vessel_hull";
  const auto base_class = lcc::material_from_name(base_name);
  if (!base_class) {
    throw SceneError(scene_file, config ? config->line : 0, "boat.part.base",
                     "key 'boat.part.base' = '" + base_name + "': expected a material class name "
                     "(data/materials/materials.csv, e.g. vessel_hull)");
  }
  lcc::MaterialProperties m = base[*base_class];
  m.texture_contrast = 0.0;  // boats have no land-cover region
  m.temperature_contrast_k = 0.0;
  if (part.diffuse) m.albedo = *part.diffuse;
  if (part.specular) m.specular = *part.specular;
  if (part.shininess) m.shininess = *part.shininess;
  if (!config) return m;
  if (config->albedo) m.albedo = *config->albedo;
  for (const auto& [value, field] :
       {std::pair{config->temperature_k, &lcc::MaterialProperties::temperature_k},
        std::pair{config->sun_heating_k, &lcc::MaterialProperties::sun_heating_k},
        std::pair{config->emissivity_mwir, &lcc::MaterialProperties::emissivity_mwir},
        std::pair{config->emissivity_lwir, &lcc::MaterialProperties::emissivity_lwir},
        std::pair{config->reflectance_1064, &lcc::MaterialProperties::reflectance_1064},
        std::pair{config->reflectance_1550, &lcc::MaterialProperties::reflectance_1550},
        std::pair{config->specular, &lcc::MaterialProperties::specular},
        std::pair{config->shininess, &lcc::MaterialProperties::shininess}}) {
    if (value) m.*field = *value;
  }
  return m;
}

BoatAppearance boat_appearance(const BoatConfig& boat, const HullMesh& hull,
                               lcc::MaterialTable& table, const std::filesystem::path& scene_file) {
  for (const BoatPartConfig& config : boat.parts) {
    const bool known = std::any_of(hull.parts.begin(), hull.parts.end(),
                                   [&](const HullPart& p) { return p.name == config.part; });
    if (!known) {
      throw SceneError(scene_file, config.line, "boat.part.name",
                       "key 'boat.part.name' = '" + config.part + "': boat '" + boat.name +
                           "' has no such part; its hull's parts are " + part_names(hull));
    }
  }
  BoatAppearance look;
  for (const HullPart& part : hull.parts) {
    const auto config = std::find_if(boat.parts.begin(), boat.parts.end(),
                                     [&](const BoatPartConfig& c) { return c.part == part.name; });
    look.part_codes.push_back(table.add_extra(part_material(
        part, config == boat.parts.end() ? nullptr : &*config, table, scene_file)));
  }
  for (const HotSpotConfig& s : boat.hot_spots) {
    look.hot_spots.push_back({{s.x_m, s.y_m, s.z_m}, s.radius_m, s.temperature_k});
  }
  return look;
}

}  // namespace

FleetAppearance fleet_appearance(const std::vector<BoatConfig>& boats,
                                 std::span<const HullMesh* const> hulls,
                                 const lcc::MaterialTable& base,
                                 const std::filesystem::path& scene_file) {
  FleetAppearance fleet{base, {}};
  std::size_t spots = 0;
  for (std::size_t i = 0; i < boats.size(); ++i) {
    fleet.boats.push_back(boat_appearance(boats[i], *hulls[i], fleet.materials, scene_file));
    spots += boats[i].hot_spots.size();
  }
  if (spots > kMaxHotSpots) {
    throw SceneError(scene_file, 0, "boat.hot_spot",
                     "key 'boat.hot_spot': " + std::to_string(spots) + " hot spots over all the boats; "
                     "expected at most " + std::to_string(kMaxHotSpots));
  }
  return fleet;
}

double surface_temperature(double part_temperature_k, std::span<const HotSpot> spots,
                           const glm::dvec3& body_point) {
  double t = part_temperature_k;
  for (const HotSpot& s : spots) {
    const glm::dvec3 d = body_point - s.centre_body;
    const double heated = part_temperature_k + (s.temperature_k - part_temperature_k) *
                                                   std::exp(-glm::dot(d, d) / (s.radius_m * s.radius_m));
    t = std::max(t, heated);
  }
  return t;
}

}  // namespace littoral::vessel
