#include "scene/plan.hpp"

#include "clipmap/sea_levels.hpp"
#include "core/check.hpp"
#include "core/error.hpp"
#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"
#include "lcc/material_class.hpp"
#include "output/file_names.hpp"
#include "package/package_reader.hpp"
#include "scene/scene_reader.hpp"
#include "scene/terrain_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace littoral {
namespace {

std::string format_metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g m", value);
  return text;
}

// The suffixes of the files a sensor writes per frame (output/file_names.hpp), in the order the
// render stages them: the sidecar last.
std::vector<std::string> sensor_file_suffixes(const Scene& scene, const SensorConfig& config) {
  using namespace output;
  const OutputConfig& out = scene.output;
  std::vector<std::string> suffixes;
  if (out.exr) suffixes.push_back(kExrSuffix);
  for (const auto& [kind, suffix] : {std::pair{ImageKind::kRange, kRangePngSuffix},
                                     std::pair{ImageKind::kVisual, kVisualPngSuffix},
                                     std::pair{ImageKind::kMwir, kMwirPngSuffix},
                                     std::pair{ImageKind::kLwir, kLwirPngSuffix}}) {
    if (out.png && out.wants(kind)) suffixes.push_back(suffix);
  }
  if (out.png && config.ladar) {
    suffixes.push_back(kLadarRangePngSuffix);
    suffixes.push_back(kLadarIntensityPngSuffix);
  }
  if (scene.points.geotiff && out.wants(ImageKind::kRange)) suffixes.push_back(kHeightTiffSuffix);
  if (config.ladar && scene.points.las) suffixes.push_back(kPointsLasSuffix);
  if (config.ladar && scene.points.ply) suffixes.push_back(kPointsPlySuffix);
  if (out.sidecar) suffixes.push_back(kSidecarSuffix);
  return suffixes;
}

// Land levels whose coarsest one reaches, from every sensor (every keyframe of a trajectory),
// the farthest corner of the package's extent (within the sensor's max range):
// 1 + ceil(log2(distance / level-0 half-width)).
int default_land_levels(const Scene& scene, const package::PackageManifest& manifest, int n) {
  const geo::SceneFrame frame(scene.anchor);
  const std::array<double, 6>& gt = manifest.geotransform;
  const package::LevelSize& full = manifest.levels.front();
  const double x0 = gt[0], x1 = gt[0] + gt[1] * full.width_px;
  const double y1 = gt[3], y0 = gt[3] + gt[5] * full.height_px;
  const double half_width = 0.5 * (n - 1) * gt[1];
  double reach = half_width;
  for (const SensorConfig& sensor : scene.sensors) {
    std::vector<geo::CameraConfig> poses{sensor};  // the fixed pose, or every keyframe's
    for (const Keyframe& key : sensor.trajectory) {
      poses.push_back(sensor);
      poses.back().position = key.position;
      poses.back().attitude = key.attitude;
    }
    for (const geo::CameraConfig& pose : poses) {
      const LocalPosition local = frame.to_local(geo::make_sensor_pose(frame, pose).geodetic);
      const double dx = std::max(std::abs(x0 - local.x_m), std::abs(x1 - local.x_m));
      const double dy = std::max(std::abs(y0 - local.y_m), std::abs(y1 - local.y_m));
      reach = std::max(reach, std::min(std::max(dx, dy), sensor.max_range_m));
    }
  }
  const int levels = 1 + static_cast<int>(std::ceil(std::log2(reach / half_width) - 1e-9));
  return std::clamp(levels, 1, 16);
}

// The sea is seen to the horizon (or the sensor's maximum range) from every sensor.
double sea_reach_m(const Scene& scene) {
  const geo::SceneFrame frame(scene.anchor);
  double reach = 0.0;
  for (const SensorConfig& sensor : scene.sensors) {
    const double height = std::max(geo::make_sensor_pose(frame, sensor).geodetic.height_m, 1.0);
    const double horizon = std::sqrt(2.0 * 6.371e6 * height);
    reach = std::max(reach, std::min(sensor.max_range_m, 1.2 * horizon));
  }
  return reach;
}

