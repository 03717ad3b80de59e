// The clipmap's per-level vertex data from a real terrain package (the Lanjarón DTM): exact ENU
// positions (curvature included) rebuilt from grid coordinates plus float deltas, toroidal strips
// that keep a CPU mirror equal to a direct read, and upload volumes against full refreshes.

#include "clipmap/level_store.hpp"
#include "data-prep/prep_fixtures.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <random>

namespace littoral::clipmap {
namespace {

class LevelStoreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto options = prep::test::options_for("clipmap_store", {prep::test::lanjaron_dem()},
                                           prep::test::lanjaron_anchor());
    options.lcc = prep::test::lanjaron_clc();
    options.legend = "corine";
    prep::test::run_quietly(options);
    package_ = new package::TerrainPackage(package::TerrainPackage::open(options.out.string()));
  }
  static void TearDownTestSuite() { delete package_; }
  static package::TerrainPackage* package_;
  const geo::SceneFrame frame_{prep::test::lanjaron_anchor()};
};
package::TerrainPackage* LevelStoreTest::package_ = nullptr;

TEST_F(LevelStoreTest, TexelsRebuildTheEllipsoidCorrectPosition) {
  const ClipmapLayout layout(63, 3);
  LevelStore store(*package_, frame_, layout);
  const terrain::Egm96Geoid geoid = terrain::Egm96Geoid::load();
  const auto cells = prep::test::read_float(package_->layer_path(package::Layer::kElevation));
  const auto& gt = package_->manifest().geotransform;
  for (const auto& [X, Y] : std::vector<std::pair<int, int>>{{0, 0}, {100, -300}, {-230, 370}}) {
    const double s = store.cell_size_m(0);
    const double x = X * s, y = Y * s;          // lattice point; the vertex is half a cell on
    const Texel t = store.texel_at(0, X, Y);
    ASSERT_FALSE(std::isnan(t[3]));
    // Level 0 vertices sit on package cell centres and take the cell's value, plus the geoid.
    const int column = static_cast<int>(std::lround((x - gt[0]) / s));
    const int row = static_cast<int>(std::lround((gt[3] - y) / s)) - 1;
    const LocalPosition at{x + s / 2, y + s / 2, 0.0};
    const GeodeticPosition p = frame_.to_geodetic(at);
    EXPECT_NEAR(t[3], cells.at(column, row) + geoid.undulation_m(p.lat_deg, p.lon_deg), 1e-3);
    // Position: lattice point plus the float delta is the exact ENU point, to a millimetre.
    const glm::dvec3 exact = frame_.local_to_enu({at.x_m, at.y_m, double{t[3]}});
    EXPECT_NEAR(x + t[0], exact.x, 1e-3);
    EXPECT_NEAR(y + t[1], exact.y, 1e-3);
    EXPECT_NEAR(t[2], exact.z, 1e-3);
    // And the curvature is there: about d^2 / 2R below the tangent plane (R = 6371 km +- 0.5 %).
    const double d2 = at.x_m * at.x_m + at.y_m * at.y_m;
    EXPECT_NEAR(t[3] - t[2], d2 / (2 * 6.371e6), 0.005 * d2 / (2 * 6.371e6) + 0.05);
  }
  // A level-1 vertex is the bilinear value of the package's first overview at its position.
  const auto half = prep::test::read_float(package_->layer_path(package::Layer::kElevation), 0);
  const double s1 = store.cell_size_m(1), s0 = store.cell_size_m(0);
  const Texel t1 = store.texel_at(1, 40, -60);
  const double u = (40 * s1 + s0 / 2 - gt[0]) / s1 - 0.5, v = (gt[3] - (-60 * s1 + s0 / 2)) / s1 - 0.5;
  const int c = static_cast<int>(std::floor(u)), r = static_cast<int>(std::floor(v));
  const double fx = u - c, fy = v - r;
  const double bilinear = (1 - fy) * ((1 - fx) * half.at(c, r) + fx * half.at(c + 1, r)) +
                          fy * ((1 - fx) * half.at(c, r + 1) + fx * half.at(c + 1, r + 1));
  const GeodeticPosition p1 = frame_.to_geodetic({40 * s1 + s0 / 2, -60 * s1 + s0 / 2, 0.0});
  EXPECT_NEAR(t1[3], bilinear + geoid.undulation_m(p1.lat_deg, p1.lon_deg), 1e-3);
}

