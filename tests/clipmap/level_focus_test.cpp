// Where the levels are centred (clipmap/level_focus.hpp): on the viewer for nadir and wide
// oblique fields, on the footprint for a narrow field looking far, and a level set so centred
// on a real package (the Lanjarón DTM) takes its level decision from the footprint's range.

#include "clipmap/level_focus.hpp"
#include "clipmap/level_set.hpp"
#include "data-prep/prep_fixtures.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace littoral::clipmap {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

geo::SensorPose pose_at(glm::dvec3 position, double heading_deg, double pitch_deg) {
  geo::SensorPose pose;
  pose.position_enu = position;
  pose.camera_to_enu = geo::camera_axes_in_level_frame({heading_deg, pitch_deg, 0.0});
  return pose;
}

SurfaceUp plane(double up_m) {
  return [up_m](double, double) { return up_m; };
}

geo::PinholeIntrinsics camera(int width, int height, double fov_deg) {
  geo::PinholeIntrinsics intrinsics;
  intrinsics.width_px = width;
  intrinsics.height_px = height;
  intrinsics.fov_x_deg = fov_deg;
  return intrinsics;
}

TEST(LevelFocusTest, NadirViewsStayOnTheViewer) {
  for (const double fov : {1.0, 20.0, 60.0}) {
    const LevelFocus f =
        level_focus(camera(64, 64, fov), pose_at({120.0, -40.0, 900.0}, 30.0, -90.0), plane(100.0),
                    3.0e4, 50.0);
    EXPECT_FALSE(f.on_footprint) << fov;
    EXPECT_NEAR(f.gain, 1.0, 1e-9) << fov;
    EXPECT_DOUBLE_EQ(f.centre_enu.x, 120.0);
    EXPECT_DOUBLE_EQ(f.centre_enu.y, -40.0);
    EXPECT_DOUBLE_EQ(f.centre_enu.z, 100.0);
    EXPECT_DOUBLE_EQ(f.range_m, 800.0);
  }
}

// The wide fields the viewer-centred levels suit: 60 degrees over 320 x 240 at the bench's
// low, cruise and high views.
TEST(LevelFocusTest, WideObliqueViewsStayOnTheViewer) {
  for (const auto& [height, pitch] : {std::pair{150.0, -8.0}, {1000.0, -20.0}, {5000.0, -60.0}}) {
    const LevelFocus f = level_focus(
        camera(320, 240, 60.0), pose_at({0.0, 0.0, height}, 0.0, pitch), plane(0.0), 3.0e4, 50.0);
    EXPECT_FALSE(f.on_footprint) << height;
    EXPECT_LT(f.gain, kFocusMinGain) << height;
    EXPECT_DOUBLE_EQ(f.range_m, height);
  }
}

// A ladar looking down a valley: the ground under it is 1,200 m higher than the slopes it sees;
// the axis marched over the terrain finds them, 2.5 times further than a plane at the ground
// under the sensor would.
TEST(LevelFocusTest, TheAxisIsMarchedOverTheTerrain) {
  // A shelf at 1,900 m to 2 km east of the sensor, then the valley floor at 700 m.
  const SurfaceUp valley = [](double x, double) { return x < 2000.0 ? 1900.0 : 700.0; };
  const double depression = 9.0, height = 2300.0;
  const LevelFocus f = level_focus(
      camera(128, 128, 8.0), pose_at({0.0, 0.0, height}, 90.0, -depression), valley, 2.0e4, 100.0);
  ASSERT_TRUE(f.on_footprint);
  const double hit = (height - 700.0) / std::tan(depression * kDeg);  // 10.1 km
  EXPECT_NEAR(f.centre_enu.z, 700.0, 0.01);
  EXPECT_LT(std::abs(f.centre_enu.x - hit), 0.15 * hit);
  EXPECT_GT(f.centre_enu.x, 2.5 * (height - 1900.0) / std::tan(depression * kDeg));
}

