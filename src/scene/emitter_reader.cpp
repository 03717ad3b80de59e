#include "scene/detail/emitter_reader.hpp"

#include "scene/detail/boat_reader.hpp"

#include <string>

namespace littoral::detail {
namespace {

// The launch and the puff: every key but the place.
void read_launch(TomlTableReader& table, emitters::EmitterConfig& e) {
  e.line = table.line();
  if (auto velocity = table.optional_number_array("velocity_mps", {-500.0, 500.0, "m/s"}, 3)) {
    if (velocity->size() != 3) table.fail_value("velocity_mps", "three numbers: the launch velocity in m/s");
    e.velocity_mps = {(*velocity)[0], (*velocity)[1], (*velocity)[2]};
  }
  e.spread = table.number_or("spread", e.spread, {0.0, 2.0, "of the launch speed"});
  e.rate_hz = table.number_or("rate_hz", e.rate_hz, {0.0, 1.0e4, "puffs a second", true, false});
  emitters::PuffProperties& p = e.puff;
  p.radius_m = table.number_or("radius_m", p.radius_m, {0.0, 1000.0, "metres", true, false});
  p.growth_mps = table.number_or("growth_mps", p.growth_mps, {0.0, 100.0, "m/s"});
  p.life_s = table.number_or("life_s", p.life_s, {0.0, 3600.0, "seconds", true, false});
  p.temperature_k = table.number_or("temperature_k", p.temperature_k, {150.0, 3000.0, "kelvin"});
  p.cooling_s = table.number_or("cooling_s", p.cooling_s, {0.0, 3600.0, "seconds (0: does not cool)"});
  p.emissivity = table.number_or("emissivity", p.emissivity, {0.0, 1.0, ""});
  p.emissivity_decay_s = table.number_or("emissivity_decay_s", p.emissivity_decay_s, {0.0, 3600.0, "seconds (0: constant)"});
  p.optical_depth = table.number_or("optical_depth", p.optical_depth, {0.0, 100.0, ""});
  if (auto albedo = table.optional_number_array("albedo", {0.0, 1.0, ""}, 3)) {
    if (albedo->size() != 3) table.fail_value("albedo", "three numbers in [0, 1]: red, green, blue");
    p.albedo = {(*albedo)[0], (*albedo)[1], (*albedo)[2]};
  }
  p.laser_reflectance = table.number_or("laser_reflectance", p.laser_reflectance, {0.0, 1.0, ""});
  p.drag_s = table.number_or("drag_s", p.drag_s, {0.0, 1000.0, "seconds", true, false});
  p.wind_drift = table.number_or("wind_drift", p.wind_drift, {0.0, 2.0, "of the wind"});
  p.buoyant = table.boolean_or("buoyant", p.buoyant);
}

}  // namespace

emitters::EmitterConfig read_plume(TomlTableReader& table, std::size_t index) {
  emitters::EmitterConfig e;
  e.name = table.optional_string("name", "a name for the plume").value_or("plume " + std::to_string(index + 1));
  const NumberRange body{-1000.0, 1000.0, "metres (body frame)"};
  e.position_m = {table.number("x_m", body), table.number("y_m", body), table.number("z_m", body)};
  read_launch(table, e);
  table.finish();
  return e;
}

std::vector<FreeEmitterConfig> read_free_emitters(TomlTableReader& root) {
  std::vector<FreeEmitterConfig> out;
  if (!root.has("emitter")) return out;
  for (TomlTableReader& table : root.array_of_tables("emitter", "an array of [[emitter]] tables")) {
    FreeEmitterConfig free;
    emitters::EmitterConfig& e = free.emitter;
    e.name = table.optional_string("name", "a name for the emitter").value_or("emitter " + std::to_string(out.size() + 1));
    TomlTableReader place = table.table("position", "a table {lat_deg, lon_deg} or {x_m, y_m}");
    free.place = read_place(place, table, "position");
    e.position_m.z = table.number_or("height_m", 0.0, {-100.0, 1.0e5, "metres above the sea level"});
    e.start_s = table.number_or("start_s", 0.0, {0.0, 1.0e6, "seconds after the scene's start"});
    e.duration_s = table.number_or("duration_s", 0.0, {0.0, 1.0e6, "seconds (0: for ever)"});
    read_launch(table, e);
    table.finish();
    out.push_back(std::move(free));
  }
  return out;
}

}  // namespace littoral::detail