void check_anchor(const Scene& scene, const PackageFacts& package) {
  const GeodeticPosition& a = package.manifest.anchor;
  if (std::abs(a.lat_deg - scene.anchor.lat_deg) > 1e-9 ||
      std::abs(a.lon_deg - scene.anchor.lon_deg) > 1e-9) {
    throw DataError(package.location + "/" + package::kManifestFile,
                    "the package was prepared for the anchor (" + std::to_string(a.lat_deg) + ", " +
                        std::to_string(a.lon_deg) + ") but scene.anchor is (" +
                        std::to_string(scene.anchor.lat_deg) + ", " +
                        std::to_string(scene.anchor.lon_deg) +
                        "); a package lies on the grid of one scene frame: prepare it again "
                        "with the scene's anchor");
  }
}

void plan_terrain(const Scene& scene, Plan& plan) {
  const TerrainConfig& terrain = scene.terrain;
  TerrainPlan& t = plan.terrain;
  t.renderer = scene.render.terrain;
  const bool clipmap = t.renderer == TerrainRenderer::kClipmap;
  // The level set needs a package: the clipmap's land always, the reference mesh's sea too.
  const bool needs_package = clipmap || scene.ocean || !scene.boats.empty();
  if (terrain.package) {
    t.package = *terrain.package;
    t.data.push_back({"terrain package", *terrain.package});
    return;
  }
  t.data.push_back({"elevation (band " + std::to_string(terrain.band) + ")", terrain.dem});
  if (terrain.vertical_datum == VerticalDatum::kEgm96) {
    t.geoid = {true, "DEM heights are above the EGM96 geoid"};
    t.data.push_back({"geoid undulation", "egm96_15.gtx from PROJ's data directory"});
  }
  if (!needs_package) return;
  if (terrain.bathymetry) t.data.push_back({"bathymetry", *terrain.bathymetry});
  if (terrain.water_mask) t.data.push_back({"water mask", *terrain.water_mask});
  if (terrain.lcc) {
    t.data.push_back({"land cover (legend " + terrain.legend.value_or("?") + ")", *terrain.lcc});
  }
  t.package = prepared_package_dir(scene).string();
  t.prepare_package = true;
  t.data.push_back({"terrain package (cache)", *t.package});
}

