#include "render/frame_renderer.hpp"

#include "core/check.hpp"
#include "core/log.hpp"
#include "gl/gl_info.hpp"
#include "ladar/ladar_frame.hpp"
#include "output/lens_remap.hpp"
#include "lcc/material_class.hpp"
#include "ocean/drawn_relief.hpp"
#include "render/boat_pass.hpp"
#include "render/clipmap_land_pass.hpp"
#include "render/land_cover_splat.hpp"
#include "render/puff_pass.hpp"
#include "render/reference_land_pass.hpp"
#include "render/sky_map_texture.hpp"
#include "render/sky_pass.hpp"
#include "render/water_pass.hpp"

#include <chrono>
#include <tuple>

namespace littoral::render {
namespace {

using Clock = std::chrono::steady_clock;

// The scene's [land_cover] table as the splat's options (the reader has checked each region's
// class name).
SplatOptions splat_options(const Scene& scene) {
  SplatOptions options;
  options.regions = {scene.land_cover.region_px, scene.land_cover.tile_m, scene.seed + 1};
  options.boundary_noise_cells = scene.land_cover.boundary_noise_cells;
  options.anisotropy = scene.land_cover.anisotropy;
  for (const LandCoverRegion& region : scene.land_cover.regions) {
    options.images[*lcc::material_from_name(region.material)] = region.image;
  }
  return options;
}

clipmap::LevelSetOptions level_set_options(const world::World& world) {
  const Plan& plan = world.plan();
  clipmap::LevelSetOptions o;
  o.n = plan.levels.n;
  o.land_levels = plan.terrain.renderer == TerrainRenderer::kClipmap ? plan.levels.land_levels.value() : 0;
  o.water = plan.ocean.decision.in;
  o.water_finer = plan.levels.water_finer;
  o.levels = plan.levels.levels.value();
  o.sea_beyond_data = world.scene().ocean ? world.scene().ocean->sea_beyond_data : true;
  o.drop = plan.levels.drop;
  o.footprint_focus = plan.levels.centre_auto;
  o.range_error_m = plan.levels.range_error_m;
  if (world.ocean()) {
    o.water_reach_m = water_culling_reach_m(*world.ocean());
    o.water_relief_cell_m = ocean::relief_cell_m(world.ocean()->config().sea);
  }
  return o;
}

}  // namespace

FrameRenderer::FrameRenderer(world::World& world)
    : world_(&world), plan_(&world.plan()), with_visual_(world.plan().visual.in) {
  const Scene& scene = world.scene();
  const Plan& plan = *plan_;
  if (plan.levels.decision.in) {
    levels_ = make_level_set();
    geometry_ = std::make_unique<ClipmapGeometry>(plan.levels.n);
  }
  if (with_visual_) {
    sky_ = std::make_unique<SkyPass>(targets_);
    passes_[PassKind::kSky] = sky_.get();
  }
  build_land();
  if (plan.ocean.decision.in) {
    water_ = std::make_unique<WaterPass>(*levels_, *geometry_, world, with_visual_);
    passes_[PassKind::kWater] = water_.get();
    record_.renderer += " + water pass";
  }
  if (plan.boats.decision.in) {
    boats_ = std::make_unique<BoatPass>(*world.fleet(), world.appearance(), world.frame(), with_visual_);
    passes_[PassKind::kBoats] = boats_.get();
  }
  if (plan.puffs.in) {
    LITTORAL_CHECK(world.puffs() != nullptr, "the world's puffs");
    puffs_ = std::make_unique<PuffPass>(*world.puffs(), world.frame());
    passes_[PassKind::kPuffs] = puffs_.get();
  }
  for (const SensorPlan& sensor : plan.sensors) {
    for (const PassKind kind : sensor.passes) {
      LITTORAL_CHECK(passes_.count(kind) == 1, "every planned pass built");
    }
  }
  lighting_.sun_direction_enu = sun_direction_enu(scene.sun.azimuth_deg, scene.sun.elevation_deg);
  if (scene.sky.visual_map && with_visual_) {
    sky_map_ = upload_sky_map(radiometry::SkyMap::from_lat_long(*scene.sky.visual_map, 128, 3));
    lighting_.sky_map = sky_map_.name();
  }
  set_infrared(plan.mwir.in, plan.lwir.in);
  const gl::GlInfo info = gl::query_gl_info();
  record_.gl_vendor = info.vendor;
  record_.gl_renderer = info.renderer;
  record_.gl_version = info.version;
}

std::size_t FrameRenderer::gpu_bytes() const {
  std::size_t bytes = 0;
  for (const auto& [kind, pass] : passes_) bytes += pass->gpu_bytes();
  if (footprint_.land) bytes += footprint_.land->gpu_bytes();
  if (footprint_.water) bytes += footprint_.water->gpu_bytes();
  return bytes;
}

std::optional<clipmap::StreamCounters> FrameRenderer::stream_counters() const {
  if (!levels_ || !levels_->streamer()) return std::nullopt;
  clipmap::StreamCounters c = levels_->streamer()->counters();
  if (footprint_.set) c = clipmap::combined(c, footprint_.set->streamer()->counters());
  return c;
}

std::unique_ptr<clipmap::LevelSet> FrameRenderer::make_level_set() const {
  const Plan& plan = *plan_;
  LITTORAL_CHECK(world_->package() != nullptr, "a package for the level set");
  auto set = std::make_unique<clipmap::LevelSet>(*world_->package(), world_->frame(), level_set_options(*world_));
  if (plan.levels.streaming.in) {
    clipmap::StreamOptions streaming;
    streaming.budget_bytes = static_cast<std::size_t>(plan.levels.upload_budget_kib) * 1024;
    streaming.io_threads = plan.levels.io_threads;
    set->enable_streaming(streaming);
  }
  return set;
}

FrameRenderer::FootprintLevels& FrameRenderer::footprint_levels() {
  FootprintLevels& f = footprint_;
  if (f.set) return f;
  f.set = make_level_set();
  if (clipmap_land_) {
    f.land = std::make_unique<ClipmapLandPass>(*f.set, *geometry_, with_visual_);
    if (plan_->splat.in) f.land->enable_splatting(splat_options(world_->scene()));
  }
  if (water_) f.water = std::make_unique<WaterPass>(*f.set, *geometry_, *world_, with_visual_);
  log::debug("a second level set for the sensors whose levels are on their footprint");
  return f;
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::build_land() {
  const Plan& plan = *plan_;
  if (plan.terrain.renderer == TerrainRenderer::kClipmap) {
    clipmap_land_ = std::make_unique<ClipmapLandPass>(*levels_, *geometry_, with_visual_);
    if (plan.splat.in) clipmap_land_->enable_splatting(splat_options(world_->scene()));
    if (const LandCoverSplat* splat = clipmap_land_->splat())
      record_.land_cover_anisotropy = splat->anisotropy();
    passes_[PassKind::kLand] = clipmap_land_.get();
    record_.renderer = "clipmap n=" + std::to_string(plan.levels.n) +
                       " levels=" + std::to_string(levels_->land_layout().level_count());
    return;
  }
  LITTORAL_CHECK(world_->reference_mesh() != nullptr, "the world's reference mesh");
  reference_land_ = std::make_unique<ReferenceLandPass>(*world_->reference_mesh(), with_visual_);
  passes_[PassKind::kLand] = reference_land_.get();
  record_.renderer = "reference mesh";
}

output::FrameImages FrameRenderer::draw(const SensorView& view, SensorFrame& frame) {
  auto start = Clock::now();
  clipmap::LevelSet* set = levels_.get();
  ClipmapLandPass* land = clipmap_land_.get();
  WaterPass* water = water_.get();
  if (levels_) {
    // The hysteresis on the footprint only while streaming (fly): a synchronous render's levels
    // depend on its frame alone, so that any shard split gives the same bytes.
    bool& on_footprint = on_footprint_[frame.sensor->name];
    const bool remembered = levels_->streamer() != nullptr && on_footprint;
    const LevelsCentre centre = levels_centre(*levels_, world_->frame(), view, remembered);
    on_footprint = centre.on_footprint;
    if (centre.on_footprint) {
      FootprintLevels& f = footprint_levels();
      std::tie(set, land, water) = std::tuple{f.set.get(), f.land.get(), f.water.get()};
    }
    update_levels(*set, centre);
  }
  last_levels_ = set;
  std::vector<Pass*> passes;
  for (const PassKind kind : plan_->sensor(frame.sensor->name).passes) {
    Pass* pass = passes_.at(kind);
    if (kind == PassKind::kLand && land) pass = land;
    if (kind == PassKind::kWater && water) pass = water;
    passes.push_back(pass);
  }
  for (Pass* pass : passes) pass->prepare(view);
  // The next frame's sea while this one draws: after the uploads, which use both cores, beside
  // the draw's vertex stage, which runs on this thread alone (llvmpipe).
  if (next_time_s_) world_->evaluate_ahead(*next_time_s_);
  ClipmapTimings& c = frame.clipmap;
  c = {};
  c.update_ms = milliseconds_since(start);
  FrameTimings drawn;
  output::FrameImages images = draw_frame(targets_, passes, view, lighting_, with_visual_, drawn);
  c.draw_ms = drawn.draw_ms;
  c.read_back_ms = drawn.read_back_ms;
  if (land) {
    add_land_stats(land->last_stats(), set->last_update(), c);
    c.first_level_cell_m = set->land_store().cell_size_m(c.first_level);
  }
  if (set) {
    c.level_data_ms = set->last_update().data_ms;
    c.on_footprint = set->last_update().on_footprint;
  }
  if (water) {
    c.water = water->last_timings();
    c.triangles += c.water.draw.triangles;
  }
  if (reference_land_) c.triangles += reference_land_->triangles();
  if (boats_) c.triangles += boats_->triangles();
  if (puffs_) c.triangles += puffs_->triangles();
  frame.passes.clear();
  for (const Pass* pass : passes) frame.passes.push_back(pass->kind());
  frame.triangles = c.triangles;
  frame.timings = {c.update_ms, c.draw_ms, c.read_back_ms};
  return images;
}

output::FrameImages FrameRenderer::draw_through_lens(const SensorView& view, SensorFrame& frame) {
  if (!geo::is_distorted(view.intrinsics.distortion)) return draw(view, frame);
  SensorView base = view;
  const auto base_intrinsics = geo::lens_base_intrinsics(view.intrinsics);
  LITTORAL_CHECK(base_intrinsics.has_value(), "a lens the scene reader checked");
  base.intrinsics = *base_intrinsics;
  return output::remap_through_lens(draw(base, frame), base.intrinsics, view.intrinsics);
}

// The scene's air and sun for a ladar; a ladar without its own sky emissivity takes the
// [infrared] band's its line falls in (MWIR below 6 um, else LWIR: at 1-2 um the air's own
// radiance is negligible whichever).
const ladar::SignalModel& FrameRenderer::ladar_model(const SensorConfig& sensor) {
  auto found = ladars_.find(sensor.name);
  if (found == ladars_.end()) {
    const lcc::InfraredConfig& ir = world_->scene().infrared;
    LadarConfig config = *sensor.ladar;
    const bool mwir = config.wavelength_um >= 3.0 && config.wavelength_um < 6.0;
    if (!config.sky_emissivity) config.sky_emissivity = mwir ? ir.sky_emissivity_mwir : ir.sky_emissivity_lwir;
    ladar::BackgroundConditions background;
    background.air_temperature_k = ir.air_temperature_k;
    background.sun_direction_enu = lighting_.sun_direction_enu;
    found = ladars_
                .emplace(sensor.name, ladar::SignalModel(sensor, config, world_->appearance().materials,
                                                         background))
                .first;
  }
  return found->second;
}

// Kept while the sensor's sample grid stays the same (it does unless its intrinsics change).
const ladar::SampleOptics& FrameRenderer::ladar_optics(const SensorConfig& sensor,
                                                       const geo::PinholeIntrinsics& grid) {
  auto found = ladar_optics_.find(sensor.name);
  if (found == ladar_optics_.end() || !(found->second.grid == grid)) {
    found =
        ladar_optics_.insert_or_assign(sensor.name, ladar::sample_optics(ladar_model(sensor), grid))
            .first;
  }
  return found->second;
}

// The G-buffer is the frame's own attachments with one sample a detector, else a second draw
// at subsamples times the sensor's resolution (finer clipmap levels kept accordingly).
void FrameRenderer::run_ladar(const SensorView& view, int frame_index, SensorFrame& frame) {
  const SensorConfig& sensor = *frame.sensor;
  const ladar::SignalModel& model = ladar_model(sensor);
  const int n = sensor.ladar->subsamples;
  const auto start = Clock::now();
  output::FrameImages fine;
  const output::FrameImages* gbuffer_images = &frame.images;
  double gbuffer_ms = 0.0;
  if (n > 1) {
    SensorView sampled = view;
    sampled.intrinsics.width_px *= n;
    sampled.intrinsics.height_px *= n;
    sampled.read_surface = true;
    SensorFrame scratch;
    scratch.sensor = frame.sensor;
    fine = draw_through_lens(sampled, scratch);
    gbuffer_images = &fine;
    gbuffer_ms = scratch.timings.total_ms();
  }
  const ladar::GBuffer gbuffer{gbuffer_images->width, gbuffer_images->height,
                               gbuffer_images->range_m, gbuffer_images->surface,
                               gbuffer_images->blend,   gbuffer_images->veil,
                               gbuffer_images->veil_range_m};
  const auto signal_start = Clock::now();
  const ladar::FrameGeometry geometry =
      ladar::frame_geometry(model, frame.pose, lighting_.sun_direction_enu);
  frame.images.ladar = ladar::simulate_ladar_frame(
      model, gbuffer, view.intrinsics, ladar_optics(sensor, ladar::sample_grid(view.intrinsics, n)),
      frame.pose, geometry,
      ladar::frame_key(world_->scene().seed, sensor.name, static_cast<std::uint64_t>(frame_index)));
  frame.images.surface.clear();
  frame.images.blend.clear();
  frame.images.veil.clear();
  frame.images.veil_range_m.clear();
  const double signal_ms = milliseconds_since(signal_start);
  frame.ladar = ladar::ladar_summary(model, view.intrinsics, geometry, frame.images.ladar);
  frame.ladar_timings = {gbuffer_ms, signal_ms, milliseconds_since(start)};
}

double FrameRenderer::set_infrared(bool mwir, bool lwir) {
  const auto start = Clock::now();
  std::vector<std::pair<ImageKind, lcc::InfraredBand>> bands;
  for (const auto& [kind, band, on] : {std::tuple{ImageKind::kMwir, radiometry::mwir_band(), mwir},
                                       std::tuple{ImageKind::kLwir, radiometry::lwir_band(), lwir}}) {
    if (!on) continue;
    auto conditions = ir_conditions_.find(kind);
    if (conditions == ir_conditions_.end()) {
      conditions = ir_conditions_
                       .emplace(kind, lcc::infrared_conditions(world_->scene().infrared, band.kind,
                                                               lighting_.sun_direction_enu))
                       .first;
    }
    bands.emplace_back(kind, lcc::InfraredBand(world_->appearance().materials, band, conditions->second));
  }
  infrared_ = std::move(bands);
  if (puffs_) {
    const lcc::InfraredBand* of[2] = {nullptr, nullptr};
    for (const auto& [kind, band] : infrared_) of[kind == ImageKind::kMwir ? 0 : 1] = &band;
    puffs_->set_bands(of[0], of[1]);
  }
  const double ms = milliseconds_since(start);
  log::debug("infrared bands switched in {:.3f} ms", ms);
  return ms;
}

void FrameRenderer::run_infrared(const SensorView& view, SensorFrame& frame) const {
  output::FrameImages& images = frame.images;
  for (const auto& [kind, band] : infrared_) {
    std::vector<float> image =
        lcc::infrared_frame(band, images.range_m, images.surface, images.blend, view.intrinsics, view.pose);
    if (!images.veil.empty()) {
      lcc::add_veil(band, kind == ImageKind::kMwir ? 0 : 1, image, images.veil, images.veil_range_m,
                    view.intrinsics, view.pose);
    }
    (kind == ImageKind::kMwir ? images.mwir : images.lwir) = std::move(image);
  }
}

SensorFrame FrameRenderer::render(const SensorConfig& sensor, int frame_index, std::optional<double> time_s) {
  const Scene& scene = world_->scene();
  const double t = time_s.value_or(scene.frames.time_of(scene.time_s, frame_index));
  world_->advance_to(t);
  next_time_s_.reset();
  if (time_s) {
    next_time_s_ = next_clock_s_;
  } else if (next_frame_) {
    next_time_s_ = scene.frames.time_of(scene.time_s, *next_frame_);
  }
  SensorFrame frame;
  frame.sensor = &sensor;
  frame.frame = frame_index;
  frame.fleet_ms = world_->last_fleet_ms();
  frame.ocean_ms = world_->last_ocean_ms();
  frame.ocean_ahead_ms = world_->last_ocean_ahead_ms();
  frame.posed = world_->posed(sensor);
  frame.pose = geo::make_sensor_pose(world_->frame(), frame.posed);
  SensorView view{geo::intrinsics_of(sensor), frame.pose, sensor.near_m, sensor.max_range_m};
  view.time_s = t;
  view.read_surface = plan_->sensor(sensor.name).gbuffer || keep_surface_;
  frame.images = draw_through_lens(view, frame);
  // The ocean's evaluation at the frame's time is part of its update (as its uploads are).
  frame.clipmap.update_ms += frame.ocean_ms;
  frame.timings.cpu_ms = frame.clipmap.update_ms;
  std::vector<float> surface = keep_surface_ ? frame.images.surface : std::vector<float>{};
  std::vector<float> blend = keep_surface_ ? frame.images.blend : std::vector<float>{};
  std::vector<float> veil = keep_surface_ ? frame.images.veil : std::vector<float>{};
  std::vector<float> veil_range = keep_surface_ ? frame.images.veil_range_m : std::vector<float>{};
  if (!infrared_.empty()) run_infrared(view, frame);
  if (sensor.ladar) run_ladar(view, frame_index, frame);
  frame.images.surface = std::move(surface);
  frame.images.blend = std::move(blend);
  frame.images.veil = std::move(veil);
  frame.images.veil_range_m = std::move(veil_range);
  if (!scene.output.wants(ImageKind::kRange)) frame.images.range_m.clear();
  log::debug("sensor {} frame {}: {} x {} px in {:.1f} ms", sensor.name, frame_index, sensor.width_px,
             sensor.height_px, frame.timings.total_ms());
  return frame;
}

std::vector<SensorFrame> FrameRenderer::render_all(int frame_index) {
  std::vector<SensorFrame> frames;
  for (const SensorConfig& sensor : world_->scene().sensors) frames.push_back(render(sensor, frame_index));
  return frames;
}

world::FrameRecord FrameRenderer::frame_record(const SensorFrame& frame) const {
  world::FrameRecord record{&frame.posed, frame.frame, frame.pose, &frame.images, record_, frame.ladar, {}};
  if (clipmap_land_) {
    const ClipmapTimings& c = frame.clipmap;
    record.levels = world::LevelsRecord{c.first_level, c.first_level_cell_m, c.on_footprint,
                                        plan_->levels.range_error_m, c.land_by_budget};
  }
  return record;
}

}  // namespace littoral::render
