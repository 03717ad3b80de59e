// Frustum culling of clipmap regions: boxes in front, behind and beside a camera.

#include "clipmap/culling.hpp"
#include "geo/sensor_pose.hpp"

#include <gtest/gtest.h>

namespace littoral::clipmap {
namespace {

// A camera at the ENU origin looking north, level, 60 degrees across, 4:3.
glm::dmat4 north_looking_camera() {
  geo::SensorPose pose;
  pose.camera_to_enu = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0));
  return geo::camera_relative_view_projection({640, 480, 60.0}, pose, 1.0);
}

Box box(glm::dvec3 lo, glm::dvec3 hi) { return {lo, hi}; }

TEST(CullingTest, BoxesAheadAreKeptAndOthersCulled) {
  const glm::dmat4 vp = north_looking_camera();
  EXPECT_FALSE(outside_frustum(vp, box({-10, 100, -10}, {10, 200, 10})));      // ahead
  EXPECT_TRUE(outside_frustum(vp, box({-10, -200, -10}, {10, -100, 10})));     // behind
  EXPECT_TRUE(outside_frustum(vp, box({-1000, 100, -10}, {-900, 200, 10})));   // far left
  EXPECT_TRUE(outside_frustum(vp, box({900, 100, -10}, {1000, 200, 10})));     // far right
  EXPECT_TRUE(outside_frustum(vp, box({-10, 100, 500}, {10, 200, 600})));      // above
  EXPECT_TRUE(outside_frustum(vp, box({-10, 100, -600}, {10, 200, -500})));    // below
  // Straddling the camera (some corners behind, some in front) is kept.
  EXPECT_FALSE(outside_frustum(vp, box({-10, -100, -10}, {10, 100, 10})));
  // Just inside the right edge: tan(30 deg) * 1000 = 577 m at 1 km.
  EXPECT_FALSE(outside_frustum(vp, box({570, 1000, -1}, {600, 1001, 1})));
  EXPECT_TRUE(outside_frustum(vp, box({585, 1000, -1}, {600, 1001, 1})));
}

TEST(CullingTest, RegionBoxIsTheLatticeRectangleWidenedByTheDeltas) {
  LevelLayout level;
  level.level = 2;
  level.origin = {-10, 4};
  const Region region{RegionKind::kBlock, 3, 5, 16, 8};
  DeltaBounds bounds;
  bounds.add({-1.0f, 2.0f, -30.0f, 100.0f});
  bounds.add({0.5f, 3.0f, 2500.0f, 2600.0f});
  bounds.add({9.0f, 9.0f, 9e9f, std::nanf("")});  // no data: not part of the bounds
  const Box b = region_box(level, region, 100.0, {50.0, -20.0, 1000.0}, bounds);
  EXPECT_DOUBLE_EQ(b.lo.x, -7 * 100.0 - 50.0 - 1.0);
  EXPECT_DOUBLE_EQ(b.hi.x, 9 * 100.0 - 50.0 + 0.5);
  EXPECT_DOUBLE_EQ(b.lo.y, 9 * 100.0 + 20.0 + 2.0);
  EXPECT_DOUBLE_EQ(b.hi.y, 17 * 100.0 + 20.0 + 3.0);
  EXPECT_DOUBLE_EQ(b.lo.z, -30.0 - 1000.0);
  EXPECT_DOUBLE_EQ(b.hi.z, 2500.0 - 1000.0);
  DeltaBounds other;
  other.add({-5.0f, 0.0f, 0.0f, 0.0f});
  EXPECT_FLOAT_EQ(merged(bounds, other).lo[0], -5.0f);
  EXPECT_FLOAT_EQ(merged(bounds, other).hi[2], 2500.0f);
  EXPECT_FLOAT_EQ(merged(DeltaBounds{}, other).lo[0], -5.0f);
}

