#include "core/plan.hpp"

#include "core/scene_reader.hpp"
#include "core/terrain_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace littoral {

bool Plan::has_subsystem(const std::string& name) const {
  return std::any_of(subsystems.begin(), subsystems.end(),
                     [&name](const PlannedSubsystem& s) { return s.name == name; });
}

std::string Plan::subsystem(const std::string& name) const {
  for (const PlannedSubsystem& s : subsystems) {
    if (s.name == name) return s.reason;
  }
  return {};
}

std::string frame_file_name(const std::string& sensor, int frame, const std::string& suffix) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%06d", frame);
  return sensor + "_" + digits + suffix;
}

namespace {

std::vector<std::string> sensor_files(const Scene& scene, const SensorConfig& config) {
  const OutputConfig& output = scene.output;
  const std::string& sensor = config.name;
  std::vector<std::string> files;
  if (output.exr) files.push_back(frame_file_name(sensor, 0, kExrSuffix));
  if (output.png && output.wants(ImageKind::kRange)) {
    files.push_back(frame_file_name(sensor, 0, kRangePngSuffix));
  }
  if (output.png && output.wants(ImageKind::kVisual)) {
    files.push_back(frame_file_name(sensor, 0, kVisualPngSuffix));
  }
  if (output.png && output.wants(ImageKind::kMwir)) {
    files.push_back(frame_file_name(sensor, 0, kMwirPngSuffix));
  }
  if (output.png && output.wants(ImageKind::kLwir)) {
    files.push_back(frame_file_name(sensor, 0, kLwirPngSuffix));
  }
  if (output.png && config.ladar) {
    files.push_back(frame_file_name(sensor, 0, kLadarRangePngSuffix));
    files.push_back(frame_file_name(sensor, 0, kLadarIntensityPngSuffix));
  }
  if (output.sidecar) files.push_back(frame_file_name(sensor, 0, kSidecarSuffix));
  return files;
}

std::string format_metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g m", value);
  return text;
}

}  // namespace

