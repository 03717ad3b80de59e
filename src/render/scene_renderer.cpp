#include "render/scene_renderer.hpp"

#include "core/check.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "geo/sensor_pose.hpp"
#include "gl/gl_info.hpp"
#include "ladar/ladar_frame.hpp"
#include "ladar/ladar_record.hpp"
#include "render/clipmap_renderer.hpp"
#include "render/land_cover_splat.hpp"
#include "render/sky_map_texture.hpp"
#include "ocean/scene_ocean.hpp"
#include "render/terrain_pass.hpp"

#include <algorithm>
#include <numbers>
#include <chrono>
#include <cmath>
#include <string>
#include <tuple>

namespace littoral::render {

TerrainConfig package_as_dem(const package::TerrainPackage& package) {
  TerrainConfig dem;
  dem.dem = package.location() + "/" + package::layer_file(package::Layer::kElevation);
  dem.vertical_datum = package.manifest().vertical_datum == "egm96" ? VerticalDatum::kEgm96
                                                                    : VerticalDatum::kEllipsoid;
  dem.resolution_m = package.manifest().geotransform[1];
  dem.resampling = Resampling::kNearest;  // the grids coincide: no resampling at all
  return dem;
}

namespace {

// The scene's [land_cover] table as the splat's options; a region's class name is checked here.
SplatOptions splat_options(const Scene& scene) {
  SplatOptions options;
  options.regions = {scene.land_cover.region_px, scene.land_cover.tile_m, scene.seed + 1};
  options.boundary_noise_cells = scene.land_cover.boundary_noise_cells;
  for (const LandCoverRegion& region : scene.land_cover.regions) {
    const auto material = lcc::material_from_name(region.material);
    if (!material) {
      std::string names;
      for (const lcc::MaterialInfo& info : lcc::materials()) {
        names += (names.empty() ? "" : ", ") + std::string(info.name);
      }
      throw SceneError(scene.source_file, region.line, "land_cover.region.class",
                       "key 'land_cover.region.class' = '" + region.material +
                           "': expected a material class (" + names + ")");
    }
    options.images[*material] = region.image;
  }
  return options;
}

void check_anchor(const Scene& scene, const package::TerrainPackage& package) {
  const GeodeticPosition& a = package.manifest().anchor;
  if (std::abs(a.lat_deg - scene.anchor.lat_deg) > 1e-9 ||
      std::abs(a.lon_deg - scene.anchor.lon_deg) > 1e-9) {
    throw DataError(package.location() + "/" + package::kManifestFile,
                    "the package was prepared for the anchor (" + std::to_string(a.lat_deg) + ", " +
                        std::to_string(a.lon_deg) + ") but scene.anchor is (" +
                        std::to_string(scene.anchor.lat_deg) + ", " +
                        std::to_string(scene.anchor.lon_deg) +
                        "); a package lies on the grid of one scene frame: prepare it again "
                        "with the scene's anchor");
  }
}

}  // namespace

int default_clipmap_levels(const Scene& scene, const geo::SceneFrame& frame,
                           const package::PackageManifest& manifest, int n) {
  const std::array<double, 6>& gt = manifest.geotransform;
  const package::LevelSize& full = manifest.levels.front();
  const double x0 = gt[0], x1 = gt[0] + gt[1] * full.width_px;
  const double y1 = gt[3], y0 = gt[3] + gt[5] * full.height_px;
  const double half_width = 0.5 * (n - 1) * gt[1];
  double reach = half_width;
  for (const SensorConfig& sensor : scene.sensors) {
    std::vector<SensorConfig> poses{sensor};  // the fixed pose, or every keyframe's
    for (const Keyframe& key : sensor.trajectory) {
      poses.push_back(sensor);
      poses.back().position = key.position;
      poses.back().attitude = key.attitude;
    }
    for (const SensorConfig& pose : poses) {
      const LocalPosition local = frame.to_local(geo::make_sensor_pose(frame, pose).geodetic);
      const double sx = local.x_m, sy = local.y_m;
      const double dx = std::max(std::abs(x0 - sx), std::abs(x1 - sx));
      const double dy = std::max(std::abs(y0 - sy), std::abs(y1 - sy));
      reach = std::max(reach, std::min(std::max(dx, dy), sensor.max_range_m));
    }
  }
  const int levels = 1 + static_cast<int>(std::ceil(std::log2(reach / half_width) - 1e-9));
  return std::clamp(levels, 1, 16);
}

TerrainScene load_terrain(const Scene& scene, const geo::SceneFrame& frame) {
  TerrainScene terrain;
  terrain.renderer = scene.render.terrain;
  std::optional<package::TerrainPackage> package;
  if (scene.terrain.package) {
    package = package::TerrainPackage::open(*scene.terrain.package);
    check_anchor(scene, *package);
  }
  if (terrain.renderer == TerrainRenderer::kClipmap) {
    LITTORAL_CHECK(package.has_value(), "a terrain package for the clipmap");
    terrain.clipmap_n = scene.render.clipmap_n;
    terrain.clipmap_levels = scene.render.clipmap_levels.value_or(
        default_clipmap_levels(scene, frame, package->manifest(), terrain.clipmap_n));
    log::info("clipmap: n = {}, {} levels over {}; level textures {:.1f} MiB", terrain.clipmap_n,
              terrain.clipmap_levels, package->location(),
              static_cast<double>(terrain.clipmap_n) * terrain.clipmap_n * terrain.clipmap_levels *
                  (16.0 + (package->manifest().has_classes ? 1.0 : 0.0)) / (1024.0 * 1024.0));
    terrain.package = std::move(package);
    return terrain;
  }
  const TerrainConfig dem = package ? package_as_dem(*package) : scene.terrain;
  terrain.dem = terrain::probe_dem(dem, frame);
  const terrain::DemGrid grid = terrain::read_dem(dem, frame);
  terrain.mesh = terrain::build_terrain_mesh(grid, frame);
  log::info("reference mesh: {} vertices, {} triangles", terrain.mesh.vertex_count(),
            terrain.mesh.triangle_count());
  return terrain;
}

SceneRenderer::SceneRenderer(const Scene& scene, const geo::SceneFrame& frame,
                             const TerrainScene& terrain)
    : scene_(&scene), frame_(&frame) {
  const bool visual = scene.output.wants(ImageKind::kVisual);
  if (terrain.renderer == TerrainRenderer::kClipmap) {
    clipmap_ = std::make_unique<ClipmapRenderer>(*terrain.package, frame, terrain.clipmap_n,
                                                 terrain.clipmap_levels, visual);
    clipmap_->set_level_drop(scene.render.clipmap_level_drop);
    if (scene.render.clipmap_streaming) {
      clipmap::StreamOptions streaming;
      streaming.budget_bytes = static_cast<std::size_t>(scene.render.clipmap_upload_budget_kib) * 1024;
      streaming.io_threads = scene.render.clipmap_io_threads;
      clipmap_->enable_streaming(streaming);
    }
    if (scene.land_cover.splat) clipmap_->enable_splatting(splat_options(scene));
    record_template_.renderer = "clipmap n=" + std::to_string(terrain.clipmap_n) +
                                " levels=" + std::to_string(terrain.clipmap_levels);
    build_ocean(terrain);
    build_boats();
  } else {
    if (scene.ocean || !scene.boats.empty()) {
      log::warn("the reference renderer draws terrain only: the scene's [ocean] and [[boat]] "
                "tables need render.terrain = \"clipmap\"");
    }
    reference_ = std::make_unique<ReferenceRenderer>(terrain.mesh, visual);
    record_template_.renderer = "reference mesh";
    record_template_.triangles = reference_->triangle_count();
  }
  lighting_.sun_direction_enu = sun_direction_enu(scene.sun.azimuth_deg, scene.sun.elevation_deg);
  if (scene.sky.visual_map && visual) {
    sky_map_ = upload_sky_map(radiometry::SkyMap::from_lat_long(*scene.sky.visual_map, 128, 3));
    lighting_.sky_map = sky_map_.name();
  }
  set_infrared(scene.output.wants(ImageKind::kMwir), scene.output.wants(ImageKind::kLwir));
  const gl::GlInfo info = gl::query_gl_info();
  record_template_.gl_vendor = info.vendor;
  record_template_.gl_renderer = info.renderer;
  record_template_.gl_version = info.version;
}

SceneRenderer::~SceneRenderer() = default;

const WaterPass* SceneRenderer::water() const { return clipmap_ ? clipmap_->water() : nullptr; }

// The ocean where the scene asks for one and the package holds sea (the plan's rule: a scene
// with no sea in its extent builds no ocean at all).
void SceneRenderer::build_ocean(const TerrainScene& terrain) {
  if (!scene_->ocean) return;
  const std::uint64_t sea = count_sea_cells(*terrain.package);
  if (sea == 0) {
    log::info("ocean: the terrain package {} holds no sea; no ocean is built", terrain.package->location());
    return;
  }
  const OceanSceneConfig& config = *scene_->ocean;
  // The sea is seen to the horizon (or the sensor's maximum range) from every sensor.
  double reach = 0.0;
  for (const SensorConfig& sensor : scene_->sensors) {
    const double height = std::max(geo::make_sensor_pose(*frame_, sensor).geodetic.height_m, 1.0);
    const double horizon = std::sqrt(2.0 * 6.371e6 * height);
    reach = std::max(reach, std::min(sensor.max_range_m, 1.2 * horizon));
  }
  ocean_ = ocean::ocean_config(config, scene_->seed, false);
  clipmap_->enable_water(*ocean_, {config.finest_cell_m, config.sea_beyond_data, reach});
  const WaterPass* pass = clipmap_->water();
  LITTORAL_CHECK(pass != nullptr, "the water pass was just enabled");
  const WaterPass& water = *pass;
  const ocean::OceanSurface& surface = water.ocean();
  nlohmann::json cascades = nlohmann::json::array();
  for (const ocean::CascadeSpec& spec : surface.specs()) {
    cascades.push_back({{"n", spec.n}, {"patch_m", spec.patch_m}, {"k_lo", spec.k_lo}, {"k_hi", spec.k_hi}});
  }
  record_template_.ocean = {
      {"spectrum", ocean::to_string(surface.config().sea.model)},
      {"wind_speed_mps", config.wind_speed_mps},
      {"wind_from_deg", config.wind_from_deg},
      {"significant_height_m", surface.band_significant_height(0)},
      {"peak_wavelength_m", ocean::peak_wavelength(surface.config().sea)},
      {"choppiness", config.choppiness},
      {"depth_bands_m", config.depth_bands_m},
      {"cascades", cascades},
      {"water_levels", water.layout().level_count()},
      {"finest_water_cell_m", water.store().cell_size_m(0)},
      {"sea_cells", sea}};
  record_template_.renderer += " + water pass";
  log::info("ocean: {} at {} m/s, Hs {:.2f} m, {} cascades of {}^2; water pass of {} levels from {:.2f} m cells",
            ocean::to_string(surface.config().sea.model), config.wind_speed_mps,
            surface.band_significant_height(0), surface.specs().size(), surface.config().n,
            water.layout().level_count(), water.store().cell_size_m(0));
}

output::FrameImages SceneRenderer::draw(const SensorView& view, SensorFrame& frame) {
  if (clipmap_) {
    output::FrameImages images = clipmap_->render(view, lighting_);
    const ClipmapTimings& t = clipmap_->last_timings();
    frame.timings = {t.update_ms, t.draw_ms, t.read_back_ms};
    frame.record.triangles = t.triangles;
    frame.record.gpu_bytes = clipmap_->gpu_memory().total();
    frame.clipmap = t;
    return images;
  }
  output::FrameImages images = reference_->render(view, lighting_);
  frame.timings = reference_->last_timings();
  return images;
}

// The boats, on the drawn sea (or calm water at the sea level), drawn after it. A scene without
// boats builds no dynamics at all.
void SceneRenderer::build_boats() {
  if (scene_->boats.empty()) return;
  std::vector<vessel::BoatStart> starts;
  for (const BoatConfig& boat : scene_->boats) {
    vessel::BoatStart start;
    start.config = boat;
    const LocalPosition at = std::holds_alternative<LocalPosition>(boat.position)
                                 ? std::get<LocalPosition>(boat.position)
                                 : frame_->to_local(std::get<GeodeticPosition>(boat.position));
    start.x_m = at.x_m;
    start.y_m = at.y_m;
    start.sea_level_m = clipmap_->sea_level_m(at.x_m, at.y_m);
    starts.push_back(std::move(start));
  }
  // Boats feel the depth of the sea the water pass draws (none drawn: deep water).
  vessel::Fleet::DepthAt depth;
  if (WaterPass* water = clipmap_->water()) {
    depth = [water](double x_m, double y_m) { return water->depth_m(x_m, y_m); };
  }
  fleet_ = std::make_unique<vessel::Fleet>(std::move(starts), ocean_, scene_->time_s, *frame_,
                                           std::move(depth));
  std::vector<const vessel::HullMesh*> hulls;
  for (std::size_t i = 0; i < fleet_->size(); ++i) hulls.push_back(&fleet_->vessel(i).config().hull);
  appearance_ = vessel::fleet_appearance(scene_->boats, hulls, lcc::MaterialTable::builtin(),
                                         scene_->source_file);
  boat_pass_ = std::make_unique<BoatPass>(*fleet_, appearance_, *frame_,
                                          scene_->output.wants(ImageKind::kVisual));
  clipmap_->set_boats(boat_pass_.get());
  log::info("boats: {} on {}", fleet_->size(), ocean_ ? "the FFT ocean" : "calm water");
}

// A sensor on its boat's stabilised mount, where the boat is now: the offset turned by the boat's
// heading (in the scene frame), the sensor's heading added to the boat's.
SensorConfig SceneRenderer::on_boat(const SensorConfig& sensor) const {
  SensorConfig posed = sensor;
  for (std::size_t i = 0; i < fleet_->size(); ++i) {
    if (fleet_->config(i).name != sensor.follow->boat) continue;
    const vessel::VesselState& s = fleet_->vessel(i).state();
    const glm::dvec3 bow = s.orientation * glm::dvec3(1.0, 0.0, 0.0);
    const double yaw = std::atan2(bow.y, bow.x);  // from east, counter-clockwise
    const double c = std::cos(yaw), sn = std::sin(yaw);
    const SensorFollow& f = *sensor.follow;
    const double level = s.position.z;  // the boat's waterline
    posed.position = LocalPosition{s.position.x + c * f.x_m - sn * f.y_m,
                                   s.position.y + sn * f.x_m + c * f.y_m, level + f.z_m};
    posed.attitude.heading_deg =
        std::fmod(sensor.attitude.heading_deg + 90.0 - yaw * 180.0 / std::numbers::pi + 720.0, 360.0);
  }
  return posed;
}

namespace {

// Each hull part's material code in the G-buffer's class channel, by part name.
nlohmann::json part_codes(const vessel::HullMesh& hull, const vessel::BoatAppearance& look) {
  nlohmann::json codes = nlohmann::json::object();
  for (std::size_t p = 0; p < hull.parts.size(); ++p) codes[hull.parts[p].name] = look.part_codes.at(p);
  return codes;
}

}  // namespace

// Ground truth for the frame: each boat's position, attitude, velocity and parts' codes.
nlohmann::json SceneRenderer::boats_record() const {
  nlohmann::json boats = nlohmann::json::array();
  for (std::size_t i = 0; i < fleet_->size(); ++i) {
    const vessel::VesselState& s = fleet_->vessel(i).state();
    const GeodeticPosition p = frame_->to_geodetic({s.position.x, s.position.y, s.position.z});
    const glm::dvec3 bow = s.orientation * glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 port = s.orientation * glm::dvec3(0.0, 1.0, 0.0);
    constexpr double kDeg = 180.0 / std::numbers::pi;
    const double heading = std::fmod(90.0 - std::atan2(bow.y, bow.x) * kDeg + 360.0, 360.0);
    boats.push_back({{"name", fleet_->config(i).name},
                     {"local_m", {s.position.x, s.position.y, s.position.z}},
                     {"lat_deg", p.lat_deg},
                     {"lon_deg", p.lon_deg},
                     {"height_m", p.height_m},
                     {"heading_deg", heading},
                     {"pitch_deg", std::asin(std::clamp(bow.z, -1.0, 1.0)) * kDeg},
                     {"roll_deg", std::asin(std::clamp(port.z, -1.0, 1.0)) * kDeg},
                     {"velocity_mps", {s.velocity.x, s.velocity.y, s.velocity.z}},
                     // The still water's depth the boat felt (null: deep water or no package data).
                     {"water_depth_m", std::isfinite(fleet_->water_depth_m(i)) &&
                                               fleet_->water_depth_m(i) < clipmap::kDeepWater_m
                                           ? nlohmann::json(fleet_->water_depth_m(i))
                                           : nlohmann::json(nullptr)},
                     {"part_material_codes", part_codes(fleet_->vessel(i).config().hull,
                                                        appearance_.boats.at(i))}});
  }
  return boats;
}

const ladar::SignalModel& SceneRenderer::ladar_model(const SensorConfig& sensor) {
  auto found = ladars_.find(sensor.name);
  if (found == ladars_.end()) {
    found = ladars_.emplace(sensor.name, ladar::SignalModel(sensor, appearance_.materials)).first;
  }
  return found->second;
}

// The G-buffer is the frame's own attachments with one sample a detector, else a second draw
// at subsamples times the sensor's resolution (finer clipmap levels kept accordingly).
void SceneRenderer::run_ladar(const SensorView& view, int frame_index, SensorFrame& frame) {
  const SensorConfig& sensor = *frame.sensor;
  const ladar::SignalModel& model = ladar_model(sensor);
  const int n = sensor.ladar->subsamples;
  const auto start = std::chrono::steady_clock::now();
  output::FrameImages fine;
  const output::FrameImages* gbuffer_images = &frame.images;
  double gbuffer_ms = 0.0;
  if (n > 1) {
    SensorView sampled = view;
    sampled.intrinsics.width_px *= n;
    sampled.intrinsics.height_px *= n;
    sampled.read_surface = true;
    SensorFrame scratch;
    fine = draw(sampled, scratch);
    gbuffer_images = &fine;
    gbuffer_ms = scratch.timings.total_ms();
  }
  const ladar::GBuffer gbuffer{gbuffer_images->width, gbuffer_images->height,
                               gbuffer_images->range_m, gbuffer_images->surface,
                               gbuffer_images->blend};
  const auto signal_start = std::chrono::steady_clock::now();
  const ladar::FrameGeometry geometry =
      ladar::frame_geometry(model, frame.pose, lighting_.sun_direction_enu);
  frame.images.ladar = ladar::simulate_ladar_frame(
      model, gbuffer, view.intrinsics, frame.pose, geometry,
      ladar::frame_key(scene_->seed, sensor.name, static_cast<std::uint64_t>(frame_index)));
  frame.images.surface.clear();
  frame.images.blend.clear();
  const double signal_ms = milliseconds_since(signal_start);
  frame.ladar_record = ladar::ladar_record(model, view.intrinsics, geometry, frame.images.ladar);
  frame.ladar_timings = {gbuffer_ms, signal_ms, milliseconds_since(start)};
}

double SceneRenderer::set_infrared(bool mwir, bool lwir) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::pair<ImageKind, lcc::InfraredBand>> bands;
  for (const auto& [kind, band, on] : {std::tuple{ImageKind::kMwir, radiometry::mwir_band(), mwir},
                                       std::tuple{ImageKind::kLwir, radiometry::lwir_band(), lwir}}) {
    if (!on) continue;
    auto conditions = ir_conditions_.find(kind);
    if (conditions == ir_conditions_.end()) {
      conditions = ir_conditions_
                       .emplace(kind, lcc::infrared_conditions(scene_->infrared, band.kind,
                                                               lighting_.sun_direction_enu))
                       .first;
    }
    bands.emplace_back(kind, lcc::InfraredBand(appearance_.materials, band, conditions->second));
  }
  infrared_ = std::move(bands);
  const double ms = milliseconds_since(start);
  log::debug("infrared bands switched in {:.3f} ms", ms);
  return ms;
}