// A level's normal map comes from the next finer level's data: level 1's texels all lie on the
// package's full-resolution cell centres, so each is the central difference of the raw cells
// around it — checked against the normal of the exact ENU points of those four cells (curvature
// and the map's turn and scale included), and against the texels' own lattice positions.
TEST_F(LevelStoreTest, NormalMapIsTheFinerDataSCentralDifferences) {
  const ClipmapLayout layout(63, 3);
  LevelStore store(*package_, frame_, layout);
  const terrain::Egm96Geoid geoid = terrain::Egm96Geoid::load();
  const auto cells = prep::test::read_float(package_->layer_path(package::Layer::kElevation));
  const auto& gt = package_->manifest().geotransform;
  const double s0 = store.cell_size_m(0);
  // The ENU point of full-resolution cell (column, row), at its height above the ellipsoid.
  const auto cell_point = [&](int column, int row) {
    const double x = gt[0] + (column + 0.5) * s0, y = gt[3] - (row + 0.5) * s0;
    const GeodeticPosition p = frame_.to_geodetic({x, y, 0.0});
    return frame_.local_to_enu({x, y, cells.at(column, row) + geoid.undulation_m(p.lat_deg, p.lon_deg)});
  };
  double worst = 0.0, steepest = 0.0;
  for (const auto& [X, Y] : std::vector<std::pair<int, int>>{{0, 0}, {50, -150}, {-115, 185}, {20, 70}}) {
    const NormalQuad quad = store.normals_at(1, X, Y);
    for (int k = 0; k < 4; ++k) {
      // Texel (2X + a, 2Y + b) is level-0 vertex (2X + a, 2Y + b): a full-resolution cell centre.
      const int column = static_cast<int>(std::lround(((2 * X + k % 2) * s0 - gt[0]) / s0));
      const int row = static_cast<int>(std::lround((gt[3] - (2 * Y + k / 2) * s0) / s0)) - 1;
      const glm::dvec3 along_x = cell_point(column + 1, row) - cell_point(column - 1, row);
      const glm::dvec3 along_y = cell_point(column, row - 1) - cell_point(column, row + 1);
      const glm::dvec3 expected = glm::normalize(glm::cross(along_x, along_y));
      const glm::dvec3 got = decode_normal(quad[static_cast<std::size_t>(k)]);
      worst = std::max(worst, std::acos(std::min(1.0, glm::dot(got, expected))));
      steepest = std::max(steepest, std::acos(expected.z));
    }
  }
  // The store takes the vertex's Jacobian for its four texels and leaves out the geoid's slope.
  EXPECT_LT(worst, 3e-4);
  EXPECT_GT(steepest, 0.2);  // real slopes, not a flat test
}

// Level-0 vertices sit on package cell centres: their class is that cell's; a coarser vertex
// takes the nearest cell of the package's MODE overview.
TEST_F(LevelStoreTest, ClassLayerIsTheNearestPackageCell) {
  const ClipmapLayout layout(63, 3);
  LevelStore store(*package_, frame_, layout);
  ASSERT_TRUE(store.has_classes());
  const auto cells = prep::test::read_float(package_->layer_path(package::Layer::kClasses));
  const auto& gt = package_->manifest().geotransform;
  const double s = store.cell_size_m(0);
  int with_class = 0;
  for (const auto& [X, Y] : std::vector<std::pair<int, int>>{{0, 0}, {100, -300}, {-230, 370}, {37, 12}}) {
    const int column = static_cast<int>(std::lround((X * s - gt[0]) / s));
    const int row = static_cast<int>(std::lround((gt[3] - Y * s) / s)) - 1;
    const auto expected = static_cast<std::uint8_t>(cells.at(column, row));
    EXPECT_EQ(store.class_at(0, X, Y), expected) << X << "," << Y;
    with_class += expected != lcc::kNoMaterial;
  }
  EXPECT_GE(with_class, 3);
  const auto half = prep::test::read_float(package_->layer_path(package::Layer::kClasses), 0);
  const double s1 = store.cell_size_m(1);
  const double u = (40 * s1 + s / 2 - gt[0]) / s1 - 0.5, v = (gt[3] - (-60 * s1 + s / 2)) / s1 - 0.5;
  EXPECT_EQ(store.class_at(1, 40, -60),
            static_cast<std::uint8_t>(half.at(static_cast<int>(std::floor(u + 0.5)),
                                              static_cast<int>(std::floor(v + 0.5)))));
}

