#pragma once
// The clipmap's water pass (issue 6, "Shared LOD" and "Rendering"): the FFT ocean of
// ocean/ocean_surface.hpp drawn on clipmap levels of its own over the same package, which start
// finer than the land's (down to [ocean] finest_cell_m) and keep only the levels that hold sea
// (empty levels are culled whole). Each frame it evaluates the cascades at the frame's time,
// uploads their fields into mipmapped texture arrays and draws the displaced sea surface after
// the terrain, into the same targets (range, visual, and the G-buffer's normal and sea-water
// class that the ladar and infrared passes read). Its levels come from the package on the
// render thread by default, or from I/O threads with enable_streaming() (clipmap/streamer.hpp,
// as the land's: a level not there yet is drawn from the coarser one). Shaders:
// clipmap_water.vert, water.frag. Needs a current OpenGL 4.5 context.

#include "clipmap/layout.hpp"
#include "clipmap/level_store.hpp"
#include "clipmap/streamer.hpp"
#include "gl/objects.hpp"
#include "ocean/ocean_surface.hpp"
#include "render/clipmap_draw.hpp"
#include "render/view.hpp"

#include <memory>
#include <optional>
#include <unordered_map>

namespace littoral::render {

struct WaterTimings {
  double levels_ms = 0.0;   // water level data for the new position, and its upload
  double ocean_ms = 0.0;    // cascades evaluated at the frame's time (FFTs, foam)
  double fields_ms = 0.0;   // fields uploaded, mipmaps built
  double draw_ms = 0.0;     // issuing the draws (the GPU time is in the frame's draw time)
  std::uint64_t texels_uploaded = 0;
  ClipmapDrawStats draw;
  int first_level = 0;          // the finest level drawn (height rule, then streaming)
  bool detail_lowered = false;  // streaming: a level's data had not arrived
};

struct WaterOptions {
  double finest_cell_m = 1.0;   // the finest water level's cell is at most this
  bool sea_beyond_data = true;  // the sea runs on beyond the package (level_store.hpp)
  double reach_m = 0.0;         // the coarsest level reaches at least this far from the viewer
};

// Sea cells in the package (level_store.hpp's rule, less the sea beyond the data): water-mask
// cells with terrain at most clipmap::kSeaTolerance_m above the sea level (or none), and terrain
// more than that below it; counted on the finest level of at most 4 Mi cells. 0: the package
// holds no sea and a scene builds no ocean.
std::uint64_t count_sea_cells(const package::TerrainPackage& package);

// Water levels finer than the package's: the halvings that bring the finest cell to at most
// `finest_cell_m`.
int water_levels_finer(const package::TerrainPackage& package, double finest_cell_m);
// Water levels in all: at least the land's plus the finer ones, and enough for the coarsest to
// reach options.reach_m from the viewer (a sea seen to the horizon); at most 20.
int water_level_count(const package::TerrainPackage& package, int n, int land_levels,
                      const WaterOptions& options);


class WaterPass {
 public:
  WaterPass(const package::TerrainPackage& package, const geo::SceneFrame& frame,
            const ocean::OceanConfig& ocean, int n, int land_levels, const WaterOptions& options,
            bool with_visual);

  void set_level_drop(LevelDrop rule) { drop_ = rule; }
  void set_culling(bool on) { culling_ = on; }
  // Streams the water levels from I/O threads from now on.
  void enable_streaming(const clipmap::StreamOptions& options);
  const clipmap::LevelStreamer* streamer() const { return streamer_.get(); }

  // Brings the water levels and the ocean to the view and its time (view.time_s): CPU work and
  // uploads, before the frame's draws.
  void prepare(const SensorView& view);
  // Draws into the bound frame targets after the terrain, with its depth buffer (reversed Z).
  void draw(const SensorView& view, const Lighting& lighting);

  const WaterTimings& last_timings() const { return timings_; }
  const ocean::OceanSurface& ocean() const { return ocean_; }
  const clipmap::LevelStore& store() const { return store_; }
  // The still water's depth (m) at a map-frame point as the drawn sea has it: that of the
  // nearest water-layer vertex at the package's resolution (clipmap/level_store.hpp: 1e4 m
  // beyond the terrain, 0 where it is not sea), read from the package once per vertex and kept.
  double depth_m(double x_m, double y_m);
  const clipmap::ClipmapLayout& layout() const { return layout_; }
  // Level and field textures, and index buffers.
  std::size_t gpu_bytes() const;

 private:
  void update_levels(const SensorView& view);
  void update_ocean(double time_s);
  void set_level_uniforms(int level);

  const geo::SceneFrame* frame_;
  clipmap::ClipmapLayout layout_;
  clipmap::LevelStore store_;
  std::unique_ptr<clipmap::LevelStreamer> streamer_;
  int package_level_ = 0;  // the water level whose cells are the package's
  std::unordered_map<std::uint64_t, float> depths_;  // by vertex of that level, for depth_m
  ocean::OceanSurface ocean_;
  bool with_visual_;
  bool culling_ = true;
  LevelDrop drop_ = LevelDrop::kPixel;
  float reach_m_ = 0.0f;  // the waves' largest displacement, for culling
  std::optional<double> ocean_time_;
  glm::dvec2 viewer_map_{0.0};
  gl::Texture levels_;
  gl::Texture displacement_;  // RGBA32F: dispX, dispY, height, foam (deep cascades)
  gl::Texture slopes_;        // RG32F: slopes
  int field_mip_levels_ = 1;
  gl::Program program_;
  ClipmapGeometry geometry_;
  std::vector<float> staging_;
  WaterTimings timings_;
};

}  // namespace littoral::render
