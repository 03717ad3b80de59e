// The range-error prediction and budget (clipmap/range_error.hpp): which level draws a point,
// the p95 over the sight lines of e_l / sin g, and the coarsest finest-level within a budget.

#include "clipmap/range_error.hpp"

#include "core/check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace littoral::clipmap {
namespace {

LandErrorModel model(std::vector<double> errors) {
  LandErrorModel m;
  m.n = 255;
  m.cell_m = 1.0;
  m.height_error_m = std::move(errors);
  return m;
}

TEST(RangeErrorTest, APointIsDrawnByTheFinestLevelWhoseSquareHoldsIt) {
  const LandErrorModel m = model({0.0, 0.1, 0.2, 0.4});
  const glm::dvec2 c{1000.0, -500.0};
  // Level l holds Chebyshev distances up to 126 of its cells (n = 255): 126, 252, 504 m.
  EXPECT_EQ(drawing_level(c + glm::dvec2{100.0, -90.0}, c, 0, 3, m), 0);
  EXPECT_EQ(drawing_level(c + glm::dvec2{-20.0, 200.0}, c, 0, 3, m), 1);
  EXPECT_EQ(drawing_level(c + glm::dvec2{300.0, 0.0}, c, 0, 3, m), 2);
  EXPECT_EQ(drawing_level(c + glm::dvec2{5000.0, 0.0}, c, 0, 3, m), 3);  // beyond: the coarsest
  EXPECT_EQ(drawing_level(c + glm::dvec2{100.0, 0.0}, c, 2, 3, m), 2);   // finer levels not drawn
}

TEST(RangeErrorTest, TheErrorIsTheLevelsHeightErrorOverTheSineOfTheGrazingAngle) {
  const LandErrorModel m = model({0.0, 0.3, 0.8});
  const glm::dvec2 c{0.0, 0.0};
  const std::vector<SightPoint> nadir(10, SightPoint{{50.0, 0.0}, 1.0});
  EXPECT_DOUBLE_EQ(predicted_range_error_m(nadir, c, 0, 2, m), 0.0);
  EXPECT_DOUBLE_EQ(predicted_range_error_m(nadir, c, 1, 2, m), 0.3);
  const std::vector<SightPoint> grazing(10, SightPoint{{50.0, 0.0}, 0.25});
  EXPECT_DOUBLE_EQ(predicted_range_error_m(grazing, c, 2, 2, m), 3.2);
  // A level beyond the recorded ones takes the last one's error.
  EXPECT_DOUBLE_EQ(model({0.0, 0.3}).error_m(5), 0.3);
  EXPECT_TRUE(std::isnan(predicted_range_error_m({}, c, 0, 2, m)));
}

TEST(RangeErrorTest, TheLandsSlopeSteepensTheGrazingAngleAndLinesOffTheDataAreLeftOut) {
  LandErrorModel m = model({0.0, 1.0});
  m.slope_rad = 30.0 * std::numbers::pi / 180.0;
  m.data_min = {-100.0, -100.0};
  m.data_max = {100.0, 100.0};
  const glm::dvec2 c{0.0, 0.0};
  // 30 degrees below the horizontal on a 30 degree slope: 60 degrees; 80 degrees: 90.
  EXPECT_NEAR(predicted_range_error_m(std::vector<SightPoint>(4, {{10.0, 0.0}, 0.5}), c, 1, 1, m),
              1.0 / std::sin(std::numbers::pi / 3.0), 1e-12);
  EXPECT_NEAR(
      predicted_range_error_m(
          std::vector<SightPoint>(4, {{10.0, 0.0}, std::sin(80.0 * std::numbers::pi / 180.0)}), c,
          1, 1, m),
      1.0, 1e-12);
  // Beyond the data a line meets no land: left out, and with none on it, no prediction.
  std::vector<SightPoint> sight(4, {{10.0, 0.0}, 1.0});
  sight.push_back({{500.0, 0.0}, 0.01});
  EXPECT_DOUBLE_EQ(predicted_range_error_m(sight, c, 1, 1, m), 1.0);
  EXPECT_TRUE(std::isnan(
      predicted_range_error_m(std::vector<SightPoint>(3, {{500.0, 0.0}, 1.0}), c, 1, 1, m)));
  EXPECT_EQ(coarsest_first_within(5.0, std::vector<SightPoint>(3, {{500.0, 0.0}, 1.0}), c, 0, 1, m),
            0);
}

TEST(RangeErrorTest, ThePredictionIsTheNinetyFifthPercentileOfTheSightLines) {
  const LandErrorModel m = model({0.0, 1.0});
  const glm::dvec2 c{0.0, 0.0};
  // 100 lines through level 1 (1 m of height error), 94 at 1 (1 m of range), 6 at 0.1 (10 m).
  std::vector<SightPoint> sight(94, SightPoint{{200.0, 0.0}, 1.0});
  sight.insert(sight.end(), 6, SightPoint{{200.0, 0.0}, 0.1});
  EXPECT_DOUBLE_EQ(predicted_range_error_m(sight, c, 1, 1, m), 10.0);
  sight.pop_back();
  sight.push_back({{200.0, 0.0}, 1.0});  // 5 of 100 over: the 95th is 1 m
  EXPECT_DOUBLE_EQ(predicted_range_error_m(sight, c, 1, 1, m), 1.0);
}

TEST(RangeErrorTest, TheBudgetDropsFinerLevelsWhileThePredictionStaysWithinIt) {
  const LandErrorModel m = model({0.0, 0.3, 0.8, 2.0});
  const glm::dvec2 c{0.0, 0.0};
  const std::vector<SightPoint> nadir(9, SightPoint{{10.0, 10.0}, 1.0});
  EXPECT_EQ(coarsest_first_within(0.5, nadir, c, 0, 3, m), 1);
  EXPECT_EQ(coarsest_first_within(1.0, nadir, c, 0, 3, m), 2);
  EXPECT_EQ(coarsest_first_within(5.0, nadir, c, 0, 3, m), 3);
  EXPECT_EQ(coarsest_first_within(0.1, nadir, c, 0, 3, m), 0);
  // At 30 degrees grazing (sin 0.5) the same heights are twice the range.
  const std::vector<SightPoint> oblique(9, SightPoint{{10.0, 10.0}, 0.5});
  EXPECT_EQ(coarsest_first_within(0.5, oblique, c, 0, 3, m), 0);
  EXPECT_EQ(coarsest_first_within(1.0, oblique, c, 0, 3, m), 1);
  // Never finer than the other rules' level; without sight lines or height errors, that level.
  EXPECT_EQ(coarsest_first_within(0.1, nadir, c, 2, 3, m), 2);
  EXPECT_EQ(coarsest_first_within(5.0, {}, c, 1, 3, m), 1);
  EXPECT_EQ(coarsest_first_within(5.0, nadir, c, 0, 3, model({})), 0);
}

TEST(RangeErrorTest, TheBudgetTakesEachLevelsLargestErrorThePredictionItsP95) {
  // A cliff in flat land: level 1's p95 is small, its largest the cliff's.
  LandErrorModel m = model({0.0, 0.1, 0.3});
  m.height_error_max_m = {0.0, 12.0, 25.0};
  const glm::dvec2 c{0.0, 0.0};
  const std::vector<SightPoint> nadir(9, SightPoint{{10.0, 10.0}, 1.0});
  EXPECT_EQ(coarsest_first_within(0.5, nadir, c, 0, 2, m), 0);
  EXPECT_EQ(coarsest_first_within(15.0, nadir, c, 0, 2, m), 1);
  EXPECT_DOUBLE_EQ(predicted_range_error_m(nadir, c, 1, 2, m), 0.1);
  EXPECT_DOUBLE_EQ(predicted_range_error_m(nadir, c, 1, 2, m, true), 12.0);
}

TEST(RangeErrorTest, PointsOutsideTheDroppedLevelsAreUnaffectedByTheDrop) {
  // Far points already drawn by level 3 keep its error whatever the finest level: a budget that
  // they exceed drops nothing (the prediction cannot get within it).
  const LandErrorModel m = model({0.0, 0.3, 0.8, 2.0});
  const glm::dvec2 c{0.0, 0.0};
  std::vector<SightPoint> sight(9, SightPoint{{10.0, 0.0}, 1.0});
  sight.insert(sight.end(), 9, SightPoint{{900.0, 0.0}, 1.0});
  EXPECT_DOUBLE_EQ(predicted_range_error_m(sight, c, 0, 3, m), 2.0);
  EXPECT_EQ(coarsest_first_within(1.0, sight, c, 0, 3, m), 0);
  EXPECT_EQ(coarsest_first_within(2.0, sight, c, 0, 3, m), 3);
}

TEST(RangeErrorTest, TheBudgetTakesTheLargestErrorOfTheTilesASightLineMeets) {
  // 400 m x 400 m of data in 4 x 4 tiles of 100 m: a plain (largest 0.1 m at level 1) but for
  // the north-east tile's cliff (9 m). The whole level: p95 2 m, largest 9 m.
  LandErrorModel m = model({0.0, 2.0});
  m.height_error_max_m = {0.0, 9.0};
  m.data_min = {0.0, 0.0};
  m.data_max = {400.0, 400.0};
  m.tile_columns = m.tile_rows = 4;
  std::vector<double> largest(16, 0.1);
  largest[3] = 9.0;  // row 0 (north), column 3 (east)
  m.tile_error_max_m = {std::vector<double>(16, 0.0), largest};
  const glm::dvec2 c{200.0, 200.0};
  // The largest of a line's tile and the eight around it: next to the cliff's tile, the cliff's.
  EXPECT_DOUBLE_EQ(m.error_m(1, true, {350.0, 350.0}), 9.0);
  EXPECT_DOUBLE_EQ(m.error_m(1, true, {250.0, 250.0}), 9.0);
  EXPECT_DOUBLE_EQ(m.error_m(1, true, {50.0, 50.0}), 0.1);
  EXPECT_DOUBLE_EQ(m.error_m(1, true, {150.0, 350.0}), 0.1);
  // The p95 stays the level's own (range_error.hpp); tiles without samples give the level's.
  EXPECT_DOUBLE_EQ(m.error_m(1, false, {50.0, 50.0}), 2.0);
  for (const int t : {0, 1, 4, 5})
    m.tile_error_max_m[1][static_cast<std::size_t>(t)] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(m.error_m(1, true, {50.0, 350.0}), 9.0);
  m.tile_error_max_m[1] = {9.0};  // a list not of the grid's 16 tiles is refused, not read past
  EXPECT_THROW(m.error_m(1, true, {50.0, 50.0}), ContractError);
  m.tile_error_max_m[1] = largest;
  // Lines over the plain: the budget drops level 0 there, not near the cliff.
  const std::vector<SightPoint> plain(9, SightPoint{{50.0, 50.0}, 1.0});
  const std::vector<SightPoint> cliff(9, SightPoint{{250.0, 250.0}, 1.0});
  EXPECT_DOUBLE_EQ(predicted_range_error_m(plain, c, 1, 1, m, true), 0.1);
  EXPECT_DOUBLE_EQ(predicted_range_error_m(plain, c, 1, 1, m), 2.0);
  EXPECT_EQ(coarsest_first_within(0.5, plain, c, 0, 1, m), 1);
  EXPECT_EQ(coarsest_first_within(0.5, cliff, c, 0, 1, m), 0);
  // Without tiles, the whole level's: the plain keeps level 0 too.
  m.tile_columns = m.tile_rows = 0;
  EXPECT_EQ(coarsest_first_within(0.5, plain, c, 0, 1, m), 0);
}

}  // namespace
}  // namespace littoral::clipmap