void plan_levels(const Scene& scene, const std::optional<PackageFacts>& package, Plan& plan) {
  const RenderConfig& render = scene.render;
  const bool clipmap = plan.terrain.renderer == TerrainRenderer::kClipmap;
  LevelSetPlan& l = plan.levels;
  l.n = render.clipmap_n;
  l.drop = render.clipmap_level_drop;
  l.centre_auto = render.clipmap_centre_auto;
  l.range_error_m = render.range_error_m;
  l.upload_budget_kib = render.clipmap_upload_budget_kib;
  l.io_threads = render.clipmap_io_threads;
  if (!clipmap && !plan.ocean.decision.in) {
    l.decision = {false, "the reference mesh draws the land and there is no sea"};
    return;
  }
  l.streaming = render.clipmap_streaming
                    ? Decision{true, "levels from " + std::to_string(l.io_threads) +
                                         " I/O threads within " + std::to_string(l.upload_budget_kib) +
                                         " KiB a frame"}
                    : Decision{false, "every level complete before each frame"};
  std::optional<int> land;
  if (render.clipmap_levels) {
    land = *render.clipmap_levels;
  } else if (package) {
    land = default_land_levels(scene, package->manifest, l.n);
  }
  l.land_levels = clipmap ? land : std::optional<int>(0);
  if (plan.ocean.decision.in && package) {
    const double spacing = package->manifest.geotransform[1];
    l.water_finer = clipmap::water_levels_finer(spacing, scene.ocean->finest_cell_m);
    l.levels = clipmap::water_level_count(spacing, l.n, land.value_or(1), l.water_finer,
                                          plan.ocean.reach_m);
  } else if (!plan.ocean.decision.in) {
    l.levels = land;
  }
  std::string layers;
  if (!l.levels) {
    layers = "levels to cover the terrain from each sensor (counted when the package is prepared)";
  } else if (!plan.ocean.decision.in) {
    layers = std::to_string(*l.levels) + " levels of land";
  } else {
    layers = std::to_string(*l.levels) + " levels: the sea on every level that holds it" +
             (l.water_finer > 0 ? " (the " + std::to_string(l.water_finer) + " finest its alone)" : "") +
             (clipmap ? ", the land on " + std::to_string(*land) + " from the package's cells"
                      : ", the land the reference mesh's");
  }
  l.decision = {true, "n = " + std::to_string(l.n) + ", " + layers + ", level drop rule " +
                          clipmap::to_string(l.drop) +
                          (l.range_error_m > 0.0 ? " within a range-error budget of " + format_metres(l.range_error_m) : "") +
                          ", " + (l.centre_auto ? "centred on each sensor or its footprint, "
                                         : "centred on each sensor, ") +
                          (l.streaming.in ? "streamed by " + std::to_string(l.io_threads) +
                                                " I/O threads within " +
                                                std::to_string(l.upload_budget_kib) + " KiB a frame"
                                          : "complete before each frame")};
}

// Each [[land_cover.region]] names a material class.
void check_regions(const Scene& scene) {
  for (const LandCoverRegion& region : scene.land_cover.regions) {
    if (lcc::material_from_name(region.material)) continue;
    std::string names;
    for (const lcc::MaterialInfo& info : lcc::materials()) {
      names += (names.empty() ? "" : ", ") + std::string(info.name);
    }
    throw SceneError(scene.source_file, region.line, "land_cover.region.class",
                     "key 'land_cover.region.class' = '" + region.material +
                         "': expected a material class (" + names + ")");
  }
}

void plan_land(const Scene& scene, const std::optional<PackageFacts>& package, Plan& plan) {
  const bool clipmap = plan.terrain.renderer == TerrainRenderer::kClipmap;
  const TerrainConfig& terrain = scene.terrain;
  if (!clipmap) {
    plan.terrain.classes = {false, "the reference mesh has no class layer"};
    plan.splat = {false, "the reference mesh has no class layer"};
    return;
  }
  const bool classes = package ? package->manifest.has_classes : terrain.lcc.has_value();
  if (classes) {
    plan.terrain.classes = {true, "material class per vertex, visual albedo from the material table"};
  } else if (!package && terrain.package) {
    plan.terrain.classes = {false, "the package's class layer, if it has one (not open yet)"};
  } else {
    plan.terrain.classes = {false, "no land cover"};
  }
  const bool maybe = classes || (!package && terrain.package);
  if (!scene.land_cover.splat) {
    plan.splat = {false, "land_cover.splat = false: hard class edges, class means"};
  } else if (maybe) {
    const bool visual = scene.output.wants(ImageKind::kVisual);
    const int anisotropy = scene.land_cover.anisotropy;
    const std::string filtering =
        anisotropy > 1 ? ", filtered with up to " + std::to_string(anisotropy) + "x anisotropy"
                       : ", filtered trilinearly";
    plan.splat = {true,
                  std::string("tileable regions per class, splatted across boundaries: ") +
                      (visual ? "visual albedo and variation" : "variation only (no visual set)") +
                      filtering + (classes ? "" : "; if the package has land cover")};
  } else {
    plan.splat = {false, "no land cover to splat"};
  }
}

