#pragma once
// The clipmap terrain renderer (Losasso & Hoppe 2004; Asirvatham & Hoppe 2005): the layout and
// toroidal level data of src/clipmap drawn with one attribute-less draw per region, the vertex
// shader fetching each vertex from its level's wrapped texture (shaders/clipmap_terrain.vert),
// into the same targets and outputs as the reference renderer so the two compare pixel by pixel.
// Level data is brought up to date synchronously before each frame (batch rendering wants every
// frame complete and deterministic). Needs a current OpenGL 4.5 context.

#include "clipmap/layout.hpp"
#include "clipmap/level_store.hpp"
#include "render/reference_renderer.hpp"

#include <map>
#include <memory>

namespace littoral::render {

struct ClipmapTimings {
  double update_ms = 0.0;     // CPU: level data for the new position, and its upload
  double draw_ms = 0.0;       // sky and terrain, finished (glFinish)
  double read_back_ms = 0.0;
  std::uint64_t texels_uploaded = 0;
  std::size_t triangles = 0;  // drawn, degenerate ones included
  std::size_t regions_drawn = 0;
  std::size_t regions_culled = 0;  // outside the view frustum
  double total_ms() const { return update_ms + draw_ms + read_back_ms; }
};

class ClipmapRenderer {
 public:
  ClipmapRenderer(const package::TerrainPackage& package, const geo::SceneFrame& frame, int n,
                  int levels, bool with_visual, bool toroidal = true);

  // Per-region frustum culling (clipmap/culling.hpp); on by default.
  void set_culling(bool on) { culling_ = on; }

  output::FrameImages render(const SensorView& view, const Lighting& lighting);

  const ClipmapTimings& last_timings() const { return timings_; }
  const clipmap::StoreCounters& counters() const { return store_.counters(); }

 private:
  void update_levels(const glm::dvec3& camera_enu);
  void draw_levels(const SensorView& view);
  // Cached index buffer of a region shape, and its index count.
  std::pair<GLuint, GLsizei> grid_indices(int width, int height);

  const geo::SceneFrame* frame_;
  clipmap::ClipmapLayout layout_;
  clipmap::LevelStore store_;
  bool with_visual_;
  bool toroidal_;
  bool culling_ = true;
  glm::dvec2 viewer_map_{0.0};
  gl::Texture levels_;
  gl::Program program_;
  gl::VertexArray vertex_array_;
  std::map<std::pair<int, int>, std::pair<gl::Buffer, GLsizei>> grids_;
  gl::Buffer boundary_indices_;
  GLsizei boundary_count_ = 0;
  std::unique_ptr<SkyPass> sky_;
  FrameTargets targets_;
  ClipmapTimings timings_;
};

}  // namespace littoral::render
