// Clipmap layout: the levels cover the plane without gaps or overlaps, and the mesh with its
// degenerate boundary triangles is watertight and consistently oriented, wherever the viewer is.

#include "clipmap/layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace littoral::clipmap {
namespace {

struct Case {
  int n;
  int levels;
  int centred = 0;  // the level centred on the viewer (finer ones: a sea finer than the land)
};

class LayoutTest : public ::testing::TestWithParam<Case> {
 protected:
  std::vector<std::pair<double, double>> viewers() const {
    std::mt19937 random(7u + static_cast<unsigned>(GetParam().n * 31 + GetParam().levels));
    std::uniform_real_distribution<double> position(-5000.0, 5000.0);
    std::vector<std::pair<double, double>> out = {{0.0, 0.0}, {0.5, -0.5}, {-1.0, -1.0}};
    for (int i = 0; i < 5; ++i) out.emplace_back(position(random), position(random));
    return out;
  }
};

TEST_P(LayoutTest, LevelsCoverTheOutermostSquareExactlyOnce) {
  const auto [n, level_count, centred] = GetParam();
  const ClipmapLayout layout(n, level_count, centred);
  for (int first = 0; first < level_count; ++first) {
    for (const auto& [x, y] : viewers()) {
      const auto levels = layout.levels_around(x, y, first);
      ASSERT_EQ(levels.front().level, first);
      const LevelLayout& outer = levels.back();
      const std::int64_t side = std::int64_t{n - 1} * outer.cell_size();
      const Int2 o = outer.origin_finest();
      std::vector<std::uint8_t> count(static_cast<std::size_t>(side * side), 0);
      for (const LevelLayout& level : levels) {
        const std::int64_t s = level.cell_size();
        const Int2 lo = level.origin_finest();
        for (const Region& r : level.regions) {
          for (std::int64_t j = std::int64_t{r.y} * s; j < std::int64_t{r.y + r.height} * s; ++j) {
            for (std::int64_t i = std::int64_t{r.x} * s; i < std::int64_t{r.x + r.width} * s; ++i) {
              const std::int64_t cx = lo.x + i - o.x, cy = lo.y + j - o.y;
              ASSERT_TRUE(cx >= 0 && cy >= 0 && cx < side && cy < side)
                  << "level " << level.level << " leaves the outermost square";
              ++count[static_cast<std::size_t>(cy * side + cx)];
            }
          }
        }
      }
      for (std::size_t k = 0; k < count.size(); ++k) {
        ASSERT_EQ(count[k], 1) << "finest cell " << k % side << "," << k / side << " (viewer " << x
                               << "," << y << ", first level " << first << ")";
      }
    }
  }
}

TEST_P(LayoutTest, MeshIsWatertightAndConsistentlyOriented) {
  const auto [n, level_count, centred] = GetParam();
  const ClipmapLayout layout(n, level_count, centred);
  for (int first = 0; first < level_count; ++first) {
    for (const auto& [x, y] : viewers()) {
      const auto levels = layout.levels_around(x, y, first);
      std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int64_t>, int> directed;
      for (const Triangle& t : layout_triangles(levels, n)) {
        for (int e = 0; e < 3; ++e) {
          const Int2 a = t.corners[static_cast<std::size_t>(e)];
          const Int2 b = t.corners[static_cast<std::size_t>((e + 1) % 3)];
          const auto key = std::make_tuple(a.x, a.y, b.x, b.y);
          ASSERT_EQ(++directed[key], 1) << "directed edge used twice";
        }
      }
      const LevelLayout& outer = levels.back();
      const Int2 o = outer.origin_finest();
      const std::int64_t side = std::int64_t{n - 1} * outer.cell_size();
      auto on_outer_boundary = [&](std::int64_t ax, std::int64_t ay, std::int64_t bx,
                                   std::int64_t by) {
        auto edge = [&](std::int64_t v, std::int64_t lo) { return v == lo || v == lo + side; };
        return (ax == bx && edge(ax, o.x)) || (ay == by && edge(ay, o.y));
      };
      for (const auto& [edge, uses] : directed) {
        const auto [ax, ay, bx, by] = edge;
        const bool has_twin = directed.count(std::make_tuple(bx, by, ax, ay)) == 1;
        if (on_outer_boundary(ax, ay, bx, by)) {
          EXPECT_FALSE(has_twin);
        } else {
          ASSERT_TRUE(has_twin) << "crack at edge " << ax << "," << ay << " - " << bx << "," << by
                                << " (first level " << first << ")";
        }
      }
    }
  }
}

TEST_P(LayoutTest, FinerLevelsSitEvenAndInsideWithRoomForTheTrim) {
  const auto [n, level_count, centred] = GetParam();
  const ClipmapLayout layout(n, level_count, centred);
  for (const auto& [x, y] : viewers()) {
    const auto origins = layout.origins_around(x, y);
    for (std::size_t l = 0; l < origins.size(); ++l) {
      EXPECT_EQ(origins[l].x % 2, 0);
      EXPECT_EQ(origins[l].y % 2, 0);
      // The viewer stays within a few cells of every level's centre.
      const double cell = std::ldexp(1.0, static_cast<int>(l));
      const double centre_x = (static_cast<double>(origins[l].x) + (n - 1) / 2.0) * cell;
      const double centre_y = (static_cast<double>(origins[l].y) + (n - 1) / 2.0) * cell;
      EXPECT_LE(std::abs(centre_x - x), 2.0 * cell + 2.0 * cell * layout.m());
      EXPECT_LE(std::abs(centre_y - y), 2.0 * cell + 2.0 * cell * layout.m());
      if (l == 0) continue;
      const std::int64_t fx = origins[l - 1].x / 2 - origins[l].x;
      const std::int64_t fy = origins[l - 1].y / 2 - origins[l].y;
      EXPECT_TRUE(fx == layout.m() - 1 || fx == layout.m());
      EXPECT_TRUE(fy == layout.m() - 1 || fy == layout.m());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, LayoutTest,
                         ::testing::Values(Case{7, 1}, Case{15, 3}, Case{31, 4}, Case{63, 3},
                                           Case{127, 2}, Case{15, 4, 2}, Case{31, 5, 4}, Case{63, 3, 1}),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return "n" + std::to_string(param_info.param.n) + "_levels" +
                                  std::to_string(param_info.param.levels) + "_centred" +
                                  std::to_string(param_info.param.centred);
                         });

// One snap for land and sea: a layout centred on a coarser level gives that level and the
// coarser ones the origins of the layout with the finer levels stripped (the land's own), and
// its finer levels lie as near the viewer's centre as the nesting allows: the centred level's
// centre is within 2 of its cells of the viewer, and each finer level can halve that only to
// 2 e - 1 of its own cells (it sits at one of two places inside the coarser), so level l is
// within 2^(c - l) + 1 of its cells.
TEST(LayoutCentredTest, CoarserLevelsAreTheStrippedLayoutsAndFinerOnesFollowTheViewer) {
  for (const int centred : {1, 3, 5}) {
    const ClipmapLayout sea(63, 8, centred), land(63, 8 - centred);
    std::mt19937 random(11u + static_cast<unsigned>(centred));
    std::uniform_real_distribution<double> position(-20000.0, 20000.0);
    for (int k = 0; k < 200; ++k) {
      const double x = position(random), y = position(random);  // in the finest (sea) cells
      const double scale = std::ldexp(1.0, -centred);
      const std::vector<Int2> all = sea.origins_around(x, y), stripped = land.origins_around(x * scale, y * scale);
      for (int l = centred; l < 8; ++l) {
        ASSERT_EQ(all[static_cast<std::size_t>(l)], stripped[static_cast<std::size_t>(l - centred)])
            << "level " << l << " viewer " << x << ", " << y;
      }
      for (int l = 0; l < centred; ++l) {
        const double v = std::ldexp(1.0, -l);  // the viewer in level l's cells
        const Int2 o = all[static_cast<std::size_t>(l)];
        const double bound = std::ldexp(1.0, centred - l) + 1.0;
        EXPECT_LE(std::abs(static_cast<double>(o.x) + 31.0 - x * v), bound) << "level " << l;
        EXPECT_LE(std::abs(static_cast<double>(o.y) + 31.0 - y * v), bound) << "level " << l;
      }
    }
  }
}

TEST(LayoutCountsTest, RegionsPerLevelAreTheGpuGemsSet) {
  const ClipmapLayout layout(255, 3);
  const auto levels = layout.levels_around(10.3, -4.2);
  auto count = [](const LevelLayout& level, RegionKind kind) {
    return std::count_if(level.regions.begin(), level.regions.end(),
                         [&](const Region& r) { return r.kind == kind; });
  };
  EXPECT_EQ(count(levels[0], RegionKind::kBlock), 16);
  EXPECT_EQ(count(levels[1], RegionKind::kBlock), 12);
  EXPECT_EQ(count(levels[1], RegionKind::kFixup), 4);
  EXPECT_EQ(count(levels[1], RegionKind::kTrim), 2);
  EXPECT_EQ(layout.m(), 64);
}

}  // namespace
}  // namespace littoral::clipmap
