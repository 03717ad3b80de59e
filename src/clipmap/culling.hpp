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

#include <array>
#include <cstddef>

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

// At most kCullPiecesMax^2 regions, held in place (the draw asks for them every region and
// frame, so they are not allocated).
class Pieces {
 public:
  void push_back(const Region& region) { regions_.at(count_++) = region; }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  const Region& operator[](std::size_t i) const { return regions_[i]; }
  const Region* begin() const { return regions_.data(); }
  const Region* end() const { return regions_.data() + count_; }

 private:
  std::array<Region, static_cast<std::size_t>(kCullPiecesMax) * kCullPiecesMax> regions_{};
  std::size_t count_ = 0;
};
Pieces cull_pieces(const Region& region);

// What a frame draws of a region: nothing when `culled(region)`, else the region whole or, when
// it has pieces, those that `culled` keeps; `culled_count` counts the culled region or pieces.
// The one rule the clipmap's draw and any mesh built to match it (the bare-draw floor) follow.
struct DrawnPieces {
  Pieces drawn;
  int culled_count = 0;
};
template <class Culled>
DrawnPieces drawn_pieces(const Region& region, const Culled& culled) {
  DrawnPieces out;
  if (culled(region)) {
    out.culled_count = 1;
    return out;
  }
  const Pieces pieces = cull_pieces(region);
  for (const Region& piece : pieces) {
    if (pieces.size() > 1 && culled(piece)) {
      ++out.culled_count;
    } else {
      out.drawn.push_back(piece);
    }
  }
  return out;
}

}  // namespace littoral::clipmap
