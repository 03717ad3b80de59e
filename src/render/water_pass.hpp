#pragma once
// The sea on the level set's water layer (Tessendorf 2001; docs/design.md, "Ocean"): the world's
// FFT ocean (ocean/ocean_surface.hpp, evaluated by the world at the frame's time) drawn on every
// level of clipmap/level_set.hpp that holds sea, from the finest — finer than the land's, down to
// [ocean] finest_cell_m — to the horizon (levels without sea are culled whole). prepare()
// uploads the water levels' texels the level set's update brought and, once per ocean time, the
// cascades' fields into texture arrays with the mip chains ocean/field_texels.hpp builds on the
// CPU (the world's: World::field_texels); draw() draws the displaced sea surface after
// the land, into the same targets (range, visual, and the G-buffer's normal and sea-water class
// that the ladar and infrared passes read). It draws the same sea whatever draws the land (the
// clipmap or the reference mesh). With wakes (world::World's fleet, wake/wave_particles.hpp), each
// frame evaluates the particles' height and slopes at every vertex of the water levels their
// discs touch, on the CPU at the waves' undisplaced lattice point, as the fleet's physics query
// does, and the vertex adds them to the waves (the fragment to the slopes): range, normals, the
// G-buffer and so the ladar and IR see the wakes; their foam (wake/foam_patches.hpp) is evaluated
// at the same vertices and joins the whitecaps and the shore foam as the G-buffer's foam
// coverage (the sea_foam class, blended). On levels whose cells are too coarse to carry the
// waves (ocean::range_step_cell_m), each pixel's range steps along its ray to the surface
// the fields give there (docs/design.md, "Ocean": the range step). Shaders: clipmap_water.vert,
// water.frag. Needs a current OpenGL 4.5 context.

#include "clipmap/level_set.hpp"
#include "gl/objects.hpp"
#include "ocean/field_texels.hpp"
#include "ocean/ocean_surface.hpp"
#include "render/clipmap_draw.hpp"
#include "render/pass.hpp"
#include "world/world.hpp"

#include <optional>
#include <vector>

namespace littoral::render {

struct WaterTimings {
  double levels_ms = 0.0;   // the water levels' texels uploaded
  double fields_ms = 0.0;   // the ocean's fields uploaded (their mip chains built, unless ahead)
  double draw_ms = 0.0;     // issuing the draws (the GPU time is in the frame's draw time)
  double wakes_ms = 0.0;    // the wakes evaluated at the levels' vertices and uploaded
  std::uint64_t wake_vertices = 0;  // vertices the wakes were evaluated at
  std::uint64_t texels_uploaded = 0;
  ClipmapDrawStats draw;
  int first_level = 0;          // the finest level drawn (height rule, then streaming)
  bool detail_lowered = false;  // streaming: a level's data had not arrived
};

// How far the waves move the surface from its still-water lattice, for culling: heights and
// choppy displacement stay within a few Hs (4 sigma of each).
float water_culling_reach_m(const ocean::OceanSurface& ocean);

class WaterPass final : public Pass {
 public:
  // `levels` (with a water layer), `geometry` and `world` (with an ocean) must outlive the pass.
  WaterPass(clipmap::LevelSet& levels, ClipmapGeometry& geometry, world::World& world,
            bool with_visual);

  PassKind kind() const override { return PassKind::kWater; }
  // Needs the ocean evaluated at view.time_s (world::World::advance_to).
  void prepare(const SensorView& view) override;
  void draw(const SensorView& view, const Lighting& lighting) override;
  std::size_t triangles() const override { return timings_.draw.triangles; }
  // Level and field textures.
  std::size_t gpu_bytes() const override;

  const WaterTimings& last_timings() const { return timings_; }
  const ocean::OceanSurface& ocean() const { return *ocean_; }
  const clipmap::LevelStore& store() const { return levels_->water_store(); }
  const clipmap::ClipmapLayout& layout() const { return levels_->layout(); }
  // The level set's streamer (every layer's); null when the levels come synchronously.
  const clipmap::LevelStreamer* streamer() const { return levels_->streamer(); }

 private:
  void upload_fields();
  void upload_wakes();
  void set_level_uniforms(int level);

  clipmap::LevelSet* levels_;
  ClipmapGeometry* geometry_;
  world::World* world_;  // its ocean's field texels (World::field_texels)
  const ocean::OceanSurface* ocean_;
  bool with_visual_;
  std::optional<double> fields_time_;  // the ocean time whose fields are on the GPU
  gl::Texture levels_texture_;
  gl::Texture displacement_;  // RGBA32F: dispX, dispY, height, foam (deep cascades)
  gl::Texture slopes_;        // RG32F: slopes
  int field_mip_levels_ = 1;
  double range_step_cell_m_ = 0.0;   // levels with coarser cells step their ranges (water.frag)
  gl::Texture wake_levels_;          // RGBA32F a level: wake height, d/dx, d/dy, foam (by vertex)
  std::uint32_t wake_level_mask_ = 0;  // the levels whose layer holds this frame's wakes
  std::vector<float> wake_staging_;
  gl::Program program_;
  WaterTimings timings_;
};

}  // namespace littoral::render
