#include "scene/detail/boat_reader.hpp"

#include "scene/detail/emitter_reader.hpp"

#include <array>
#include <set>
#include <string>

namespace littoral::detail {

// {lat_deg, lon_deg} or {x_m, y_m}: where a boat starts, on the water, or an emitter stands.
std::variant<GeodeticPosition, LocalPosition> read_place(TomlTableReader& table,
                                                          TomlTableReader& parent,
                                                          std::string_view key) {
  const bool geodetic = table.has("lat_deg") || table.has("lon_deg");
  const bool local = table.has("x_m") || table.has("y_m");
  if (geodetic == local) {
    parent.fail_value(key, "either {lat_deg, lon_deg} or {x_m, y_m}, not both or none");
  }
  std::variant<GeodeticPosition, LocalPosition> position;
  if (geodetic) {
    position = GeodeticPosition{table.number("lat_deg", {-90.0, 90.0, "degrees"}),
                                table.number("lon_deg", {-180.0, 180.0, "degrees"}), 0.0};
  } else {
    position = LocalPosition{table.number("x_m", {-1.0e6, 1.0e6, "metres"}),
                             table.number("y_m", {-1.0e6, 1.0e6, "metres"}), 0.0};
  }
  table.finish();
  return position;
}

namespace {

std::variant<GeodeticPosition, LocalPosition> read_start(TomlTableReader& boat) {
  TomlTableReader table = boat.table("position", "a table {lat_deg, lon_deg} or {x_m, y_m}");
  return read_place(table, boat, "position");
}

// [[boat.part]]: a part's material, the base class's values replaced where given (the material
// table's ranges; temperatures up to 1500 K, for engine covers and exhausts).
BoatPartConfig read_part(TomlTableReader& table) {
  BoatPartConfig part;
  part.line = table.line();
  part.part = table.string("name", "a hull part: \"hull\", \"deck\" or an OBJ usemtl material");
  if (auto base = table.optional_string("base", "a material class name")) part.base = *base;
  if (auto albedo = table.optional_number_array("albedo", {0.0, 1.0, ""}, 3)) {
    if (albedo->size() != 3) table.fail_value("albedo", "three numbers in [0, 1]: red, green, blue");
    part.albedo = std::array<double, 3>{(*albedo)[0], (*albedo)[1], (*albedo)[2]};
  }
  const NumberRange fraction{0.0, 1.0, ""};
  const NumberRange emissivity{0.0, 1.0, "", true, false};
  part.temperature_k = table.optional_number("temperature_k", {150.0, 1500.0, "kelvin", true, false});
  part.sun_heating_k = table.optional_number("sun_heating_k", {0.0, 60.0, "kelvin"});
  part.emissivity_mwir = table.optional_number("emissivity_mwir", emissivity);
  part.emissivity_lwir = table.optional_number("emissivity_lwir", emissivity);
  part.reflectance_1064 = table.optional_number("reflectance_1064", fraction);
  part.reflectance_1550 = table.optional_number("reflectance_1550", fraction);
  part.specular = table.optional_number("specular", fraction);
  part.shininess = table.optional_number("shininess", {1.0, 10000.0, ""});
  table.finish();
  return part;
}

HotSpotConfig read_hot_spot(TomlTableReader& table) {
  HotSpotConfig spot;
  const NumberRange body{-1000.0, 1000.0, "metres (body frame)"};
  spot.x_m = table.number("x_m", body);
  spot.y_m = table.number("y_m", body);
  spot.z_m = table.number("z_m", body);
  spot.radius_m = table.number("radius_m", {0.0, 100.0, "metres", true, false});
  spot.temperature_k = table.number("temperature_k", {150.0, 2000.0, "kelvin", true, false});
  table.finish();
  return spot;
}

BoatConfig read_boat(TomlTableReader& table, const std::filesystem::path& scene_dir) {
  BoatConfig boat;
  boat.name = table.string("name", "a boat name");
  const std::string hull =
      table.string("hull", "\"box\", \"wigley\", \"planing\" or an OBJ file path");
  if (hull == "box") {
    boat.hull = HullShape::kBox;
  } else if (hull == "wigley") {
    boat.hull = HullShape::kWigley;
  } else if (hull == "planing") {
    boat.hull = HullShape::kPlaning;
  } else {
    boat.hull = HullShape::kObj;
    boat.obj = existing_file(table, "hull", "\"box\", \"wigley\", \"planing\" or an existing OBJ file",
                             scene_dir);
  }
  const NumberRange size{0.05, 500.0, "metres"};
  boat.length_m = table.number_or("length_m", 10.0, size);
  boat.beam_m = table.number_or("beam_m", 3.0, size);
  boat.draft_m = table.number_or("draft_m", 0.8, {0.01, 50.0, "metres"});
  boat.freeboard_m = table.number_or("freeboard_m", 1.0, {0.01, 50.0, "metres"});
  boat.deadrise_deg = table.number_or("deadrise_deg", 15.0, {0.0, 45.0, "degrees"});
  boat.mass_kg = table.optional_number("mass_kg", {0.0, 1.0e9, "kg", true, false});
  if (boat.hull == HullShape::kObj && !boat.mass_kg) {
    table.fail_value("hull", "an OBJ hull together with mass_kg (its draft is not known)");
  }
  boat.position = read_start(table);
  boat.heading_deg = table.number_or("heading_deg", 0.0, {0.0, 360.0, "degrees", false, true});
  boat.speed_mps = table.number_or("speed_mps", 0.0, {-20.0, 60.0, "m/s"});
  boat.max_thrust_n = table.number_or("max_thrust_n", 0.0, {0.0, 1.0e8, "newtons"});
  boat.throttle = table.number_or("throttle", 0.0, {-1.0, 1.0, ""});
  boat.rudder_deg = table.number_or("rudder_deg", 0.0, {-45.0, 45.0, "degrees"});
  boat.cruise_speed_mps = table.number_or("cruise_speed_mps", 5.0, {0.0, 60.0, "m/s"});
  boat.arrival_radius_m = table.number_or("arrival_radius_m", 20.0, {0.1, 1.0e5, "metres"});
  boat.water_grid_m = table.optional_number("water_grid_m", {0.0, 100.0, "metres"});
  if (table.has("waypoint")) {
    for (TomlTableReader& waypoint :
         table.array_of_tables("waypoint", "an array of [[boat.waypoint]] tables")) {
      boat.waypoints.push_back(read_place(waypoint, waypoint, "lat_deg"));
    }
    if (boat.max_thrust_n <= 0.0) {
      table.fail_value("waypoint", "waypoints together with max_thrust_n above 0 (the autopilot "
                                   "steers and drives with the stern thruster)");
    }
  }
  if (table.has("part")) {
    std::set<std::string> parts;
    for (TomlTableReader& part : table.array_of_tables("part", "an array of [[boat.part]] tables")) {
      boat.parts.push_back(read_part(part));
      if (!parts.insert(boat.parts.back().part).second) {
        part.fail("name", "part '" + boat.parts.back().part + "' has two [[boat.part]] tables");
      }
    }
  }
  if (table.has("hot_spot")) {
    for (TomlTableReader& spot : table.array_of_tables("hot_spot", "an array of [[boat.hot_spot]] tables")) {
      boat.hot_spots.push_back(read_hot_spot(spot));
    }
  }
  if (table.has("plume")) {
    for (TomlTableReader& plume : table.array_of_tables("plume", "an array of [[boat.plume]] tables")) {
      boat.plumes.push_back(read_plume(plume, boat.plumes.size()));
    }
  }
  table.finish();
  return boat;
}

}  // namespace

std::vector<BoatConfig> read_boats(TomlTableReader& root, const std::filesystem::path& scene_dir) {
  std::vector<BoatConfig> boats;
  if (!root.has("boat")) return boats;
  std::set<std::string> names;
  for (TomlTableReader& table : root.array_of_tables("boat", "an array of [[boat]] tables")) {
    boats.push_back(read_boat(table, scene_dir));
    if (!names.insert(boats.back().name).second) {
      table.fail("name", "boat name '" + boats.back().name + "' is used twice; boat names must be unique");
    }
  }
  return boats;
}

}  // namespace littoral::detail
