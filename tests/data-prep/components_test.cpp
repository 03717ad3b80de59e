// Streaming no-data component labelling against hand-drawn grids.

#include "data-prep/components.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace littoral::prep {
namespace {

// '.' data, '#' no data inside the outline, 'o' outside the data.
struct Labelled {
  std::vector<Component> components;
  std::vector<std::vector<std::int64_t>> labels;
};

Labelled label(const std::vector<std::string>& picture) {
  const int width = static_cast<int>(picture.front().size());
  auto row_states = [&](const std::string& row) {
    std::vector<PixelState> states;
    for (char c : row) {
      states.push_back(c == '#' ? PixelState::kHole : c == 'o' ? PixelState::kOutside
                                                               : PixelState::kData);
    }
    return states;
  };
  NodataComponents components(width);
  for (std::size_t r = 0; r < picture.size(); ++r) {
    components.add_row(row_states(picture[r]), r + 1 == picture.size());
  }
  components.finish_first_pass();
  Labelled result;
  for (const std::string& row : picture) {
    std::vector<std::int64_t> labels(static_cast<std::size_t>(width));
    components.label_row(row_states(row), labels);
    result.labels.push_back(labels);
  }
  result.components = components.components();
  return result;
}

TEST(NodataComponentsTest, SeparatesInteriorHolesFromRegionsReachingTheEdge) {
  const Labelled result = label({
      "##......",
      "#...##..",
      "....##..",
      "........",
      ".......#",
  });
  ASSERT_EQ(result.components.size(), 3u);
  const Component& corner = result.components[static_cast<std::size_t>(result.labels[0][0])];
  EXPECT_EQ(corner.area_px, 3u);
  EXPECT_TRUE(corner.reaches_edge);
  const Component& hole = result.components[static_cast<std::size_t>(result.labels[1][4])];
  EXPECT_EQ(hole.area_px, 4u);
  EXPECT_FALSE(hole.reaches_edge);
  EXPECT_TRUE(result.components[static_cast<std::size_t>(result.labels[4][7])].reaches_edge);
  EXPECT_EQ(result.labels[3][3], -1);
}

TEST(NodataComponentsTest, MergesAUShapeFoundAsTwoLabelsFirst) {
  const Labelled result = label({
      "........",
      ".#...#..",
      ".#...#..",
      ".#####..",
      "........",
  });
  ASSERT_EQ(result.components.size(), 1u);
  EXPECT_EQ(result.components[0].area_px, 9u);
  EXPECT_FALSE(result.components[0].reaches_edge);
  EXPECT_EQ(result.labels[1][1], result.labels[1][5]);
}

TEST(NodataComponentsTest, DiagonalNeighboursAreNotConnected) {
  const Labelled result = label({
      "......",
      ".#....",
      "..#...",
      "......",
  });
  EXPECT_EQ(result.components.size(), 2u);
  EXPECT_NE(result.labels[1][1], result.labels[2][2]);
}

TEST(NodataComponentsTest, AHoleNextToOutsideReachesTheEdgeFromEveryDirection) {
  // Outside below, above, left and right of four separate holes.
  const Labelled below = label({"....", ".#..", ".o..", "...."});
  EXPECT_TRUE(below.components.at(0).reaches_edge);
  const Labelled above = label({"....", ".o..", ".#..", "...."});
  EXPECT_TRUE(above.components.at(0).reaches_edge);
  const Labelled left = label({"....", ".o#.", "....", "...."});
  EXPECT_TRUE(left.components.at(0).reaches_edge);
  const Labelled right = label({"....", ".#o.", "....", "...."});
  EXPECT_TRUE(right.components.at(0).reaches_edge);
}

TEST(NodataComponentsTest, NoHolesGiveNoComponents) {
  const Labelled result = label({"...", "...", "ooo"});
  EXPECT_TRUE(result.components.empty());
  for (const auto& row : result.labels) {
    for (auto l : row) EXPECT_EQ(l, -1);
  }
}

}  // namespace
}  // namespace littoral::prep
