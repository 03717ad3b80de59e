#pragma once
// Where each water level holds anything the water pass draws, mirrored from the texels as they
// reach the level's texture (level_store.hpp's water layer: NaN where a vertex is not sea). A
// vertex is drawn when its texel or one of its four neighbours is not NaN
// (shaders/clipmap_water.vert: sea, or the shore beside it), and a triangle only where all three
// of its vertices are; so a region whose vertices and their neighbours are all NaN draws
// nothing, and the water pass skips it instead of running its vertices and rasterising its
// triangles only to discard them (over land: much of a coastal scene's water levels). Kept by
// tiles of kTile x kTile texels of the wrapped texture, so the answer is conservative: a region
// beside water in the same tile is drawn (as before). Plain C++.

#include "clipmap/layout.hpp"
#include "clipmap/level_store.hpp"

#include <cstdint>
#include <vector>

namespace littoral::clipmap {

class SeaCoverage {
 public:
  static constexpr int kTile = 8;

  SeaCoverage(int n, int levels);

  // The texels of an upload as they are written into its level's texture.
  void apply(const TexelUpload& upload);
  // Whether any texel among the vertices of `region` of a level laid out at `origin` and their
  // neighbours (the region widened by one, within the level) may be water.
  bool any_water(int level, Int2 origin, const Region& region) const;

 private:
  int n_ = 0;
  int tiles_ = 0;                                  // a side
  std::vector<std::vector<std::uint8_t>> wet_;     // a level's n x n texels: 1 where not NaN
  std::vector<std::vector<std::uint16_t>> count_;  // a level's wet texels a tile
};

}  // namespace littoral::clipmap
