#pragma once
// The clipmap's land on its own (Losasso & Hoppe 2004; Asirvatham & Hoppe 2005): a level set
// with the land layer alone (clipmap/level_set.hpp), its land pass (clipmap_land_pass.hpp) and,
// for a visual image, the sky, in a frame of their own, into the same targets and outputs as the
// reference renderer so that the two compare pixel by pixel — what the clipmap's tests and
// `littoral bench clipmap` measure (frame_renderer.hpp draws the same passes with the sea and the
// boats). Level data is brought up to date synchronously before each frame by default (batch
// rendering wants every frame complete and deterministic); with enable_streaming() it comes from
// I/O threads (clipmap/streamer.hpp) and a level not there yet lowers the detail instead of
// stalling the frame. Needs a current OpenGL 4.5 context.

#include "clipmap/level_set.hpp"
#include "output/frame_images.hpp"
#include "render/clipmap_draw.hpp"
#include "render/clipmap_land_pass.hpp"
#include "render/frame_targets.hpp"
#include "render/sky_pass.hpp"
#include "render/view.hpp"
#include "render/water_pass.hpp"

#include <limits>
#include <optional>

namespace littoral::render {

using clipmap::LevelDrop;  // clipmap/level_drop.hpp, the scene key render.clipmap_level_drop

struct ClipmapTimings {
  double update_ms = 0.0;     // CPU: level data for the new position, and its upload
  double level_data_ms = 0.0; // of which the level data read (both layers: LevelSetUpdate::data_ms)
  double draw_ms = 0.0;       // every pass, finished (glFinish)
  double read_back_ms = 0.0;
  std::uint64_t texels_uploaded = 0;  // land levels (the water pass counts its own)
  std::size_t upload_bytes = 0;       // land levels' texture bytes
  bool detail_lowered = false;        // streaming: a land level's data had not arrived
  std::size_t triangles = 0;  // drawn, degenerate ones included
  std::size_t regions_drawn = 0;
  std::size_t regions_culled = 0;  // outside the view frustum
  int first_level = 0;             // the finest land level drawn (height rule, then streaming)
  bool on_footprint = false;       // the levels centred on the sensor's footprint, not on it
  double first_level_cell_m = 0.0; // that level's cells
  // The land levels' predicted p95 range error at the sensor's sight lines (NaN: not
  // predicted), and the levels the range-error budget dropped (clipmap/range_error.hpp).
  double range_error_m = std::numeric_limits<double>::quiet_NaN();
  int land_by_budget = 0;
  WaterTimings water;              // the water pass's part (in update_ms, draw_ms, triangles)
  double total_ms() const { return update_ms + draw_ms + read_back_ms; }
};

class ClipmapRenderer {
 public:
  ClipmapRenderer(const package::TerrainPackage& package, const geo::SceneFrame& frame, int n,
                  int levels, bool with_visual, bool toroidal = true);

  // Per-region frustum culling (clipmap/culling.hpp); on by default.
  void set_culling(bool on) { levels_.set_culling(on); }
  void set_footprint_focus(bool on) { levels_.set_footprint_focus(on); }
  // The range-error budget (clipmap/range_error.hpp); 0 (the default here): the drop rule alone.
  void set_range_error_budget(double metres) { levels_.set_range_error_budget(metres); }
  // Blends the land cover's tileable regions across class boundaries from now on.
  void enable_splatting(const SplatOptions& options) { land_.enable_splatting(options); }
  bool splatting() const { return land_.splatting(); }
  // Streams the land levels from I/O threads from now on (clipmap/streamer.hpp).
  void enable_streaming(const clipmap::StreamOptions& options) { levels_.enable_streaming(options); }
  const clipmap::LevelStreamer* streamer() const { return levels_.streamer(); }
  // Which finer levels are neither drawn nor updated for the sensor's height h above the
  // terrain under it (LevelDrop); kPixel by default.
  void set_level_drop(LevelDrop rule) { levels_.set_level_drop(rule); }

  output::FrameImages render(const SensorView& view, const Lighting& lighting);

  const ClipmapTimings& last_timings() const { return timings_; }
  const clipmap::LevelSetUpdate& last_update() const { return levels_.last_update(); }
  const clipmap::StoreCounters& counters() const { return levels_.land_store().counters(); }
  // GPU memory the clipmap holds: its level textures (fixed by n and the level count, whatever the
  // package's size) and the index buffers of the region shapes drawn so far.
  struct GpuMemory {
    std::size_t texture_bytes = 0;
    std::size_t index_bytes = 0;
    std::size_t level_texture_bytes = 0;  // one land level's textures (elevation, normals, classes)
    std::size_t total() const { return texture_bytes + index_bytes; }
  };
  GpuMemory gpu_memory() const;
  // The class layer's texture array (R8UI, one layer per level; 0 without a class layer).
  GLuint class_texture() const { return land_.class_texture(); }

 private:
  const geo::SceneFrame* frame_;
  bool with_visual_;
  clipmap::LevelSet levels_;
  ClipmapGeometry geometry_;
  FrameTargets targets_;
  std::optional<SkyPass> sky_;
  ClipmapLandPass land_;
  ClipmapTimings timings_;
};

// The land pass's part of a frame's clipmap timings.
void add_land_stats(const LandStats& land, const clipmap::LevelSetUpdate& update, ClipmapTimings& timings);

}  // namespace littoral::render
