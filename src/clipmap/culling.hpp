#pragma once
// Per-region frustum culling of the clipmap (Asirvatham & Hoppe 2005, sec. 2.4: "view frustum
// culling ... at the block level"): a region's vertices lie in a box made of its lattice rectangle
// widened by the level's running delta bounds (level_store.hpp) and, where it blends, the
// coarser level's; the box is skipped when all eight corners lie beyond one clip plane of the
// camera-relative view-projection; a block the frustum meets is tried again in pieces
// (cull_pieces). Conservative: it never drops a visible triangle. Plain C++.

#include "clipmap/layout.hpp"
#include "clipmap/level_store.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace littoral::clipmap {

struct Box {
  glm::dvec3 lo{0.0}, hi{0.0};
};

// True when the box (camera-relative ENU) is wholly outside the left, right, bottom, top or
// near plane of clip space (OpenGL, w > 0 in front of the camera).
bool outside_frustum(const glm::dmat4& view_projection, const Box& box);

// The camera-relative box of a region of a level: lattice cells (origin + region) times the cell
// size, minus the camera's ENU position, widened by `bounds`.
Box region_box(const LevelLayout& level, const Region& region, double cell_m,
               const glm::dvec3& camera_enu, const DeltaBounds& bounds);

// The union of two delta bounds (a level and the coarser one it blends into).
DeltaBounds merged(const DeltaBounds& a, const DeltaBounds& b);

// A block cut into k x k rectangles of about kCullPieceCells cells a side (at most
// kCullPiecesMax a side, so that a wide view's draws stay few), its cells split as evenly as they
// go; any other region, or a block under two pieces a side, whole. A block the
// frustum meets is culled again by these pieces: the same cells (and, every cell cut along the
// same diagonal, the same triangles), fewer of them where a narrow view sees a corner of it.
inline constexpr int kCullPieceCells = 16;
inline constexpr int kCullPiecesMax = 4;
std::vector<Region> cull_pieces(const Region& region);

}  // namespace littoral::clipmap