TEST(CullingTest, ABlocksPiecesTileItExactlyAndOtherRegionsStayWhole) {
  const Region block{RegionKind::kBlock, 10, 20, 63, 63};  // n = 255: m - 1 = 63 cells
  const Pieces pieces = cull_pieces(block);
  ASSERT_EQ(pieces.size(), 9u);  // 63 / 16 = 3 a side, of 21 cells
  std::vector<int> covered(63 * 63, 0);
  for (const Region& p : pieces) {
    EXPECT_EQ(p.kind, RegionKind::kBlock);
    EXPECT_GE(p.width, 16);
    for (int y = p.y; y < p.y + p.height; ++y) {
      for (int x = p.x; x < p.x + p.width; ++x) {
        ASSERT_TRUE(x >= 10 && x < 73 && y >= 20 && y < 83);
        ++covered[static_cast<std::size_t>((y - 20) * 63 + (x - 10))];
      }
    }
  }
  for (const int c : covered) ASSERT_EQ(c, 1);  // every cell once
  // Fix-ups, trims and small blocks are drawn as they are.
  for (const Region& whole : {Region{RegionKind::kFixup, 0, 0, 63, 2}, Region{RegionKind::kTrim, 0, 0, 1, 129},
                              Region{RegionKind::kBlock, 0, 0, 31, 31}}) {
    const Pieces one = cull_pieces(whole);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].width, whole.width);
    EXPECT_EQ(one[0].height, whole.height);
  }
  EXPECT_EQ(cull_pieces(Region{RegionKind::kBlock, 0, 0, 255, 255}).size(), 4u * 4u);  // n = 1023: at most 4 a side
}

TEST(CullingTest, ANarrowViewKeepsSomePiecesOfABlockItMeets) {
  // A block 0..64 cells east and 0..64 north of a camera looking north at 1 m cells: the view's
  // 60 degrees see the block's middle columns ahead but not its near corners.
  DeltaBounds bounds;
  bounds.add({0.0f, 0.0f, -1.0f, 1.0f});
  LevelLayout level;
  level.origin = {-32, 0};
  const Region block{RegionKind::kBlock, 0, 0, 64, 64};
  const glm::dmat4 camera = north_looking_camera();
  ASSERT_FALSE(outside_frustum(camera, region_box(level, block, 1.0, glm::dvec3(0.0), bounds)));
  int kept = 0;
  const Pieces pieces = cull_pieces(block);
  for (const Region& p : pieces) kept += !outside_frustum(camera, region_box(level, p, 1.0, glm::dvec3(0.0), bounds));
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, static_cast<int>(pieces.size()));
}

TEST(CullingTest, DrawnPiecesCullTheWholeFirstThenEachPieceOfASplitBlock) {
  const Region block{RegionKind::kBlock, 0, 0, 64, 64};  // 4 x 4 pieces of 16 cells
  int asked = 0;
  // Everything culled: one question, the region counted once, nothing drawn.
  const DrawnPieces none = drawn_pieces(block, [&](const Region&) {
    ++asked;
    return true;
  });
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(none.culled_count, 1);
  EXPECT_TRUE(none.drawn.empty());
  // The whole kept, the pieces west of x = 32 culled: the eastern half's eight pieces drawn.
  asked = 0;
  const auto west_culled = [&](const Region& r) {
    ++asked;
    return r.width < 64 && r.x + r.width <= 32;  // a piece wholly west of x = 32
  };
  const DrawnPieces half = drawn_pieces(block, west_culled);
  EXPECT_EQ(asked, 1 + 16);
  EXPECT_EQ(half.culled_count, 8);
  ASSERT_EQ(half.drawn.size(), 8u);
  int cells = 0;
  for (const Region& r : half.drawn) {
    EXPECT_GE(r.x, 32);
    cells += r.width * r.height;
  }
  EXPECT_EQ(cells, 32 * 64);
  // A region with no pieces (a trim) is asked about once and drawn whole.
  asked = 0;
  const Region trim{RegionKind::kTrim, 0, 0, 1, 129};
  const DrawnPieces whole = drawn_pieces(trim, [&](const Region&) {
    ++asked;
    return false;
  });
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(whole.culled_count, 0);
  ASSERT_EQ(whole.drawn.size(), 1u);
  EXPECT_EQ(whole.drawn[0].height, 129);
}

}  // namespace
}  // namespace littoral::clipmap
