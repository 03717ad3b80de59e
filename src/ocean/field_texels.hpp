#pragma once
// A cascade's fields as the water pass's textures hold them (render/water_pass.hpp), built on the
// CPU: an RGBA plane (displacement x, y, height, foam) and an RG plane (slopes), each with its
// whole mip chain. A texel of level l + 1 is the bilinear sample of level l at its centre, the
// midpoint of its four parents, taken as a linear-filtered blit takes it (lerp along x, then
// along y), which is what glGenerateMipmap does for float textures on Mesa (the same bytes on
// llvmpipe). There that blit cost 6.5 ms a frame for a coastal sea's eight cascades; built here
// on the threads and uploaded level by level, the whole upload takes 1.8 ms.

#include "ocean/cascade.hpp"

#include <cstddef>
#include <vector>

namespace littoral::ocean {

struct FieldTexels {
  int n = 0;                        // level 0's side
  int levels = 0;                   // n, n / 2, ..., 1
  std::vector<float> displacement;  // 4 floats a texel, the levels one after another
  std::vector<float> slopes;        // 2 floats a texel, likewise
};

// The levels of a chain from n a side down to 1 (9 at 256): the textures' level count.
int mip_level_count(int n);

// Where level `level` starts, in floats, in a chain of `channels` floats a texel.
std::size_t mip_offset(int n, int channels, int level);

// The cascade's evaluated fields with `foam` (n x n, or null: none) into `out`, every level.
void field_texels(const WaveCascade& cascade, const float* foam, FieldTexels& out);

// Level l + 1 (side / 2 a side) of `channels`-float texels from level l (side a side).
void next_mip_level(const float* level, int side, int channels, float* next);

}  // namespace littoral::ocean