TEST(LevelFocusTest, TheSightLinesAreAlsoMarchedToTheTerrain) {
  // Looking east 20 degrees down from 1 km over a plain at 0 m, with a 300 m ridge 1.5 to 2 km
  // east on the view's left (north of y = 50 m): the axis meets the plain, so every ray meets
  // the plane through its hit where it would meet the plain, while the rays marched to the
  // terrain stop on the ridge where they cross it.
  const SurfaceUp ridge = [](double x, double y) {
    return x > 1500.0 && x < 2000.0 && y > 50.0 ? 300.0 : 0.0;
  };
  const geo::SensorPose pose = pose_at({0.0, 0.0, 1000.0}, 90.0, -20.0);
  const Sight sight = sensor_sight(camera(64, 64, 40.0), pose, ridge, 3.0e4, 5.0);
  const std::vector<SightHit> marched =
      terrain_sight(camera(64, 64, 40.0), pose, ridge, 3.0e4, 5.0);
  ASSERT_TRUE(sight.axis);
  EXPECT_NEAR(sight.axis_hit_enu.z, 0.0, 1e-2);
  ASSERT_GT(sight.hits.size(), 60u);  // the top row looks along the horizon: no hit
  ASSERT_EQ(marched.size(), sight.hits.size());
  int on_ridge = 0;
  for (std::size_t k = 0; k < sight.hits.size(); ++k) {
    const SightHit& flat = sight.hits[k];
    const SightHit& terrain = marched[k];
    EXPECT_EQ(terrain.sin_grazing, flat.sin_grazing);
    EXPECT_NEAR(glm::length(terrain.point_enu - pose.position_enu), terrain.range_m, 1e-9);
    if (terrain.point_enu.z > 0.01) {  // on the ridge's top or its western face
      ++on_ridge;
      EXPECT_LT(terrain.range_m, flat.range_m);
      EXPECT_LE(terrain.point_enu.z, 300.01);
      EXPECT_GT(terrain.point_enu.x, 1499.99);
      EXPECT_LT(terrain.point_enu.x, 2000.01);
      EXPECT_GT(terrain.point_enu.y, 49.99);
    } else {  // on the plain, as on the plane
      EXPECT_NEAR(terrain.range_m, flat.range_m, 0.01);
    }
  }
  EXPECT_GT(on_ridge, 0);
  EXPECT_LT(on_ridge, static_cast<int>(sight.hits.size()));
}

