// Which regions of a clipmap level hold anything to draw (a land texel with data, a water texel
// that is sea), against a brute-force reading of the level's wrapped texels.

#include "clipmap/level_coverage.hpp"

#include "clipmap/toroidal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace littoral::clipmap {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A whole level's texture from `wet(x, y)` (texel coordinates).
template <class Wet>
TexelUpload whole_level(int level, int n, const Wet& wet) {
  TexelUpload upload;
  upload.level = level;
  upload.rect = TexelRect{0, 0, n, n, 0, 0};
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x)
      upload.texels.push_back({0.0f, 0.0f, 0.0f, wet(x, y) ? -2.0f : kNaN});
  }
  return upload;
}

// What the water shader reads: any texel of the region's vertices widened by one (clamped to
// the level) that is not NaN, at texel (origin + local) mod n.
bool brute_any_data(const std::vector<std::vector<bool>>& wet, int n, Int2 origin,
                    const Region& r) {
  for (int y = std::max(r.y - 1, 0); y <= std::min(r.y + r.height + 1, n - 1); ++y) {
    for (int x = std::max(r.x - 1, 0); x <= std::min(r.x + r.width + 1, n - 1); ++x) {
      if (wet[static_cast<std::size_t>(wrap(origin.y + y, n))]
             [static_cast<std::size_t>(wrap(origin.x + x, n))]) {
        return true;
      }
    }
  }
  return false;
}

TEST(LevelCoverageTest, ARegionOverLandHasNothingToDrawAndOneBesideTheSeaHas) {
  const int n = 63;
  LevelCoverage coverage(n, 2);
  // Level 1: sea in texel columns x >= 40 only.
  coverage.apply(whole_level(1, n, [](int x, int) { return x >= 40; }));
  const Region land{RegionKind::kBlock, 0, 0, 16, 16};
  EXPECT_FALSE(coverage.any_data(1, Int2{0, 0}, land));
  EXPECT_FALSE(coverage.any_data(0, Int2{0, 0}, land)) << "a level nothing was uploaded to";
  EXPECT_TRUE(coverage.any_data(1, Int2{0, 0}, Region{RegionKind::kBlock, 38, 0, 16, 16}));
  // The same region moved by the level's origin onto the sea's texels, and across the wrap.
  EXPECT_TRUE(coverage.any_data(1, Int2{40, 5}, land));
  EXPECT_TRUE(coverage.any_data(1, Int2{-20, 0}, land)) << "texels 43 .. 62 and 0 .. -4";
  EXPECT_FALSE(coverage.any_data(1, Int2{63 * 5 + 1, -63 * 7}, land));
  // A strip of land uploaded over the sea takes it away again.
  TexelUpload strip;
  strip.level = 1;
  strip.rect = TexelRect{40, 0, n - 40, n, 0, 0};
  strip.texels.assign(static_cast<std::size_t>(n - 40) * n, {0.0f, 0.0f, 0.0f, kNaN});
  coverage.apply(strip);
  EXPECT_FALSE(coverage.any_data(1, Int2{40, 5}, land));
  EXPECT_FALSE(coverage.any_data(1, Int2{0, 0}, Region{RegionKind::kBlock, 0, 0, n - 1, n - 1}));
}

TEST(LevelCoverageTest, NeverMissesWaterAndFindsTheLandAwayFromIt) {
  const int n = 127;
  std::mt19937 random(7);
  std::vector<std::vector<bool>> wet(n, std::vector<bool>(n, false));
  // A few small ponds in the wrapped texture.
  for (int p = 0; p < 6; ++p) {
    const int cx = static_cast<int>(random() % n), cy = static_cast<int>(random() % n);
    for (int dy = 0; dy < 3; ++dy) {
      for (int dx = 0; dx < 2; ++dx)
        wet[static_cast<std::size_t>((cy + dy) % n)][static_cast<std::size_t>((cx + dx) % n)] =
            true;
    }
  }
  LevelCoverage coverage(n, 1);
  coverage.apply(whole_level(0, n, [&](int x, int y) {
    return wet[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
  }));
  int dry = 0, wet_regions = 0, found_dry = 0;
  for (int k = 0; k < 4000; ++k) {
    const Int2 origin{static_cast<std::int64_t>(random() % 1000) - 500,
                      static_cast<std::int64_t>(random() % 1000) - 500};
    const int w = 1 + static_cast<int>(random() % 32), h = 1 + static_cast<int>(random() % 32);
    const Region r{RegionKind::kBlock, static_cast<int>(random() % (n - w)),
                   static_cast<int>(random() % (n - h)), w, h};
    const bool truth = brute_any_data(wet, n, origin, r);
    const bool said = coverage.any_data(0, origin, r);
    if (truth) {
      ++wet_regions;
      EXPECT_TRUE(said) << "water missed at origin " << origin.x << ", " << origin.y;
    } else {
      ++dry;
      found_dry += said ? 0 : 1;
    }
  }
  EXPECT_GT(wet_regions, 100);
  EXPECT_GT(dry, 100);
  EXPECT_GT(found_dry, dry / 3) << "the tiles find most of the land regions";
}

}  // namespace
}  // namespace littoral::clipmap
