#pragma once
// The draw loop both clipmap passes share (Asirvatham & Hoppe 2005, sec. 2.3-2.4): for each
// level from the first drawn, the per-level uniforms of the clipmap vertex interface
// (shaders/clipmap_terrain.vert and shaders/clipmap_water.vert: level, n, origin, viewer, cell
// size, region), one attribute-less draw per region that survives frustum culling (the level
// set's one rule, clipmap/level_set.hpp), and the degenerate triangles of the level's outer
// ring. The land and the water pass draw their layers of one level set through one geometry
// (its index buffers, one per region shape). Needs a current OpenGL 4.5 context.

#include "clipmap/layout.hpp"
#include "clipmap/level_set.hpp"
#include "clipmap/level_store.hpp"
#include "gl/objects.hpp"
#include "render/view.hpp"

#include <glm/vec2.hpp>

#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace littoral::render {

struct ClipmapDrawStats {
  std::size_t triangles = 0;  // drawn, degenerate ones included
  std::size_t regions_drawn = 0;
  std::size_t regions_culled = 0;
};

// Where a view's levels go, and the level decision's inputs: the viewer's map position and
// height above the ellipsoid, or (`render.clipmap_centre`, clipmap/level_focus.hpp) a point of
// its footprint and the range to it; its pixels' angle.
struct LevelsCentre {
  bool on_footprint = false;
  double x_m = 0.0, y_m = 0.0;  // map frame
  double height_m = 0.0;        // the viewer's above the ellipsoid; on the footprint, the range
  double pixel_rad = 0.0;
  // The sensor's sight lines on the surface (clipmap/level_focus.hpp), map frame, for the
  // range-error prediction and budget (clipmap/range_error.hpp); empty looking above the horizon.
  std::vector<clipmap::SightPoint> sight;
};
// `was_on_footprint`: where the view's sensor had its levels at its last frame (the threshold's
// hysteresis, clipmap/level_focus.hpp).
LevelsCentre levels_centre(clipmap::LevelSet& levels, const geo::SceneFrame& frame, const SensorView& view,
                           bool was_on_footprint = false);

// The level set's update for a centre, or for a view (at levels_centre()).
const clipmap::LevelSetUpdate& update_levels(clipmap::LevelSet& levels, const LevelsCentre& centre);
const clipmap::LevelSetUpdate& update_levels(clipmap::LevelSet& levels, const geo::SceneFrame& frame,
                                             const SensorView& view);

// Copies an upload's texels (RGBA32F) into its rectangle of its level's layer of `texture` (a
// 2D array, one layer a level), for either layer's level texture.
void upload_texels(GLuint texture, const clipmap::TexelUpload& upload);

class ClipmapGeometry {
 public:
  explicit ClipmapGeometry(int n);

  // Whether a level's region is culled (null: none is).
  using Culled = std::function<bool(const clipmap::LevelLayout& level, const clipmap::Region& region)>;

  // Draws `layout`'s levels from `first_level` on, their cells those of `store`, with `program`
  // (bound by the caller); `per_level` sets a pass's own uniforms for a level. With `culled`, a
  // block that is not culled whole is culled again in pieces of about 16 cells a side, each
  // drawn on its own: the same triangles, fewer of them where the view sees part of a block.
  ClipmapDrawStats draw(GLuint program, const clipmap::ClipmapLayout& layout,
                        const clipmap::LevelStore& store, const glm::dvec2& centre_map,
                        int first_level, const SensorView& view, const Culled& culled,
                        const std::function<void(int level)>& per_level = {});

  // Bytes of the index buffers built so far (one per region shape, and the ring's).
  std::size_t index_bytes() const;

 private:
  std::pair<GLuint, GLsizei> grid_indices(int width, int height);

  gl::VertexArray vertex_array_;
  std::map<std::pair<int, int>, std::pair<gl::Buffer, GLsizei>> grids_;
  gl::Buffer boundary_indices_;
  GLsizei boundary_count_ = 0;
};

}  // namespace littoral::render
