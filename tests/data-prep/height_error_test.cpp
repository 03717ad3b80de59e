// The clipmap levels' height errors that prep records (data-prep/height_error.hpp), against
// closed forms on synthetic pyramids built as prep's COGs are (2 x 2 averages a level).

#include "data-prep/height_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace littoral::prep {
namespace {

struct Pyramid {
  std::vector<std::pair<int, int>> sizes;
  std::vector<std::vector<float>> levels;
  std::vector<std::uint8_t> water;

  // Level 0 from `height(column, row)`; each next level the 2 x 2 averages, down to 8 cells.
  Pyramid(int size, const std::function<double(int, int)>& height) {
    sizes.emplace_back(size, size);
    levels.emplace_back(static_cast<std::size_t>(size) * size);
    for (int r = 0; r < size; ++r)
      for (int c = 0; c < size; ++c)
        levels[0][static_cast<std::size_t>(r) * size + c] = static_cast<float>(height(c, r));
    for (int s = size / 2; s >= 8; s /= 2) {
      const std::vector<float>& fine = levels.back();
      std::vector<float> coarse(static_cast<std::size_t>(s) * s);
      for (int r = 0; r < s; ++r) {
        for (int c = 0; c < s; ++c) {
          const auto at = [&](int dc, int dr) {
            return fine[static_cast<std::size_t>(2 * r + dr) * (2 * s) + 2 * c + dc];
          };
          coarse[static_cast<std::size_t>(r) * s + c] =
              (at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1)) / 4.0f;
        }
      }
      sizes.emplace_back(s, s);
      levels.push_back(std::move(coarse));
    }
  }

  PyramidRows rows() const {
    PyramidRows p;
    p.sizes = sizes;
    p.elevation = [this](int level, int row, std::span<float> out) {
      const std::vector<float>& l = levels[static_cast<std::size_t>(level)];
      std::copy_n(
          l.begin() + static_cast<std::ptrdiff_t>(row) * static_cast<std::ptrdiff_t>(out.size()),
          out.size(), out.begin());
    };
    if (!water.empty()) {
      p.water = [this](int row, std::span<std::uint8_t> out) {
        std::copy_n(water.begin() +
                        static_cast<std::ptrdiff_t>(row) * static_cast<std::ptrdiff_t>(out.size()),
                    out.size(), out.begin());
      };
    }
    return p;
  }
};

TEST(HeightErrorTest, APlaneIsDrawnExactlyByEveryLevelAwayFromTheEdges) {
  const Pyramid plane(1024, [](int c, int r) { return 100.0 + 0.3 * c - 0.2 * r; });
  const auto errors = survey_height_errors(plane.rows(), 2.0, 4, 1).levels;
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].p95_m, 0.0);
  EXPECT_EQ(errors[0].samples, 1024 * 1024);
  for (int l = 1; l < 4; ++l) {
    EXPECT_DOUBLE_EQ(errors[static_cast<std::size_t>(l)].cell_m, 2.0 * (1 << l));
    // Bilinear is exact on a plane; only the cells in the edges' vertex cells, where the
    // vertices clamp to the edge cells (3 % of the samples at level 3), are off.
    EXPECT_LT(errors[static_cast<std::size_t>(l)].p95_m, 1e-4) << "level " << l;
  }
}

TEST(HeightErrorTest, APlanesSlopeIsItsGradientsAngle) {
  // 0.3 m and -0.2 m a 2 m cell: a gradient of sqrt(0.13) / 2.
  const Pyramid plane(128, [](int c, int r) { return 100.0 + 0.3 * c - 0.2 * r; });
  EXPECT_NEAR(survey_height_errors(plane.rows(), 2.0, 2, 1).median_slope_deg,
              std::atan(std::sqrt(0.13) / 2.0) * 180.0 / std::numbers::pi, 1e-4);
  EXPECT_NEAR(survey_height_errors(Pyramid(64, [](int, int) { return 7.0; }).rows(), 25.0, 2, 3)
                  .median_slope_deg,
              0.0, 1e-9);
}

TEST(HeightErrorTest, ACheckerboardAveragesAwayToItsAmplitude) {
  // +-A about 5 m on alternate cells: every 2 x 2 average is 5 m, so every coarser level draws
  // a flat 5 m and misses each cell by exactly A.
  const double amplitude = 0.75;
  const Pyramid board(
      256, [&](int c, int r) { return 5.0 + ((c + r) % 2 == 0 ? amplitude : -amplitude); });
  const auto errors = survey_height_errors(board.rows(), 1.0, 4, 1).levels;
  for (int l = 1; l < 4; ++l) {
    EXPECT_NEAR(errors[static_cast<std::size_t>(l)].p95_m, amplitude, 1e-6) << "level " << l;
    EXPECT_NEAR(errors[static_cast<std::size_t>(l)].rms_m, amplitude, 1e-6) << "level " << l;
    EXPECT_NEAR(errors[static_cast<std::size_t>(l)].max_m, amplitude, 1e-6) << "level " << l;
  }
}

