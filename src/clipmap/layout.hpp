#pragma once
// Geometry clipmap level layout (Losasso & Hoppe 2004, sec. 3; Asirvatham & Hoppe 2005, GPU Gems 2
// ch. 2): L nested square grids of n = 2^k - 1 vertices a side, level l with cells 2^l times the
// finest. Each level is cut into regions that the GPU draws as instanced grid patches:
//   - 12 blocks of m x m vertices (m = (n + 1) / 4) forming the ring,
//   - 4 ring fix-ups of m x 3 vertices filling the gaps between blocks,
//   - an L-shaped interior trim, 1 cell wide, on the side the finer level leaves free,
//   - the finest level: 16 blocks and the full fix-up cross (no hole).
// All coordinates here are integers: a level's cells in its own units, positions in finest-level
// cells from the scene origin (the anchor), so levels nest exactly and never drift. Plain C++.

#include <array>
#include <cstdint>
#include <vector>

namespace littoral::clipmap {

struct Int2 {
  std::int64_t x = 0;
  std::int64_t y = 0;
  friend bool operator==(const Int2&, const Int2&) = default;
};

enum class RegionKind : std::uint8_t { kBlock, kFixup, kTrim };

// A rectangle of cells of one level, relative to that level's origin (x east, y north).
struct Region {
  RegionKind kind = RegionKind::kBlock;
  int x = 0;
  int y = 0;
  int width = 0;   // cells
  int height = 0;
};

struct LevelLayout {
  int level = 0;
  Int2 origin;                 // south-west vertex, in this level's cells from the anchor
  std::vector<Region> regions;
  std::int64_t cell_size() const { return std::int64_t{1} << level; }  // in finest cells
  // South-west vertex in finest cells.
  Int2 origin_finest() const { return {origin.x * cell_size(), origin.y * cell_size()}; }
};

class ClipmapLayout {
 public:
  // n = 2^k - 1 with 3 <= k <= 10 (7 ... 1023); levels >= 1. Level `centred` (0 by default)
  // is centred on the viewer and the coarser levels nest around it as Losasso & Hoppe's
  // levels do around their finest; levels finer than it (a sea finer than the land's data)
  // nest inside it, each as near the viewer's centre as the nesting allows (level l's centre
  // within 2^(centred - l) + 1 of its cells of the viewer: a finer level has two places in its
  // coarser one). A layout and the same one with its finer levels stripped (levels - centred,
  // centred 0) give the coarser levels the same origins, so land and sea share one snap.
  ClipmapLayout(int n, int levels, int centred = 0);

  int n() const { return n_; }
  int m() const { return m_; }
  int level_count() const { return levels_; }
  int centred_level() const { return centred_; }
  int cells_per_side() const { return n_ - 1; }

  // The levels centred on a viewer at (x, y), in finest cells from the anchor. Every level's
  // origin is even in its own units, and each finer level sits m - 1 or m cells in from the
  // coarser one's origin, which leaves room for the trim on the other side.
  std::vector<LevelLayout> levels_around(double x, double y) const;
  // The same from level `first` on: finer levels are not drawn (the viewer is too high above
  // the terrain for them, Losasso & Hoppe 2004 sec. 4.1) and level `first` fills its whole
  // square, as the finest level does.
  std::vector<LevelLayout> levels_around(double x, double y, int first) const;

  // Origin of level `level` for a viewer at (x, y): the same as levels_around()[level].origin.
  std::vector<Int2> origins_around(double x, double y) const;

 private:
  std::vector<Region> ring_regions(Int2 finer_offset) const;
  std::vector<Region> finest_regions() const;

  int n_;
  int m_;
  int levels_;
  int centred_;
};

// One triangle of the level mesh, in finest cells from the anchor; degenerate triangles (zero
// area) along each finer level's outer edge join its odd vertices to the coarser level.
struct Triangle {
  std::array<Int2, 3> corners;
};

// The whole mesh of a layout as triangles (two per cell, plus the degenerate ones). Used by the
// tests to prove coverage and watertightness; the GPU builds the same triangles from patches.
std::vector<Triangle> layout_triangles(const std::vector<LevelLayout>& levels, int n);

}  // namespace littoral::clipmap
