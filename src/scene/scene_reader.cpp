#include "scene/scene_reader.hpp"

#include "scene/detail/boat_reader.hpp"
#include "scene/detail/emitter_reader.hpp"
#include "scene/detail/ladar_reader.hpp"
#include "scene/detail/ocean_reader.hpp"
#include "scene/detail/toml_reader.hpp"
#include "core/error.hpp"
#include "lcc/material_class.hpp"
#include "lcc/material_table.hpp"
#include "geo/sensor_pose.hpp"
#include "points/gps_time.hpp"
#include "points/point_crs.hpp"
#include "vessel/appearance.hpp"
#include "vessel/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <array>
#include <system_error>
#include <tuple>

namespace littoral {
namespace {

using detail::NumberRange;
using detail::existing_file;
using detail::is_virtual_path;
using detail::TomlTableReader;

constexpr NumberRange kLatitude{-90.0, 90.0, "degrees"};
constexpr NumberRange kLongitude{-180.0, 180.0, "degrees"};
// From the deepest ocean trench to low earth orbit.
constexpr NumberRange kHeight{-12000.0, 1.0e6, "metres above the WGS84 ellipsoid"};
constexpr NumberRange kLocalCoordinate{-1.0e6, 1.0e6, "metres"};

using output::kImageNames;
constexpr auto& kDatumNames = terrain::kVerticalDatumNames;
using terrain::kResamplingNames;
constexpr std::array<std::string_view, 2> kTerrainRendererNames{"clipmap", "reference"};
using clipmap::kLevelDropNames;
// Keys that describe how to read a DEM; a package has fixed all of them.
constexpr std::array<std::string_view, 13> kDemOnlyKeys{
    "band",       "src_srs", "vertical_datum", "height_offset_m", "resolution_m", "resampling",
    "window",     "lcc",     "legend",         "bathymetry",      "water_mask",   "shelf_slope",
    "shelf_depth_m"};

bool is_url(const std::string& path) {
  return path.rfind("http://", 0) == 0 || path.rfind("https://", 0) == 0;
}

GeodeticPosition read_geodetic(TomlTableReader& table) {
  GeodeticPosition position;
  position.lat_deg = table.number("lat_deg", kLatitude);
  position.lon_deg = table.number("lon_deg", kLongitude);
  position.height_m = table.number("height_m", kHeight);
  return position;
}

LocalPosition read_local(TomlTableReader& table) {
  LocalPosition position;
  position.x_m = table.number("x_m", kLocalCoordinate);
  position.y_m = table.number("y_m", kLocalCoordinate);
  position.z_m = table.number("z_m", kHeight);
  return position;
}

std::variant<GeodeticPosition, LocalPosition> read_position(TomlTableReader& sensor) {
  TomlTableReader table =
      sensor.table("position", "a table {lat_deg, lon_deg, height_m} or {x_m, y_m, z_m}");
  const bool geodetic = table.has("lat_deg") || table.has("lon_deg") || table.has("height_m");
  const bool local = table.has("x_m") || table.has("y_m") || table.has("z_m");
  if (geodetic == local) {
    sensor.fail_value("position",
                      "either {lat_deg, lon_deg, height_m} or {x_m, y_m, z_m}, not both or none");
  }
  std::variant<GeodeticPosition, LocalPosition> position;
  if (geodetic) {
    position = read_geodetic(table);
  } else {
    position = read_local(table);
  }
  table.finish();
  return position;
}

Attitude read_attitude(TomlTableReader& sensor) {
  Attitude attitude;
  if (auto table = sensor.optional_table("orientation")) {
    attitude.heading_deg =
        table->number_or("heading_deg", 0.0, {0.0, 360.0, "degrees", false, true});
    attitude.pitch_deg = table->number_or("pitch_deg", 0.0, {-90.0, 90.0, "degrees"});
    attitude.roll_deg = table->number_or("roll_deg", 0.0, {-180.0, 180.0, "degrees"});
    table->finish();
  }
  return attitude;
}

std::vector<Keyframe> read_trajectory(TomlTableReader& sensor) {
  std::vector<Keyframe> keyframes;
  for (TomlTableReader& table :
       sensor.array_of_tables("keyframe", "[[sensor.keyframe]] tables {time_s, position, orientation}")) {
    Keyframe key;
    key.time_s = table.number("time_s", {0.0, 1.0e9, "seconds"});
    if (!keyframes.empty() && key.time_s <= keyframes.back().time_s) {
      table.fail_value("time_s", "a time after the previous keyframe's " +
                                     std::to_string(keyframes.back().time_s) + " s");
    }
    key.position = read_position(table);
    key.attitude = read_attitude(table);
    table.finish();
    keyframes.push_back(key);
  }
  return keyframes;
}

bool is_valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

// sensor.distortion = {k1, k2, p1, p2, k3} (OpenCV's plumb_bob; each optional, 0 by default):
// a lens whose image border undistorts and whose pinhole base stays within 3 times the image.
void read_distortion(TomlTableReader& sensor, SensorConfig& config) {
  auto table = sensor.optional_table("distortion");
  if (!table) return;
  const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
  for (std::size_t i = 0; i < 5; ++i) config.distortion[i] = table->number_or(names[i], 0.0, {-10.0, 10.0, ""});
  table->finish();
  if (!geo::lens_base_intrinsics(geo::intrinsics_of(config))) {
    sensor.fail_value("distortion", "a lens whose image border undistorts (Newton's method converges) and "
                                    "whose pinhole base image is at most 3 times the sensor's: weaker coefficients");
  }
}

SensorConfig read_sensor(TomlTableReader& table, const std::filesystem::path& scene_dir) {
  SensorConfig sensor;
  sensor.name = table.string("name", "a sensor name of letters, digits, '_' and '-'");
  if (!is_valid_name(sensor.name)) {
    table.fail_value("name", "a sensor name of letters, digits, '_' and '-' (used in file names)");
  }
  sensor.width_px = static_cast<int>(table.integer_or("width_px", 640, 1, 16384));
  sensor.height_px = static_cast<int>(table.integer_or("height_px", 480, 1, 16384));
  sensor.fov_x_deg = table.number_or("fov_x_deg", 60.0, {0.0, 170.0, "degrees", true, false});
  sensor.near_m = table.number_or("near_m", 1.0, {0.0, 1.0e4, "metres", true, false});
  sensor.max_range_m = table.number_or("max_range_m", 1.0e5, {0.0, 1.0e7, "metres", true, false});
  if (sensor.max_range_m <= sensor.near_m) {
    table.fail_value("max_range_m", "a range beyond near_m = " + std::to_string(sensor.near_m));
  }
  read_distortion(table, sensor);
  if (auto follow = table.optional_table("follow")) {
    if (table.has("position") || table.has("keyframe")) {
      table.fail_value(table.has("position") ? "position" : "keyframe",
                       "no position or keyframes in a sensor that follows a boat");
    }
    SensorFollow f;
    f.boat = follow->string("boat", "the name of a [[boat]]");
    f.x_m = follow->number_or("x_m", 0.0, {-1.0e4, 1.0e4, "metres"});
    f.y_m = follow->number_or("y_m", 0.0, {-1.0e4, 1.0e4, "metres"});
    f.z_m = follow->number_or("z_m", 10.0, {-1.0e3, 1.0e5, "metres"});
    f.line = follow->line();
    follow->finish();
    sensor.follow = f;
    sensor.attitude = read_attitude(table);
  } else if (table.has("keyframe")) {
    if (table.has("position") || table.has("orientation")) {
      table.fail_value(table.has("position") ? "position" : "orientation",
                       "no fixed pose in a sensor with [[sensor.keyframe]] tables");
    }
    sensor.trajectory = read_trajectory(table);
    sensor.position = sensor.trajectory.front().position;
    sensor.attitude = sensor.trajectory.front().attitude;
  } else {
    sensor.position = read_position(table);
    sensor.attitude = read_attitude(table);
  }
  if (auto ladar = table.optional_table("ladar")) {
    sensor.ladar = detail::read_ladar(*ladar, scene_dir, sensor.fov_x_deg);
  }
  table.finish();
  return sensor;
}

// A sensor that follows a boat starts where the boat starts (for the plan and the clipmap's level
// count); its boat must exist.
void place_followers(Scene& scene) {
  for (std::size_t i = 0; i < scene.sensors.size(); ++i) {
    SensorConfig& sensor = scene.sensors[i];
    if (!sensor.follow) continue;
    const auto boat = std::find_if(scene.boats.begin(), scene.boats.end(),
                                   [&](const BoatConfig& b) { return b.name == sensor.follow->boat; });
    if (boat == scene.boats.end()) {
      throw SceneError(scene.source_file, sensor.follow->line,
                       "sensor[" + std::to_string(i) + "].follow.boat",
                       "key 'sensor[" + std::to_string(i) + "].follow.boat' = \"" +
                           sensor.follow->boat + "\": expected the name of a [[boat]] in this scene");
    }
    if (const auto* local = std::get_if<LocalPosition>(&boat->position)) {
      sensor.position = LocalPosition{local->x_m, local->y_m, sensor.follow->z_m};
    } else {
      const auto& geodetic = std::get<GeodeticPosition>(boat->position);
      sensor.position = GeodeticPosition{geodetic.lat_deg, geodetic.lon_deg, sensor.follow->z_m};
    }
  }
}

std::vector<SensorConfig> read_sensors(TomlTableReader& root,
                                       const std::filesystem::path& scene_dir) {
  std::vector<SensorConfig> sensors;
  for (TomlTableReader& table :
       root.array_of_tables("sensor", "one or more [[sensor]] tables")) {
    SensorConfig sensor = read_sensor(table, scene_dir);
    for (const SensorConfig& other : sensors) {
      if (other.name == sensor.name) {
        table.fail_value("name", "a name no other sensor has");
      }
    }
    sensors.push_back(std::move(sensor));
  }
  return sensors;
}

LocalWindow read_window(TomlTableReader& table) {
  LocalWindow window;
  window.x_min_m = table.number("x_min_m", kLocalCoordinate);
  window.y_min_m = table.number("y_min_m", kLocalCoordinate);
  window.x_max_m = table.number("x_max_m", kLocalCoordinate);
  window.y_max_m = table.number("y_max_m", kLocalCoordinate);
  if (window.x_max_m <= window.x_min_m) table.fail_value("x_max_m", "a value above x_min_m");
  if (window.y_max_m <= window.y_min_m) table.fail_value("y_max_m", "a value above y_min_m");
  table.finish();
  return window;
}

// A package: a local directory holding manifest.json, or a URL / GDAL virtual path (checked
// when it is opened).
std::string package_location(TomlTableReader& table, const std::filesystem::path& scene_dir) {
  const std::string expected = "a terrain package written by `littoral prep` (directory or URL)";
  const std::string text = table.string("package", expected);
  if (is_virtual_path(text) || is_url(text)) return text;
  const std::filesystem::path resolved = (scene_dir / text).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(resolved / "manifest.json", error)) {
    table.fail_value("package", expected + "; no manifest.json in " + resolved.string());
  }
  return resolved.string();
}

TerrainConfig read_terrain(TomlTableReader& root, const std::filesystem::path& scene_dir,
                           const RenderConfig& render) {
  TomlTableReader table = root.table("terrain", "a [terrain] table with dem or package");
  TerrainConfig terrain;
  if (table.has("package")) {
    if (table.has("dem")) table.fail_value("dem", "either terrain.dem or terrain.package, not both");
    for (std::string_view key : kDemOnlyKeys) {
      if (table.has(key)) {
        table.fail_value(key, "no such key with terrain.package (it applies to terrain.dem; a "
                              "package's grid, datum and extent were fixed by `littoral prep`)");
      }
    }
    terrain.package = package_location(table, scene_dir);
    table.finish();
    return terrain;
  }
  terrain.dem = existing_file(table, "dem", "a path to an elevation raster that GDAL reads",
                              scene_dir);
  terrain.band = static_cast<int>(table.integer_or("band", 1, 1, 65535));
  terrain.src_srs = table.optional_string("src_srs", "a CRS definition GDAL understands");
  terrain.vertical_datum =
      static_cast<VerticalDatum>(table.choice("vertical_datum", kDatumNames, 0));
  terrain.height_offset_m =
      table.number_or("height_offset_m", 0.0, {-1.0e4, 1.0e4, "metres"});
  terrain.resolution_m =
      table.optional_number("resolution_m", {0.0, 1.0e5, "metres", true, false});
  terrain.resampling = static_cast<Resampling>(table.choice("resampling", kResamplingNames, 1));
  if (auto window = table.optional_table("window")) terrain.window = read_window(*window);
  if (table.has("lcc")) {
    terrain.lcc = existing_file(table, "lcc", "a path to a land-cover class raster GDAL reads",
                                scene_dir);
    if (!table.has("legend")) {
      table.fail_value("lcc", "a land-cover raster together with terrain.legend (a built-in "
                              "legend name such as \"corine\", or a legend CSV file)");
    }
    const std::string legend = table.string("legend", "a built-in legend name or a CSV path");
    const std::filesystem::path as_file = (scene_dir / legend).lexically_normal();
    std::error_code error;
    terrain.legend = std::filesystem::is_regular_file(as_file, error) ? as_file.string() : legend;
  } else if (table.has("legend")) {
    table.fail_value("legend", "terrain.lcc as well (a legend maps a land-cover raster's codes)");
  }
  if (table.has("bathymetry")) {
    terrain.bathymetry = existing_file(
        table, "bathymetry", "a path to a topo-bathymetry raster GDAL reads", scene_dir);
  }
  if (table.has("water_mask")) {
    terrain.water_mask =
        existing_file(table, "water_mask", "a path to a water-mask raster GDAL reads", scene_dir);
  }
  terrain.shelf_slope = table.optional_number("shelf_slope", {0.0, 1.0, "metres a metre", true, false});
  terrain.shelf_depth_m = table.number_or("shelf_depth_m", terrain.shelf_depth_m, {0.0, 1.0e4, "metres", true, false});
  if (terrain.shelf_slope && terrain.bathymetry) {
    table.fail_value("shelf_slope", "no terrain.bathymetry as well (the shelf stands in for a sea floor the "
                                    "DEM lacks)");
  }
  // The clipmap streams a package prepared from the whole DEM (band 1, heights as they are).
  if (render.terrain == TerrainRenderer::kClipmap) {
    const std::string why = " with render.terrain = \"clipmap\" (it streams a package prepared "
                            "from the whole DEM); set render.terrain = \"reference\" for this";
    if (terrain.band != 1) table.fail_value("band", "1" + why);
    if (terrain.height_offset_m != 0.0) table.fail_value("height_offset_m", "0" + why);
    if (terrain.window) table.fail_value("window", "no window" + why);
  }
  table.finish();
  return terrain;
}

bool is_clipmap_size(std::int64_t n) {
  return n >= 63 && n <= 1023 && ((n + 1) & n) == 0;
}

LandCoverConfig read_land_cover(TomlTableReader& table, const std::filesystem::path& scene_dir) {
  LandCoverConfig c;
  c.splat = table.boolean_or("splat", true);
  c.tile_m = table.number_or("tile_m", 64.0, {0.5, 1.0e4, "metres"});
  const std::int64_t px = table.integer_or("region_px", 128, 8, 1024);
  if ((px & (px - 1)) != 0) table.fail_value("region_px", "a power of two in [8, 1024]");
  c.region_px = static_cast<int>(px);
  c.boundary_noise_cells = table.number_or("boundary_noise_cells", 0.75, {0.0, 2.0, "cells"});
  c.anisotropy = static_cast<int>(table.integer_or("anisotropy", 8, 1, 16));
  if (!table.has("region")) {
    table.finish();
    return c;
  }
  for (TomlTableReader& region : table.array_of_tables("region", "tables with class and image")) {
    LandCoverRegion r;
    r.line = region.line();
    r.material = region.string("class", "a material class name");  // checked by the plan
    r.image = existing_file(region, "image", "an image file (PNG, EXR, TIFF...)", scene_dir);
    region.finish();
    c.regions.push_back(std::move(r));
  }
  table.finish();
  return c;
}

RenderConfig read_render(TomlTableReader& root) {
  RenderConfig render;
  auto table = root.optional_table("render");
  if (!table) return render;
  render.terrain =
      static_cast<TerrainRenderer>(table->choice("terrain", kTerrainRendererNames, 0));
  render.clipmap_n = static_cast<int>(table->integer_or("clipmap_n", 255, 63, 1023));
  if (!is_clipmap_size(render.clipmap_n)) {
    table->fail_value("clipmap_n", "2^k - 1: 63, 127, 255, 511 or 1023");
  }
  render.clipmap_level_drop =
      static_cast<LevelDrop>(table->choice("clipmap_level_drop", kLevelDropNames, 1));
  constexpr std::array<std::string_view, 2> kCentres{"auto", "viewer"};
  render.clipmap_centre_auto = table->choice("clipmap_centre", kCentres, 0) == 0;
  render.range_error_m = table->number_or("range_error_m", 0.5, {0.0, 1.0e4, "metres"});
  if (table->has("clipmap_levels")) {
    render.clipmap_levels = static_cast<int>(table->integer_or("clipmap_levels", 1, 1, 20));
  }
  render.clipmap_streaming = table->boolean_or("clipmap_streaming", false);
  render.clipmap_upload_budget_kib =
      static_cast<int>(table->integer_or("clipmap_upload_budget_kib", 2048, 16, 1 << 20));
  render.clipmap_io_threads = static_cast<int>(table->integer_or("clipmap_io_threads", 2, 1, 16));
  table->finish();
  return render;
}

// output.points and output.points_crs; the CRS's EPSG code checked against PROJ's registry.
void read_points(TomlTableReader& table, points::PointsConfig& config) {
  if (auto names = table.optional_string_array("points", "a list drawn from \"las\", \"ply\"")) {
    for (const std::string& name : *names) {
      bool& format = name == "las" ? config.las : name == "ply" ? config.ply : config.las;
      if (name != "las" && name != "ply") table.fail_value("points", "a list drawn from \"las\", \"ply\"");
      if (format) table.fail_value("points", "a list without repeats");
      format = true;
    }
  }
  constexpr const char* kCrs = "\"utm\", \"ecef\", \"enu\", \"local\" or \"EPSG:<code>\"";
  if (auto text = table.optional_string("points_crs", kCrs)) {
    const auto crs = points::parse_crs(*text);
    if (!crs) table.fail_value("points_crs", kCrs);
    if (!points::crs_known(*crs)) table.fail_value("points_crs", std::string(kCrs) + " in PROJ's EPSG registry");
    config.crs = *crs;
  }
  config.geotiff = table.boolean_or("geotiff", false);
}

OutputConfig read_output(TomlTableReader& root, points::PointsConfig& points) {
  OutputConfig output;
  auto table = root.optional_table("output");
  if (!table) return output;
  read_points(*table, points);  // scene.epoch_utc already in `points`
  if (auto names = table->optional_string_array("images", "a list of image names")) {
    output.images.clear();
    for (const std::string& name : *names) {
      const auto found = std::find(kImageNames.begin(), kImageNames.end(), name);
      if (found == kImageNames.end()) {
        table->fail_value("images", "a list drawn from \"range\", \"visual\", \"mwir\", \"lwir\"");
      }
      const auto kind = static_cast<ImageKind>(found - kImageNames.begin());
      if (output.wants(kind)) table->fail_value("images", "a list without repeats");
      output.images.push_back(kind);
    }
    if (output.images.empty()) table->fail_value("images", "at least one image");
  }
  output.exr = table->boolean_or("exr", true);
  output.png = table->boolean_or("png", true);
  output.sidecar = table->boolean_or("sidecar", true);
  output.range_png_min_m = table->optional_number("range_png_min_m", {0.0, 1.0e7, "metres"});
  output.range_png_max_m = table->optional_number("range_png_max_m", {0.0, 1.0e7, "metres"});
  if (output.range_png_min_m && output.range_png_max_m &&
      *output.range_png_max_m <= *output.range_png_min_m) {
    table->fail_value("range_png_max_m", "a value above range_png_min_m");
  }
  output::InfraredDisplay& ir = output.infrared_display;
  ir.gain = static_cast<output::InfraredGain>(table->choice("ir_gain", output::kInfraredGainNames, 0));
  if (auto range = table->optional_number_array("ir_fixed_range_k", {1.0, 6000.0, "kelvin"}, 2)) {
    if (range->size() != 2 || (*range)[1] <= (*range)[0]) {
      table->fail_value("ir_fixed_range_k", "two rising temperatures [black, white] in kelvin");
    }
    if (ir.gain != output::InfraredGain::kFixed) {
      table->fail_value("ir_fixed_range_k", "a range only beside ir_gain = \"fixed\"");
    }
    ir.fixed_min_k = (*range)[0];
    ir.fixed_max_k = (*range)[1];
  } else if (ir.gain == output::InfraredGain::kFixed) {
    table->fail_value("ir_gain", "ir_fixed_range_k = [black, white] (kelvin) beside \"fixed\"");
  }
  if (!output.exr && !output.png) {
    table->fail_value("png", "true when exr is false (a render must write some image)");
  }
  output.exr_compression = static_cast<output::ExrCompression>(
      table->choice("exr_compression", output::kExrCompressionNames, static_cast<std::size_t>(output.exr_compression)));
  output.png_compression =
      static_cast<int>(table->integer_or("png_compression", output.png_compression, 0, 9));
  output.writer_threads = static_cast<int>(table->integer_or("writer_threads", output.writer_threads, 0, 16));
  output.queue_frames = static_cast<int>(table->integer_or("queue_frames", std::max(output.queue_frames, output.writer_threads), 1, 64));
  if (output.queue_frames < output.writer_threads) {
    table->fail_value("queue_frames", "at least writer_threads (" + std::to_string(output.writer_threads) + ")");
  }
  table->finish();
  return output;
}

// Every [[boat.part]] names a part its hull has and a material class as its base (the hulls'
// parts: the parametric hulls' "hull" and "deck", an OBJ's usemtl materials, read now), and the
// hot spots and parts fit the material table's extra codes: vessel::fleet_appearance's checks,
// made here so that no name is checked at render time.
void check_boat_materials(const Scene& scene) {
  if (scene.boats.empty()) return;
  std::vector<vessel::HullMesh> hulls;
  for (const BoatConfig& boat : scene.boats) hulls.push_back(vessel::boat_hull(boat));
  std::vector<const vessel::HullMesh*> pointers;
  for (const vessel::HullMesh& hull : hulls) pointers.push_back(&hull);
  vessel::fleet_appearance(scene.boats, pointers, lcc::MaterialTable::builtin(), scene.source_file);
}

// [wakes]: each key as wake::WakeConfig, in the ranges a harbour to an open-sea run needs.
WakesSceneConfig read_wakes(TomlTableReader& table) {
  WakesSceneConfig w;
  wake::WakeConfig& c = w.particles;
  w.enabled = table.boolean_or("enabled", true);
  c.max_particles = static_cast<std::size_t>(table.integer_or("max_particles", static_cast<std::int64_t>(c.max_particles), 1, 50'000'000));
  c.launch_interval_s = table.number_or("launch_interval_s", c.launch_interval_s, {1.0 / 30.0, 5.0, "seconds"});
  c.directions = static_cast<int>(table.integer_or("directions", c.directions, 1, 256));
  c.min_wavelength_m = table.number_or("min_wavelength_m", c.min_wavelength_m, {0.01, 1000.0, "metres", true, false});
  c.max_wavelength_m = table.number_or("max_wavelength_m", c.max_wavelength_m, {0.1, 1.0e5, "metres", true, false});
  if (!(c.max_wavelength_m > c.min_wavelength_m)) {
    table.fail_value("max_wavelength_m", "more than min_wavelength_m = " + std::to_string(c.min_wavelength_m));
  }
  c.eddy_viscosity_m2_s = table.number_or("eddy_viscosity_m2_s", c.eddy_viscosity_m2_s, {0.0, 100.0, "m^2/s"});
  c.min_volume_m3 = table.number_or("min_volume_m3", c.min_volume_m3, {0.0, 1.0e3, "cubic metres"});
  c.max_age_s = table.number_or("max_age_s", c.max_age_s, {0.0, 1.0e6, "seconds", true, false});
  c.radius_wavelengths = table.number_or("radius_wavelengths", c.radius_wavelengths, {0.1, 10.0, "wavelengths"});
  wake::FoamConfig& f = w.foam;
  f.enabled = table.boolean_or("foam", true);
  f.decay_s = table.number_or("foam_decay_s", f.decay_s, {0.0, 1.0e5, "seconds", true, false});
  f.diffusivity_m2_s = table.number_or("foam_diffusivity_m2_s", f.diffusivity_m2_s, {0.0, 100.0, "m^2/s"});
  f.wind_drift = table.number_or("foam_wind_drift", f.wind_drift, {0.0, 0.2, "of the wind speed"});
  f.breaking_depth_m = table.number_or("foam_breaking_depth_m", f.breaking_depth_m, {0.0, 10.0, "metres", true, false});
  f.trail_speed_mps = table.number_or("foam_trail_speed_mps", f.trail_speed_mps, {0.0, 100.0, "m/s", true, false});
  f.min_coverage = table.number_or("foam_min_coverage", f.min_coverage, {0.0, 0.5, "", true, false});
  f.max_patches = static_cast<std::size_t>(table.integer_or("max_foam_patches", static_cast<std::int64_t>(f.max_patches), 1, 50'000'000));
  vessel::SprayConfig& s = w.spray;
  s.enabled = table.boolean_or("spray", true);
  s.bow_froude = table.number_or("spray_bow_froude", s.bow_froude, {0.0, 10.0, "", true, false});
  s.planing_froude = table.number_or("spray_planing_froude", s.planing_froude, {0.0, 20.0, "", true, false});
  s.impact_mps = table.number_or("spray_impact_mps", s.impact_mps, {0.0, 100.0, "m/s"});
  s.density_per_m2 = table.number_or("spray_density_per_m2", s.density_per_m2, {0.0, 100.0, "puffs per square metre"});
  s.puff.life_s = table.number_or("spray_life_s", s.puff.life_s, {0.0, 60.0, "seconds", true, false});
  s.puff.laser_reflectance = table.number_or("spray_laser_reflectance", s.puff.laser_reflectance, {0.0, 1.0, ""});
  s.max_particles = static_cast<std::size_t>(table.integer_or("max_puffs", static_cast<std::int64_t>(s.max_particles), 1, 10'000'000));
  table.finish();
  return w;
}

Scene read_scene_impl(const std::filesystem::path& scene_file, std::set<std::string>* keys_read) {
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(scene_file, error);
  if (!std::filesystem::is_regular_file(absolute, error)) {
    throw SceneError(scene_file, 0, "", "no such scene file");
  }
  toml::table document;
  try {
    document = toml::parse_file(absolute.string());
  } catch (const toml::parse_error& parse_error) {
    throw SceneError(scene_file, static_cast<int>(parse_error.source().begin.line), "",
                     "not a valid TOML file: " + std::string(parse_error.description()));
  }
  const detail::TomlSource source{scene_file, keys_read};
  TomlTableReader root(document, "", source);

  Scene scene;
  scene.source_file = absolute;
  TomlTableReader header = root.table("scene", "a [scene] table with name and anchor");
  scene.name = header.string("name", "a scene name");
  scene.seed = static_cast<std::uint64_t>(
      header.integer_or("seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
  scene.time_s = header.number_or("time_s", 0.0, {0.0, 1.0e9, "seconds"});
  scene.points.epoch_utc = header.optional_string("epoch_utc", "a UTC instant \"YYYY-MM-DDThh:mm:ssZ\"");
  if (scene.points.epoch_utc && !points::gps_seconds_of_utc(*scene.points.epoch_utc)) {
    header.fail_value("epoch_utc", "a UTC instant \"YYYY-MM-DDThh:mm:ssZ\" from 1980-01-06 on");
  }
  TomlTableReader anchor = header.table("anchor", "a table {lat_deg, lon_deg, height_m}");
  scene.anchor = read_geodetic(anchor);
  anchor.finish();
  header.finish();

  scene.render = read_render(root);
  scene.terrain = read_terrain(root, absolute.parent_path(), scene.render);
  if (auto sun = root.optional_table("sun")) {
    scene.sun.azimuth_deg =
        sun->number_or("azimuth_deg", 135.0, {0.0, 360.0, "degrees", false, true});
    scene.sun.elevation_deg = sun->number_or("elevation_deg", 45.0, {-90.0, 90.0, "degrees"});
    sun->finish();
  }
  if (auto ir = root.optional_table("infrared")) {
    InfraredConfig& c = scene.infrared;
    c.air_temperature_k = ir->number_or("air_temperature_k", 288.15, {150.0, 400.0, "kelvin"});
    c.sky_emissivity_mwir = ir->number_or("sky_emissivity_mwir", 0.55, {0.0, 1.0, ""});
    c.sky_emissivity_lwir = ir->number_or("sky_emissivity_lwir", 0.75, {0.0, 1.0, ""});
    c.extinction_mwir_per_km = ir->number_or("extinction_mwir_per_km", 0.25, {0.0, 100.0, "per km"});
    c.extinction_lwir_per_km = ir->number_or("extinction_lwir_per_km", 0.15, {0.0, 100.0, "per km"});
    for (auto [key, field, expected] :
         {std::tuple{"atmosphere_table_mwir", &c.atmosphere_table_mwir, "a CSV atmosphere table"},
          std::tuple{"atmosphere_table_lwir", &c.atmosphere_table_lwir, "a CSV atmosphere table"},
          std::tuple{"sky_map_mwir", &c.sky_map_mwir, "a latitude-longitude sky image"},
          std::tuple{"sky_map_lwir", &c.sky_map_lwir, "a latitude-longitude sky image"}}) {
      if (ir->has(key)) *field = existing_file(*ir, key, expected, absolute.parent_path());
    }
    ir->finish();
  }
  if (auto sky = root.optional_table("sky")) {
    if (sky->has("visual_map")) {
      scene.sky.visual_map = existing_file(*sky, "visual_map", "a latitude-longitude sky image",
                                           absolute.parent_path());
    }
    sky->finish();
  }
  if (auto land = root.optional_table("land_cover")) {
    scene.land_cover = read_land_cover(*land, absolute.parent_path());
  }
  if (auto ocean = root.optional_table("ocean")) scene.ocean = detail::read_ocean(*ocean);
  scene.sensors = read_sensors(root, absolute.parent_path());
  scene.boats = detail::read_boats(root, absolute.parent_path());
  if (auto wakes = root.optional_table("wakes")) scene.wakes = read_wakes(*wakes);
  scene.emitters = detail::read_free_emitters(root);
  check_boat_materials(scene);
  place_followers(scene);
  if (auto frames = root.optional_table("frames")) {
    scene.frames.rate_hz = frames->number("rate_hz", {0.0, 1.0e4, "frames a second", true, false});
    const double duration = frames->number("duration_s", {0.0, 1.0e7, "seconds", true, false});
    const double count = std::round(duration * scene.frames.rate_hz);
    if (count < 1.0 || count > 1.0e7) {
      frames->fail_value("duration_s", "a duration of 1 to 1e7 frames at rate_hz = " +
                                           std::to_string(scene.frames.rate_hz));
    }
    scene.frames.count = static_cast<int>(count);
    frames->finish();
  }
  scene.output = read_output(root, scene.points);
  root.finish();
  return scene;
}

}  // namespace

Scene read_scene(const std::filesystem::path& scene_file) {
  return read_scene_impl(scene_file, nullptr);
}

Scene read_scene(const std::filesystem::path& scene_file, std::set<std::string>& keys_read) {
  return read_scene_impl(scene_file, &keys_read);
}

const char* to_string(TerrainRenderer renderer) {
  return kTerrainRendererNames[static_cast<std::size_t>(renderer)].data();
}
}  // namespace littoral