// A 128 x 128, 8 degree ladar looking 15 degrees down from 5 km: the levels move to its
// footprint, near where its axis meets the ground, and the level decision's range is the
// footprint's.
TEST(LevelFocusTest, ANarrowFieldLookingFarCentresOnItsFootprint) {
  const double range = 5000.0, depression = 15.0;
  const double height = range * std::sin(depression * kDeg);
  const glm::dvec3 axis_hit{range * std::cos(depression * kDeg), 0.0, 0.0};  // looking east
  const LevelFocus f =
      level_focus(camera(128, 128, 8.0), pose_at({0.0, 0.0, height}, 90.0, -depression), plane(0.0),
                  3.0e4, 50.0);
  ASSERT_TRUE(f.on_footprint);
  EXPECT_GT(f.gain, 3.0);
  // The footprint runs from 3.9 to 6.5 km east: its worst ratio is least a little short of the
  // axis's hit (the near edge's range is the shorter).
  EXPECT_NEAR(f.centre_enu.y, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(f.centre_enu.z, 0.0);
  EXPECT_LT(std::abs(f.centre_enu.x - axis_hit.x), 0.15 * range);
  EXPECT_NEAR(f.range_m, glm::length(f.centre_enu - glm::dvec3{0.0, 0.0, height}), 1e-6);
  EXPECT_NEAR(f.range_m, range, 0.15 * range);
}

// A field of almost one ray: every sample meets the ground at the axis's hit, so the centre
// is that hit and its range the slant range H / sin(depression).
TEST(LevelFocusTest, AOneRayFieldCentresOnTheAxisHit) {
  const double height = 800.0, depression = 30.0;
  const LevelFocus f =
      level_focus(camera(1, 1, 0.001), pose_at({10.0, 20.0, height + 50.0}, 0.0, -depression),
                  plane(50.0), 3.0e4, 50.0);
  ASSERT_TRUE(f.on_footprint);
  EXPECT_NEAR(f.centre_enu.x, 10.0, 1e-6);
  EXPECT_NEAR(f.centre_enu.y, 20.0 + height / std::tan(depression * kDeg), 1.0);
  EXPECT_NEAR(f.range_m, height / std::sin(depression * kDeg), 1.0);
}

// The ladar above widening its field (a zoom): the gain falls through 2 near 15 degrees. Levels
// already on the footprint stay there down to a gain of 1.5, so a gain that wanders about 2
// does not move them back and forth.
TEST(LevelFocusTest, LevelsOnTheFootprintStayThereUntilTheGainFallsBelowTheKeepThreshold) {
  const double range = 5000.0, depression = 15.0;
  const double height = range * std::sin(depression * kDeg);
  const auto focus = [&](double fov, bool was_on_footprint) {
    return level_focus(camera(128, 128, fov), pose_at({0.0, 0.0, height}, 90.0, -depression), plane(0.0), 3.0e4,
                       50.0, was_on_footprint);
  };
  for (const bool was : {false, true}) {
    const LevelFocus narrow = focus(12.0, was), between = focus(16.0, was), wide = focus(22.0, was);
    EXPECT_GT(narrow.gain, kFocusMinGain);
    EXPECT_TRUE(narrow.on_footprint) << was;
    EXPECT_GT(between.gain, kFocusKeepGain);
    EXPECT_LT(between.gain, kFocusMinGain);
    EXPECT_EQ(between.on_footprint, was) << "between the thresholds the levels stay where they were";
    EXPECT_LT(wide.gain, kFocusKeepGain);
    EXPECT_FALSE(wide.on_footprint) << was;
    EXPECT_DOUBLE_EQ(wide.range_m, height);
  }
  // On the footprint, the centre is the same whichever threshold let it be there.
  EXPECT_EQ(focus(12.0, true).centre_enu, focus(12.0, false).centre_enu);
}

TEST(LevelFocusTest, LookingAboveTheHorizonOrBeyondReachStaysOnTheViewer) {
  EXPECT_FALSE(level_focus(camera(128, 128, 8.0), pose_at({0.0, 0.0, 300.0}, 0.0, 5.0), plane(0.0),
                           3.0e4, 50.0)
                   .on_footprint);
  // The axis meets the ground 5.8 km away, past a 2 km reach.
  EXPECT_FALSE(level_focus(camera(128, 128, 8.0), pose_at({0.0, 0.0, 1500.0}, 0.0, -15.0),
                           plane(0.0), 2000.0, 50.0)
                   .on_footprint);
}

class LevelSetFocusTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto options = prep::test::options_for("clipmap_focus", {prep::test::lanjaron_dem()},
                                           prep::test::lanjaron_anchor());
    prep::test::run_quietly(options);
    package_ = new package::TerrainPackage(package::TerrainPackage::open(options.out.string()));
  }
  static void TearDownTestSuite() { delete package_; }
  static package::TerrainPackage* package_;
  const geo::SceneFrame frame_{prep::test::lanjaron_anchor()};
};
package::TerrainPackage* LevelSetFocusTest::package_ = nullptr;

// The same level set updated on the viewer and on a footprint 5 km away: the layout follows the
// centre, and the finest level drawn is the one whose cells are half a pixel at the range given
// (cells of 25 m: half a pixel at 5 km, 2.7 m, keeps the finest; at 150 km, 82 m, drops the
// 25 m and 50 m levels).
TEST_F(LevelSetFocusTest, TheLevelDecisionTakesTheFootprintsRange) {
  LevelSetOptions options;
  options.n = 63;
  options.land_levels = 6;
  LevelSet set(*package_, frame_, options);
  const double pixel = 8.0 * kDeg / 128.0;
  const LevelSetUpdate& near = set.update_on_footprint(1000.0, 2000.0, 5000.0, pixel);
  EXPECT_TRUE(near.on_footprint);
  EXPECT_EQ(near.centre_map, glm::dvec2(1000.0, 2000.0));
  EXPECT_EQ(near.first, 0);
  EXPECT_EQ(near.land_first, 0);
  const LevelSetUpdate& far = set.update_on_footprint(1000.0, 2000.0, 1.5e5, pixel);
  EXPECT_EQ(far.first, 2);
  const double ground = set.surface_height_m(-500.0, 0.0);
  EXPECT_GT(ground, 0.0);
  const LevelSetUpdate& viewer = set.update(-500.0, 0.0, ground + 5000.0, pixel);
  EXPECT_FALSE(viewer.on_footprint);
  EXPECT_EQ(viewer.centre_map, glm::dvec2(-500.0, 0.0));
  EXPECT_EQ(viewer.first, 0);
}