// Wakes when the scene turns them on and some boat is under way (moving, thrusting or steered
// along waypoints).
void plan_wakes(const Scene& scene, Plan& plan) {
  const auto under_way = [](const BoatConfig& b) {
    return b.speed_mps != 0.0 || (b.throttle != 0.0 && b.max_thrust_n > 0.0) || !b.waypoints.empty();
  };
  const auto moving = std::count_if(scene.boats.begin(), scene.boats.end(), under_way);
  if (!scene.wakes.enabled) {
    plan.wakes = {false, "[wakes] enabled = false"};
  } else if (moving == 0) {
    plan.wakes = {false, "no boat under way"};
  } else {
    plan.wakes = {true, "wave particles from " + std::to_string(moving) +
                            " boat(s) under way, felt by every boat (budget " +
                            std::to_string(scene.wakes.particles.max_particles) + "); " +
                            (scene.wakes.foam.enabled ? "foam where they break and along the trails; "
                                                      : "no foam ([wakes] foam = false); ") +
                            (plan.ocean.decision.in ? "drawn on the water levels"
                                                    : "no sea is drawn without an ocean")};
  }
}

// Billboard puffs when some boat has a plume, some emitter stands in the scene, or spray is on
// and some boat is under way (spray needs speed; the [wakes] table switches it).
void plan_puffs(const Scene& scene, Plan& plan) {
  std::size_t plumes = 0;
  for (const BoatConfig& boat : scene.boats) plumes += boat.plumes.size();
  const bool spray = scene.wakes.enabled && scene.wakes.spray.enabled && plan.wakes.in;
  if (plumes == 0 && scene.emitters.empty() && !spray) {
    plan.puffs = {false, scene.boats.empty() ? "no boats, plumes or [[emitter]] tables"
                         : !scene.wakes.enabled || !scene.wakes.spray.enabled
                             ? "no plumes or emitters, and spray is off ([wakes])"
                             : "no plumes or emitters, and no boat under way to throw spray"};
    return;
  }
  std::string what = spray ? "bow spray and rooster tails" : "";
  if (plumes > 0) what += (what.empty() ? "" : ", ") + std::to_string(plumes) + " boat plume(s)";
  if (!scene.emitters.empty()) what += (what.empty() ? "" : ", ") + std::to_string(scene.emitters.size()) + " emitter(s)";
  plan.puffs = {true, what + ": billboard puffs, translucent in the visual and the infrared, a partial "
                             "return to the ladar (budget " + std::to_string(scene.wakes.spray.max_particles) + ")"};
}

void plan_sea_and_boats(const Scene& scene, const std::optional<PackageFacts>& package, Plan& plan) {
  if (!scene.ocean) {
    plan.ocean.decision = {false, "no [ocean] table"};
  } else if (package && package->sea_cells == 0) {
    plan.ocean.sea_cells = 0;
    plan.ocean.decision = {false, "the terrain package holds no sea"};
  } else {
    const OceanSceneConfig& ocean = *scene.ocean;
    if (package) plan.ocean.sea_cells = package->sea_cells;
    plan.ocean.reach_m = sea_reach_m(scene);
    plan.ocean.finest_cell_m = ocean.finest_cell_m;
    plan.ocean.decision = {
        true, std::to_string(ocean.cascades) + " cascades of " + std::to_string(ocean.fft_size) +
                  "^2 at " + std::to_string(static_cast<int>(std::lround(ocean.wind_speed_mps))) +
                  " m/s, " + std::to_string(ocean.depth_bands_m.size()) + " shallow-water bands" +
                  (package ? ": " + std::to_string(package->sea_cells) + " sea cells in the package"
                           : "; only if the terrain package holds sea")};
  }
  if (scene.boats.empty()) {
    plan.boats.decision = {false, "no [[boat]] tables"};
    plan.wakes = {false, "no boats"};
    plan_puffs(scene, plan);
    return;
  }
  std::size_t spots = 0;
  for (const BoatConfig& boat : scene.boats) {
    plan.boats.boats.push_back({boat.name, boat.hot_spots.size()});
    spots += boat.hot_spots.size();
  }
  plan_wakes(scene, plan);
  plan_puffs(scene, plan);
  plan.boats.decision = {true, std::to_string(scene.boats.size()) +
                                   " boat(s): 6-DOF per-facet hydrodynamics on a fixed 1/30 s step, on " +
                                   (plan.ocean.decision.in ? "the FFT ocean at the depth under each boat"
                                                           : "calm water") +
                                   "; " + std::to_string(spots) + " hot spot(s)"};
}

