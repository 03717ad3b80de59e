#pragma once
// Where each level of a layer holds anything its pass draws, mirrored from the texels as they
// reach the level's texture (level_store.hpp: the texel's fourth value NaN where the land has
// no data, or where a water vertex is not sea). A land vertex is drawn where its texel is not
// NaN (shaders/clipmap_terrain.vert), a water vertex where its texel or one of its four
// neighbours is not (shaders/clipmap_water.vert: sea, or the shore beside it), and a triangle
// only where all three of its vertices are; so a region whose vertices and their neighbours
// are all NaN draws nothing, and the pass skips it instead of running its vertices and
// rasterising its triangles only to discard them (the water levels over land, the land's over
// the open sea: much of a coastal scene). Kept by tiles of kTile x kTile texels of the wrapped
// texture, so the answer is conservative: a region beside data in the same tile is drawn (as
// before). Plain C++.

#include "clipmap/layout.hpp"
#include "clipmap/level_store.hpp"

#include <cstdint>
#include <vector>

namespace littoral::clipmap {

class LevelCoverage {
 public:
  static constexpr int kTile = 8;

  LevelCoverage(int n, int levels);

  // The texels of an upload as they are written into its level's texture.
  void apply(const TexelUpload& upload);
  // Whether any texel among the vertices of `region` of a level laid out at `origin` and their
  // neighbours (the region widened by one, within the level) may hold data.
  bool any_data(int level, Int2 origin, const Region& region) const;

 private:
  int n_ = 0;
  int tiles_ = 0;                                  // a side
  std::vector<std::vector<std::uint8_t>> valid_;   // a level's n x n texels: 1 where not NaN
  std::vector<std::vector<std::uint16_t>> count_;  // a level's valid texels a tile
};

}  // namespace littoral::clipmap