// The range-error budget on the Lanjarón DTM (prep records each level's height error): a
// nadir view's sight lines around the centre, each at the level the set draws there. Without a
// budget the prediction is that level's p95 height error; a budget above a coarser level's
// largest error drops the finer ones, and one below the next level's keeps them.
TEST_F(LevelSetFocusTest, TheRangeErrorBudgetDropsFinerLevelsWhileThePredictionStaysWithinIt) {
  const std::vector<package::LevelHeightError>& errors = package_->manifest().height_errors;
  ASSERT_GE(errors.size(), 6u);
  EXPECT_EQ(errors[0].p95_m, 0.0);
  for (std::size_t l = 2; l < 6; ++l) {
    EXPECT_GT(errors[l].p95_m, errors[l - 1].p95_m) << "level " << l;
    EXPECT_GE(errors[l].max_m, errors[l].p95_m) << "level " << l;
  }
  std::vector<SightPoint> sight;
  for (int j = -4; j <= 4; ++j)
    for (int i = -4; i <= 4; ++i) sight.push_back({{1000.0 + 50.0 * i, 2000.0 + 50.0 * j}, 1.0});
  LevelSetOptions options;
  options.n = 63;
  options.land_levels = 6;
  LevelSet set(*package_, frame_, options);
  const double pixel = 8.0 * kDeg / 128.0;
  const LevelSetUpdate& unbudgeted = set.update_on_footprint(1000.0, 2000.0, 5000.0, pixel, sight);
  EXPECT_EQ(unbudgeted.land_first, 0);
  EXPECT_EQ(unbudgeted.land_by_budget, 0);
  EXPECT_DOUBLE_EQ(unbudgeted.range_error_m, 0.0);  // level 0 is the package's own surface
  EXPECT_TRUE(std::isnan(set.update_on_footprint(1000.0, 2000.0, 5000.0, pixel).range_error_m));

  // The budget between what levels 2 and 3 would cost where the lines meet the land: the
  // largest errors of the tiles around them for the budget, each level's own p95 for the
  // prediction (range_error.hpp).
  const LandErrorModel& model = set.land_errors();
  ASSERT_EQ(model.tile_columns, 8);
  const glm::dvec2 centre{1000.0, 2000.0};
  const auto largest = [&](int level) {
    return predicted_range_error_m(sight, centre, level, 5, model, true);
  };
  ASSERT_LE(largest(1), largest(2));
  ASSERT_LT(largest(2), largest(3));
  EXPECT_LT(largest(2), errors[2].max_m) << "the lines' tiles hold less than the package's worst";
  options.range_error_m = 0.5 * (largest(2) + largest(3));
  LevelSet budgeted(*package_, frame_, options);
  const LevelSetUpdate& u = budgeted.update_on_footprint(1000.0, 2000.0, 5000.0, pixel, sight);
  EXPECT_EQ(u.land_first, 2);
  EXPECT_EQ(u.land_by_budget, 2);
  EXPECT_DOUBLE_EQ(u.range_error_m, predicted_range_error_m(sight, centre, 2, 5, model));
  // Lines 10 degrees below the horizontal meet the land at 10 degrees plus its median slope:
  // the same heights are 1 / sin of that in range, and the coarsest level whose largest error
  // so grown is within the budget is drawn.
  const double slope = package_->manifest().height_error_slope_deg;
  EXPECT_GT(slope, 10.0);  // the Sierra Nevada's flank
  EXPECT_LT(slope, 40.0);
  const double stretch = 1.0 / std::sin((10.0 + slope) * kDeg);
  int expected = 0;
  while (expected + 1 < 6 && stretch * largest(expected + 1) <= options.range_error_m) ++expected;
  const double nadir_p95 = predicted_range_error_m(sight, centre, expected, 5, model);
  for (SightPoint& s : sight) s.sin_grazing = std::sin(10.0 * kDeg);
  const LevelSetUpdate& oblique = budgeted.update_on_footprint(1000.0, 2000.0, 5000.0, pixel, sight);
  EXPECT_EQ(oblique.land_first, expected);
  EXPECT_LT(oblique.land_first, 2);
  EXPECT_NEAR(oblique.range_error_m, stretch * nadir_p95, 1e-9);
  // Lines that all leave the package's data are not predicted.
  for (SightPoint& s : sight) s.map_m += glm::dvec2{1e6, 0.0};
  EXPECT_TRUE(std::isnan(budgeted.update_on_footprint(1000.0, 2000.0, 5000.0, pixel, sight).range_error_m));
}

}  // namespace
}  // namespace littoral::clipmap