void plan_sensors(const Scene& scene, Plan& plan) {
  const OutputConfig& output = scene.output;
  plan.visual = output.wants(ImageKind::kVisual)
                    ? Decision{true, "sun-lit albedo by height and slope, the sky behind"}
                    : Decision{false, "output.images has no \"visual\""};
  for (const auto& [kind, decision, band] :
       {std::tuple{ImageKind::kMwir, &plan.mwir, "3-5 um"}, std::tuple{ImageKind::kLwir, &plan.lwir, "8-12 um"}}) {
    *decision = output.wants(kind)
                    ? Decision{true, std::string("in-band radiance ") + band +
                                         ": per-class Planck radiance once, emission, sky and "
                                         "sun reflection, Beer-Lambert path"}
                    : Decision{false, std::string("output.images has no \"") + to_string(kind) + "\""};
  }
  std::string ladars;
  for (const SensorConfig& sensor : scene.sensors) {
    if (sensor.ladar) ladars += (ladars.empty() ? "" : ", ") + sensor.name;
  }
  plan.ladar = ladars.empty() ? Decision{false, "no sensor has a [sensor.ladar] table"}
                              : Decision{true, "flash ladar (" + ladars +
                                                   "): G-buffer of normal and class, signal model, "
                                                   "noise and detection"};
  plan.exr = {output.exr, output.exr
                              ? std::string("float32 channels per image, ") +
                                    output::to_string(output.exr_compression) + " compression"
                              : "output.exr = false"};
  plan.png = {output.png, output.png
                              ? "previews at zlib level " + std::to_string(output.png_compression)
                              : "output.png = false"};
  plan.sidecar = {output.sidecar, output.sidecar ? "JSON per frame" : "output.sidecar = false"};
  const points::PointsConfig& points = scene.points;
  const std::string formats = std::string(points.las ? "LAS 1.4" : "") + (points.las && points.ply ? " and " : "") +
                              (points.ply ? "PLY" : "");
  plan.points = !points.any() ? Decision{false, "output.points is empty"}
                : !plan.ladar.in ? Decision{false, "output.points asks for " + formats + " but no sensor is a ladar"}
                                 : Decision{true, formats + " per ladar frame, one point per detected return, in " +
                                                      points::to_string(points.crs)};
  plan.geotiff = !points.geotiff ? Decision{false, "output.geotiff = false"}
                 : !output.wants(ImageKind::kRange)
                     ? Decision{false, "output.geotiff asks for heights but output.images has no \"range\""}
                     : Decision{true, "each frame's range binned into a UTM height raster (COG), for views near nadir"};
  for (const SensorConfig& sensor : scene.sensors) {
    SensorPlan s;
    s.name = sensor.name;
    s.width_px = sensor.width_px;
    s.height_px = sensor.height_px;
    if (plan.visual.in) s.passes.push_back(PassKind::kSky);
    s.passes.push_back(PassKind::kLand);
    if (plan.ocean.decision.in) s.passes.push_back(PassKind::kWater);
    if (plan.boats.decision.in) s.passes.push_back(PassKind::kBoats);
    if (plan.puffs.in) s.passes.push_back(PassKind::kPuffs);
    s.images = output.images;
    s.ladar = sensor.ladar.has_value();
    s.ladar_subsamples = sensor.ladar && sensor.ladar->subsamples > 1 ? sensor.ladar->subsamples : 0;
    s.gbuffer = (sensor.ladar && sensor.ladar->subsamples == 1) || plan.mwir.in || plan.lwir.in;
    s.file_suffixes = sensor_file_suffixes(scene, sensor);
    for (const std::string& suffix : s.file_suffixes) s.files.push_back(output::frame_file_name(sensor.name, 0, suffix));
    plan.sensors.push_back(std::move(s));
  }
}

}  // namespace

