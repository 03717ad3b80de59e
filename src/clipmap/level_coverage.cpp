#include "clipmap/level_coverage.hpp"

#include "clipmap/toroidal.hpp"
#include "core/check.hpp"

#include <algorithm>
#include <cmath>

namespace littoral::clipmap {
namespace {

// The wrapped texel ranges (one, or two across the wrap) of `count` consecutive texels from
// texel `first` of a side of n.
struct Ranges {
  int lo[2] = {0, 0}, hi[2] = {0, 0};  // inclusive
  int size = 0;
};
Ranges wrapped(int first, int count, int n) {
  Ranges r;
  if (first + count <= n) {
    r.lo[0] = first;
    r.hi[0] = first + count - 1;
    r.size = 1;
  } else {
    r.lo[0] = first;
    r.hi[0] = n - 1;
    r.lo[1] = 0;
    r.hi[1] = first + count - 1 - n;
    r.size = 2;
  }
  return r;
}

}  // namespace

LevelCoverage::LevelCoverage(int n, int levels)
    : n_(n),
      tiles_((n + kTile - 1) / kTile),
      valid_(static_cast<std::size_t>(levels),
             std::vector<std::uint8_t>(static_cast<std::size_t>(n) * n, 0)),
      count_(static_cast<std::size_t>(levels),
             std::vector<std::uint16_t>(static_cast<std::size_t>(tiles_) * tiles_, 0)) {
  LITTORAL_CHECK(n >= 1 && levels >= 1, "a level of at least one texel");
}

void LevelCoverage::apply(const TexelUpload& upload) {
  const TexelRect& r = upload.rect;
  LITTORAL_CHECK(r.x >= 0 && r.y >= 0 && r.x + r.width <= n_ && r.y + r.height <= n_ &&
                     upload.texels.size() == static_cast<std::size_t>(r.width) * r.height,
                 "an upload within its level's texture");
  std::vector<std::uint8_t>& valid = valid_.at(static_cast<std::size_t>(upload.level));
  std::vector<std::uint16_t>& count = count_.at(static_cast<std::size_t>(upload.level));
  for (int j = 0; j < r.height; ++j) {
    for (int i = 0; i < r.width; ++i) {
      const int x = r.x + i, y = r.y + j;
      const std::uint8_t now =
          std::isnan(upload.texels[static_cast<std::size_t>(j) * r.width + i][3]) ? 0 : 1;
      std::uint8_t& was = valid[static_cast<std::size_t>(y) * n_ + x];
      if (now == was) continue;
      std::uint16_t& tile = count[static_cast<std::size_t>(y / kTile) * tiles_ + x / kTile];
      tile = now ? tile + 1 : tile - 1;
      was = now;
    }
  }
}

bool LevelCoverage::any_data(int level, Int2 origin, const Region& region) const {
  const std::vector<std::uint16_t>& count = count_.at(static_cast<std::size_t>(level));
  // The region's vertices (x .. x + width) widened by one, within the level (the shader clamps).
  const int x0 = std::max(region.x - 1, 0), x1 = std::min(region.x + region.width + 1, n_ - 1);
  const int y0 = std::max(region.y - 1, 0), y1 = std::min(region.y + region.height + 1, n_ - 1);
  const Ranges xs = wrapped(wrap(origin.x + x0, n_), x1 - x0 + 1, n_);
  const Ranges ys = wrapped(wrap(origin.y + y0, n_), y1 - y0 + 1, n_);
  for (int b = 0; b < ys.size; ++b) {
    for (int ty = ys.lo[b] / kTile; ty <= ys.hi[b] / kTile; ++ty) {
      for (int a = 0; a < xs.size; ++a) {
        for (int tx = xs.lo[a] / kTile; tx <= xs.hi[a] / kTile; ++tx) {
          if (count[static_cast<std::size_t>(ty) * tiles_ + tx] > 0) return true;
        }
      }
    }
  }
  return false;
}

}  // namespace littoral::clipmap