Plan make_plan(const Scene& scene) {
  Plan plan;
  const TerrainConfig& terrain = scene.terrain;
  const OutputConfig& output = scene.output;
  plan.subsystems.push_back({"geo.scene-frame", "transverse Mercator at the anchor"});
  const bool clipmap = scene.render.terrain == TerrainRenderer::kClipmap;
  if (terrain.package) {
    plan.subsystems.push_back({"terrain.package", clipmap ? "streamed level by level"
                                                          : "its elevation layer, meshed"});
    plan.data.push_back({"terrain package", *terrain.package});
  } else {
    plan.subsystems.push_back({"terrain.dem", std::string("GDAL warp into the scene frame, ") +
                                                  to_string(terrain.resampling)});
    plan.data.push_back({"elevation (band " + std::to_string(terrain.band) + ")", terrain.dem});
    if (terrain.vertical_datum == VerticalDatum::kEgm96) {
      plan.subsystems.push_back({"terrain.geoid", "DEM heights are above the EGM96 geoid"});
      plan.data.push_back({"geoid undulation", "egm96_15.gtx from PROJ's data directory"});
    }
    if (clipmap && terrain.bathymetry) plan.data.push_back({"bathymetry", *terrain.bathymetry});
    if (clipmap && terrain.water_mask) plan.data.push_back({"water mask", *terrain.water_mask});
    if (clipmap && terrain.lcc) {
      plan.data.push_back({"land cover (legend " + terrain.legend.value_or("?") + ")", *terrain.lcc});
      plan.subsystems.push_back({"lcc.classes", "material class per vertex, visual albedo from the "
                                                "material table"});
    }
    if (clipmap) {
      plan.subsystems.push_back(
          {"terrain.package-cache", "littoral prep of the DEM on first render, then reused"});
      plan.data.push_back({"terrain package (cache)", prepared_package_dir(scene).string()});
    }
  }
  if (clipmap) {
    std::string levels = scene.render.clipmap_levels
                             ? std::to_string(*scene.render.clipmap_levels) + " levels"
                             : "levels to cover the terrain from each sensor";
    plan.subsystems.push_back({"render.clipmap", "n = " + std::to_string(scene.render.clipmap_n) +
                                                     ", " + levels + ", level drop rule " +
                                                     to_string(scene.render.clipmap_level_drop) +
                                                     (scene.render.clipmap_streaming
                                                          ? ", streamed by " +
                                                                std::to_string(scene.render.clipmap_io_threads) +
                                                                " I/O threads within " +
                                                                std::to_string(scene.render.clipmap_upload_budget_kib) +
                                                                " KiB a frame"
                                                          : ", complete before each frame")});
  } else {
    plan.subsystems.push_back({"render.reference-mesh", "full-resolution triangle mesh"});
  }
  // Splatting: with land cover (a DEM's lcc, or a package that may hold a class layer); the
  // visual attribute set only for a visual image.
  if (clipmap && scene.land_cover.splat && (terrain.lcc || terrain.package)) {
    const bool visual = output.wants(ImageKind::kVisual);
    plan.subsystems.push_back(
        {"lcc.regions", std::string("tileable regions per class, splatted across boundaries: ") +
                            (visual ? "visual albedo and variation" : "variation only (no visual set)") +
                            (terrain.package ? "; if the package has land cover" : "")});
  }
  plan.subsystems.push_back({"gl.headless-egl", "renders off-screen"});
  plan.subsystems.push_back({"pass.range", "ideal range, camera-relative"});
  if (output.wants(ImageKind::kVisual)) {
    plan.subsystems.push_back({"pass.visual", "sun-lit albedo by height and slope"});
  }
  for (const auto& [kind, name, band] :
       {std::tuple{ImageKind::kMwir, "pass.mwir", "3-5 um"}, std::tuple{ImageKind::kLwir, "pass.lwir", "8-12 um"}}) {
    if (output.wants(kind)) {
      plan.subsystems.push_back({name, std::string("in-band radiance ") + band +
                                           ": per-class Planck radiance once, emission, sky and "
                                           "sun reflection, Beer-Lambert path"});
    }
  }
  // The sea: only with an [ocean] table, only on the clipmap, and only where the package holds
  // sea (decided when the package is opened: `littoral plan` says so when it can look).
  if (scene.ocean && clipmap) {
    const OceanSceneConfig& ocean = *scene.ocean;
    plan.subsystems.push_back(
        {"ocean.fft", std::to_string(ocean.cascades) + " cascades of " +
                          std::to_string(ocean.fft_size) + "^2 at " +
                          std::to_string(static_cast<int>(std::lround(ocean.wind_speed_mps))) +
                          " m/s, " + std::to_string(ocean.depth_bands_m.size()) +
                          " shallow-water bands; only if the terrain package holds sea"});
    plan.subsystems.push_back({"pass.water", "the sea on the clipmap's water levels (finest cell "
                                             "at most " + format_metres(ocean.finest_cell_m) +
                                             "): range, visual, G-buffer sea-water class"});
  }
  // Boats: only with [[boat]] tables (drawn by the clipmap's passes).
  if (!scene.boats.empty() && clipmap) {
    plan.subsystems.push_back(
        {"vessel.dynamics", std::to_string(scene.boats.size()) +
                                " boat(s): 6-DOF per-facet hydrodynamics on a fixed 1/30 s step, on " +
                                (scene.ocean ? "the FFT ocean at the depth under each boat"
                                             : "calm water")});
    std::size_t spots = 0;
    for (const BoatConfig& boat : scene.boats) spots += boat.hot_spots.size();
    plan.subsystems.push_back({"pass.boats", "hull facets in every image, each part's material (" +
                                             std::to_string(spots) +
                                             " hot spot(s)) in the G-buffer, poses in the sidecar"});
  }
  std::string ladars;
  for (const SensorConfig& sensor : scene.sensors) {
    if (sensor.ladar) ladars += (ladars.empty() ? "" : ", ") + sensor.name;
  }
  if (!ladars.empty()) {
    plan.subsystems.push_back({"pass.ladar", "flash ladar (" + ladars +
                                                 "): G-buffer of normal and class, signal model, "
                                                 "noise and detection"});
  }
  if (output.exr) plan.subsystems.push_back({"output.exr", "float32 channels per image"});
  if (output.png) plan.subsystems.push_back({"output.png", "previews"});
  if (output.sidecar) plan.subsystems.push_back({"output.sidecar", "JSON per frame"});

  for (const SensorConfig& sensor : scene.sensors) {
    plan.sensors.push_back({sensor.name, sensor.width_px, sensor.height_px, output.images,
                            sensor.ladar.has_value(), sensor_files(scene, sensor)});
  }
  return plan;
}

}  // namespace littoral