const char* to_string(PassKind pass) {
  switch (pass) {
    case PassKind::kSky: return "sky";
    case PassKind::kLand: return "land";
    case PassKind::kWater: return "water";
    case PassKind::kBoats: return "boats";
    case PassKind::kPuffs: return "puffs";
  }
  return "?";
}

PackageFacts probe_package(const std::string& location) {
  const package::TerrainPackage package = package::TerrainPackage::open(location);
  return {package.location(), package.manifest(), clipmap::count_sea_cells(package)};
}

Plan make_plan(const Scene& scene, const std::optional<PackageFacts>& package) {
  if (package) check_anchor(scene, *package);
  check_regions(scene);
  Plan plan;
  plan_terrain(scene, plan);
  plan_sea_and_boats(scene, package, plan);
  plan_levels(scene, package, plan);
  plan_land(scene, package, plan);
  plan_sensors(scene, plan);
  return plan;
}

Plan plan_of(const Scene& scene) {
  const Plan first = make_plan(scene);
  if (!first.terrain.package) return first;
  if (first.terrain.prepare_package &&
      !std::filesystem::is_regular_file(std::filesystem::path(*first.terrain.package) / package::kManifestFile)) {
    return first;
  }
  return make_plan(scene, probe_package(*first.terrain.package));
}

std::vector<Plan::Entry> Plan::entries() const {
  const bool clipmap = terrain.renderer == TerrainRenderer::kClipmap;
  const bool from_package = terrain.package && !terrain.prepare_package;
  std::vector<Entry> e;
  e.push_back({"geo.scene-frame", {true, "transverse Mercator at the anchor"}});
  if (from_package) {
    e.push_back({"terrain.package", {true, clipmap ? "streamed level by level"
                                                   : "its elevation layer, meshed; its sea levels streamed"}});
  } else {
    e.push_back({"terrain.dem", {true, "GDAL warp into the scene frame"}});
  }
  e.push_back({"terrain.geoid", terrain.geoid});
  e.push_back({"terrain.package-cache",
               {terrain.prepare_package, terrain.prepare_package
                                             ? "littoral prep of the DEM on first render, then reused"
                                             : "no package to prepare"}});
  e.push_back({"lcc.classes", terrain.classes});
  e.push_back({"render.clipmap", {clipmap, clipmap ? "the land on the level set" : "render.terrain = \"reference\""}});
  e.push_back({"render.reference-mesh",
               {!clipmap, clipmap ? "render.terrain = \"clipmap\"" : "full-resolution triangle mesh"}});
  e.push_back({"render.levels", levels.decision});
  e.push_back({"render.streaming", levels.streaming});
  e.push_back({"lcc.regions", splat});
  e.push_back({"gl.headless-egl", {true, "renders off-screen"}});
  e.push_back({"pass.sky", {visual.in, visual.in ? "the sky behind the terrain in the visual image"
                                                 : "no visual image"}});
  e.push_back({"pass.range", {true, "ideal range, camera-relative"}});
  e.push_back({"pass.visual", visual});
  e.push_back({"pass.mwir", mwir});
  e.push_back({"pass.lwir", lwir});
  e.push_back({"ocean.fft", ocean.decision});
  e.push_back({"pass.water",
               {ocean.decision.in,
                ocean.decision.in
                    ? "the sea on the level set's water layer (finest cell at most " +
                          format_metres(ocean.finest_cell_m) + "): range, visual, G-buffer sea-water class"
                    : "no sea"}});
  e.push_back({"vessel.dynamics", boats.decision});
  e.push_back({"vessel.wakes", wakes});
  e.push_back({"pass.boats",
               {boats.decision.in, boats.decision.in
                                       ? "hull facets in every image, each part's material in the "
                                         "G-buffer, poses in the sidecar"
                                       : "no boats"}});
  e.push_back({"pass.puffs", puffs});
  e.push_back({"pass.ladar", ladar});
  e.push_back({"output.exr", exr});
  e.push_back({"output.png", png});
  e.push_back({"output.sidecar", sidecar});
  e.push_back({"output.points", points});
  e.push_back({"output.geotiff", geotiff});
  return e;
}