TEST(HeightErrorTest, ASineBetweenVerticesIsOffByItsSagitta) {
  // h = A sin(2 pi c / 64) along the columns: level 1's vertices every 2 cells take the 2-cell
  // averages, and between them the chord misses the curve by at most the sagitta. The level
  // whose vertices are 32 cells apart (level 5: half a wavelength) sees almost nothing of it.
  const double amplitude = 10.0;
  const Pyramid sine(
      512, [&](int c, int) { return amplitude * std::sin(2.0 * std::numbers::pi * c / 64.0); });
  const auto errors = survey_height_errors(sine.rows(), 1.0, 6, 1).levels;
  const double k = 2.0 * std::numbers::pi / 64.0;
  // The average of s = 2^l cells keeps sin(k s / 2) / (s sin(k / 2)) of the amplitude; a chord
  // between points s apart misses the curve by at most A (1 - cos(k s / 2)), and the surface
  // takes two such chords (texels to vertices, vertices to cells).
  for (int l = 1; l <= 3; ++l) {
    const double s = 1 << l;
    const double kept = std::sin(k * s / 2.0) / (s * std::sin(k / 2.0));
    const double bound = amplitude * ((1.0 - kept) + 2.0 * (1.0 - std::cos(k * s / 2.0)));
    EXPECT_LT(errors[static_cast<std::size_t>(l)].p95_m, bound) << "level " << l;
    EXPECT_GT(errors[static_cast<std::size_t>(l)].p95_m, 0.1 * bound) << "level " << l;
  }
  for (std::size_t l = 2; l < errors.size(); ++l)
    EXPECT_GT(errors[l].p95_m, errors[l - 1].p95_m) << "level " << l;
  EXPECT_GT(errors[5].rms_m, 0.5 * amplitude);
}

TEST(HeightErrorTest, WaterAndNoDataAreLeftOutAndStridesThinTheSamples) {
  Pyramid board(256, [](int c, int r) { return (c + r) % 2 == 0 ? 1.0 : -1.0; });
  board.water.assign(256 * 256, package::kWaterLand);
  for (int r = 0; r < 256; ++r)
    for (int c = 128; c < 256; ++c)
      board.water[static_cast<std::size_t>(r) * 256 + c] = package::kWaterWater;
  board.levels[0][0] = std::nanf("");
  const auto errors = survey_height_errors(board.rows(), 1.0, 3, 1).levels;
  EXPECT_EQ(errors[0].samples, 256 * 128 - 1);
  const auto thinned = survey_height_errors(board.rows(), 1.0, 3, 4).levels;
  EXPECT_EQ(thinned[0].samples, 64 * 32);
  EXPECT_NEAR(thinned[2].p95_m, 1.0, 1e-6);
}

TEST(HeightErrorTest, TheStrideKeepsTheSamplesWithinTheirCount) {
  EXPECT_EQ(sample_stride(1000, 1000, 1 << 20), 1);
  EXPECT_EQ(sample_stride(2048, 2048, 1 << 20), 2);
  EXPECT_EQ(sample_stride(3000, 3000, 1 << 20), 3);
  EXPECT_EQ(height_error_levels(1, 1), 1);
  EXPECT_EQ(height_error_levels(745, 474), 11);  // 2^10 = 1024 cells >= 745
}

TEST(HeightErrorTest, EachTileHasTheErrorsOfItsOwnCells) {
  // A plain at 10 m in the west half, a checkerboard of +-A about 10 m in the east: 2 x 2 tiles
  // see the plain's zero in the west and A in the east at every coarser level; the whole
  // level's p95 is A.
  const double amplitude = 0.5;
  const Pyramid half(256, [&](int c, int r) {
    return c < 128 ? 10.0 : 10.0 + ((c + r) % 2 == 0 ? amplitude : -amplitude);
  });
  const HeightErrorSurvey survey = survey_height_errors(half.rows(), 1.0, 3, 1, 2);
  ASSERT_EQ(survey.tile_columns, 2);
  ASSERT_EQ(survey.tile_rows, 2);
  const package::LevelHeightError& e = survey.levels[2];
  ASSERT_EQ(e.tile_p95_m.size(), 4u);
  EXPECT_NEAR(e.p95_m, amplitude, 1e-6);
  for (const int row : {0, 1}) {
    EXPECT_LT(e.tile_max_m[static_cast<std::size_t>(2 * row)], 1e-6) << "row " << row;
    EXPECT_NEAR(e.tile_p95_m[static_cast<std::size_t>(2 * row + 1)], amplitude, 1e-6)
        << "row " << row;
    EXPECT_NEAR(e.tile_max_m[static_cast<std::size_t>(2 * row + 1)], amplitude, 1e-6)
        << "row " << row;
  }
  // Level 0 is exact everywhere; more tiles than cells a side are as many as the cells.
  for (const double t : survey.levels[0].tile_max_m) EXPECT_EQ(t, 0.0);
  EXPECT_EQ(survey_height_errors(Pyramid(8, [](int, int) { return 1.0; }).rows(), 1.0, 1, 1, 16)
                .tile_columns,
            8);
}

TEST(HeightErrorTest, ATileWithoutLandHasNoError) {
  // Water over the northern half: the northern tiles hold no sample (NaN), the southern do.
  Pyramid sea(64, [](int c, int r) { return 5.0 + ((c + r) % 2 == 0 ? 0.25 : -0.25); });
  sea.water.assign(64 * 64, package::kWaterLand);
  std::fill_n(sea.water.begin(), 32 * 64, package::kWaterWater);
  const HeightErrorSurvey survey = survey_height_errors(sea.rows(), 1.0, 2, 1, 2);
  const package::LevelHeightError& e = survey.levels[1];
  EXPECT_TRUE(std::isnan(e.tile_p95_m[0]) && std::isnan(e.tile_max_m[1]));
  EXPECT_NEAR(e.tile_p95_m[2], 0.25, 1e-6);
  EXPECT_NEAR(e.tile_max_m[3], 0.25, 1e-6);
}

}  // namespace
}  // namespace littoral::prep