TEST_F(LevelStoreTest, ToroidalStripsKeepTheMirrorEqualToDirectReads) {
  const int n = 63;
  const ClipmapLayout layout(n, 3);
  LevelStore store(*package_, frame_, layout);
  std::vector<ToroidalBuffer<Texel>> mirror(3, ToroidalBuffer<Texel>(n));
  std::vector<ToroidalBuffer<std::uint8_t>> classes(3, ToroidalBuffer<std::uint8_t>(n));
  std::vector<ToroidalBuffer<NormalQuad>> normals(3, ToroidalBuffer<NormalQuad>(n));
  std::mt19937 random(3);
  std::uniform_int_distribution<int> pick(0, n - 1);
  double x = -3000.0, y = -6000.0;
  for (int frame = 0; frame < 40; ++frame) {
    for (const TexelUpload& upload : store.update(x, y)) {
      for (int j = 0; j < upload.rect.height; ++j) {
        for (int i = 0; i < upload.rect.width; ++i) {
          const auto k = static_cast<std::size_t>(j) * upload.rect.width + i;
          const auto level = static_cast<std::size_t>(upload.level);
          mirror[level].at(upload.rect.sample_x + i, upload.rect.sample_y + j) = upload.texels[k];
          ASSERT_EQ(upload.classes.size(), upload.texels.size());
          ASSERT_EQ(upload.normals.size(), upload.texels.size());
          classes[level].at(upload.rect.sample_x + i, upload.rect.sample_y + j) = upload.classes[k];
          normals[level].at(upload.rect.sample_x + i, upload.rect.sample_y + j) = upload.normals[k];
        }
      }
    }
    for (int level = 0; level < 3; ++level) {
      const Int2 o = store.origin(level);
      for (int k = 0; k < 20; ++k) {
        const std::int64_t vx = o.x + pick(random), vy = o.y + pick(random);
        const Texel expected = store.texel_at(level, vx, vy);
        const Texel got = mirror[static_cast<std::size_t>(level)].at(vx, vy);
        for (std::size_t c = 0; c < 4; ++c) {
          ASSERT_TRUE(got[c] == expected[c] || (std::isnan(got[c]) && std::isnan(expected[c])))
              << "frame " << frame << " level " << level << " vertex " << vx << "," << vy;
        }
        ASSERT_EQ(classes[static_cast<std::size_t>(level)].at(vx, vy), store.class_at(level, vx, vy));
        ASSERT_EQ(normals[static_cast<std::size_t>(level)].at(vx, vy), store.normals_at(level, vx, vy));
      }
    }
    x += 90.0;   // 3.6 finest cells a frame to the north-east
    y += 140.0;
  }
  EXPECT_EQ(store.counters().strips_requested, store.counters().strips_served);
}

TEST_F(LevelStoreTest, ToroidalUpdatesUploadOnlyTheExposedStrips) {
  const int n = 63;
  const ClipmapLayout layout(n, 3);
  LevelStore toroidal(*package_, frame_, layout), full(*package_, frame_, layout);
  double x = 0.0;
  toroidal.update(x, 0.0);
  full.update(x, 0.0, false);
  const auto first = toroidal.counters().texels_uploaded;
  EXPECT_EQ(first, 3u * n * n);
  for (int frame = 0; frame < 30; ++frame) {
    x += 50.0;   // two finest cells a frame
    toroidal.update(x, 0.0);
    full.update(x, 0.0, false);
  }
  const double toroidal_texels = static_cast<double>(toroidal.counters().texels_uploaded - first);
  const double full_texels = static_cast<double>(full.counters().texels_uploaded - first);
  // Level 0 moves 2 columns a frame (2 n texels), level 1 one column every frame or so, ...
  EXPECT_LE(toroidal_texels, 30 * (2.0 + 1.0 + 1.0) * n + 3 * n);
  EXPECT_GT(full_texels / toroidal_texels, 10.0);
}

}  // namespace
}  // namespace littoral::clipmap