bool Plan::has_subsystem(const std::string& name) const {
  for (const Entry& entry : entries()) {
    if (entry.name == name) return entry.decision.in;
  }
  return false;
}

std::string Plan::subsystem(const std::string& name) const {
  for (const Entry& entry : entries()) {
    if (entry.name == name && entry.decision.in) return entry.decision.reason;
  }
  return {};
}

const SensorPlan& Plan::sensor(const std::string& name) const {
  for (const SensorPlan& s : sensors) {
    if (s.name == name) return s;
  }
  LITTORAL_CHECK(false, "a sensor of the plan");
  return sensors.front();
}

nlohmann::json plan_json(const Plan& plan) {
  using nlohmann::json;
  json decisions = json::object();
  for (const Plan::Entry& entry : plan.entries()) {
    decisions[entry.name] = {{"in", entry.decision.in}, {"reason", entry.decision.reason}};
  }
  json data = json::array();
  for (const PlannedData& d : plan.terrain.data) data.push_back({{"role", d.role}, {"path", d.path}});
  const auto optional_int = [](const std::optional<int>& v) { return v ? json(*v) : json(nullptr); };
  json levels = {{"in", plan.levels.decision.in},
                 {"n", plan.levels.n},
                 {"levels", optional_int(plan.levels.levels)},
                 {"land_levels", optional_int(plan.levels.land_levels)},
                 {"water_finer", plan.levels.water_finer},
                 {"level_drop", clipmap::to_string(plan.levels.drop)},
                 {"centre", plan.levels.centre_auto ? "auto" : "viewer"},
                 {"range_error_m", plan.levels.range_error_m},
                 {"streaming", plan.levels.streaming.in}};
  json sensors = json::array();
  for (const SensorPlan& s : plan.sensors) {
    json passes = json::array(), images = json::array();
    for (const PassKind pass : s.passes) passes.push_back(to_string(pass));
    for (const ImageKind image : s.images) images.push_back(to_string(image));
    sensors.push_back({{"name", s.name},
                       {"width_px", s.width_px},
                       {"height_px", s.height_px},
                       {"passes", passes},
                       {"images", images},
                       {"ladar", s.ladar},
                       {"ladar_subsamples", s.ladar_subsamples},
                       {"gbuffer", s.gbuffer},
                       {"files", s.files}});
  }
  json boats = json::array();
  for (const PlannedBoat& b : plan.boats.boats) boats.push_back({{"name", b.name}, {"hot_spots", b.hot_spots}});
  return {{"terrain",
           {{"renderer", to_string(plan.terrain.renderer)},
            {"package", plan.terrain.package ? json(*plan.terrain.package) : json(nullptr)},
            {"prepare_package", plan.terrain.prepare_package},
            {"data", data}}},
          {"levels", levels},
          {"ocean",
           {{"in", plan.ocean.decision.in},
            {"sea_cells", plan.ocean.sea_cells ? json(*plan.ocean.sea_cells) : json(nullptr)},
            {"reach_m", plan.ocean.reach_m}}},
          {"boats", boats},
          {"decisions", decisions},
          {"sensors", sensors}};
}

}  // namespace littoral
