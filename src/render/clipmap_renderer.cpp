#include "render/clipmap_renderer.hpp"

#include <numbers>
#include <vector>

namespace littoral::render {
namespace {

clipmap::LevelSetOptions land_only(int n, int levels, bool toroidal) {
  clipmap::LevelSetOptions options;
  options.n = n;
  options.land_levels = levels;
  options.levels = levels;
  options.toroidal = toroidal;
  return options;
}

}  // namespace

void add_land_stats(const LandStats& land, const clipmap::LevelSetUpdate& update, ClipmapTimings& timings) {
  timings.first_level = land.first_level;
  timings.level_data_ms = update.data_ms;
  timings.on_footprint = update.on_footprint;
  timings.range_error_m = update.range_error_m;
  timings.land_by_budget = update.land_by_budget;
  timings.upload_bytes = land.upload_bytes;
  timings.texels_uploaded = land.texels_uploaded;
  timings.detail_lowered = update.land_lowered;
  timings.triangles += land.draw.triangles;
  timings.regions_drawn += land.draw.regions_drawn;
  timings.regions_culled += land.draw.regions_culled;
}

ClipmapRenderer::ClipmapRenderer(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                                 int n, int levels, bool with_visual, bool toroidal)
    : frame_(&frame), with_visual_(with_visual), levels_(package, frame, land_only(n, levels, toroidal)),
      geometry_(n), land_(levels_, geometry_, with_visual) {
  if (with_visual) sky_.emplace(targets_);
}

ClipmapRenderer::GpuMemory ClipmapRenderer::gpu_memory() const {
  GpuMemory memory;
  memory.level_texture_bytes = land_.level_texture_bytes();
  memory.texture_bytes = land_.gpu_bytes();
  memory.index_bytes = geometry_.index_bytes();
  return memory;
}

output::FrameImages ClipmapRenderer::render(const SensorView& view, const Lighting& lighting) {
  timings_ = {};
  const auto start = std::chrono::steady_clock::now();
  update_levels(levels_, *frame_, view);
  land_.prepare(view);
  timings_.update_ms = milliseconds_since(start);
  std::vector<Pass*> passes;
  if (sky_) passes.push_back(&*sky_);
  passes.push_back(&land_);
  FrameTimings frame;
  output::FrameImages images = draw_frame(targets_, passes, view, lighting, with_visual_, frame);
  timings_.draw_ms = frame.draw_ms;
  timings_.read_back_ms = frame.read_back_ms;
  add_land_stats(land_.last_stats(), levels_.last_update(), timings_);
  return images;
}

}  // namespace littoral::render