void SceneRenderer::run_infrared(const SensorView& view, SensorFrame& frame) const {
  output::FrameImages& images = frame.images;
  std::vector<glm::dvec3> rays(images.pixel_count());
  for (int y = 0; y < images.height; ++y) {
    for (int x = 0; x < images.width; ++x) {
      rays[static_cast<std::size_t>(y) * images.width + x] =
          geo::pixel_ray(view.intrinsics, view.pose, glm::dvec2(x + 0.5, y + 0.5));
    }
  }
  for (const auto& [kind, band] : infrared_) {
    std::vector<float> image = lcc::infrared_image(band, images.range_m, images.surface, images.blend, rays,
                                                   view.pose.geodetic.height_m);
    (kind == ImageKind::kMwir ? images.mwir : images.lwir) = std::move(image);
  }
}

SensorFrame SceneRenderer::render(const SensorConfig& sensor, int frame_index,
                                  std::optional<double> time_s) {
  SensorFrame frame;
  frame.sensor = &sensor;
  frame.record = record_template_;
  const double t = time_s.value_or(scene_->frames.time_of(scene_->time_s, frame_index));
  if (fleet_) {
    fleet_->advance_to(t);
    frame.record.boats = boats_record();
  }
  frame.pose = geo::make_sensor_pose(*frame_, sensor.follow && fleet_ ? on_boat(sensor) : sensor);
  SensorView view{geo::intrinsics_of(sensor), frame.pose, sensor.near_m, sensor.max_range_m};
  view.time_s = t;
  view.read_surface =
      (sensor.ladar && sensor.ladar->subsamples == 1) || !infrared_.empty() || keep_surface_;
  frame.images = draw(view, frame);
  std::vector<float> surface = keep_surface_ ? frame.images.surface : std::vector<float>{};
  std::vector<float> blend = keep_surface_ ? frame.images.blend : std::vector<float>{};
  if (!infrared_.empty()) run_infrared(view, frame);
  if (sensor.ladar) run_ladar(view, frame_index, frame);
  frame.images.surface = std::move(surface);
  frame.images.blend = std::move(blend);
  if (!scene_->output.wants(ImageKind::kRange)) frame.images.range_m.clear();
  frame.record.render_time_ms = frame.timings.total_ms();
  log::debug("sensor {} frame {}: {} x {} px in {:.1f} ms", sensor.name, frame_index, sensor.width_px, sensor.height_px,
            frame.record.render_time_ms);
  return frame;
}

std::vector<SensorFrame> SceneRenderer::render_all(int frame_index) {
  std::vector<SensorFrame> frames;
  for (const SensorConfig& sensor : scene_->sensors) frames.push_back(render(sensor, frame_index));
  return frames;
}

}  // namespace littoral::render
