// The plan holds what a scene needs and nothing more.

#include "core/plan.hpp"
#include "core/scene_reader.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace littoral {
namespace {

using ::testing::ElementsAre;

Scene demo_scene() { return read_scene(test::data_dir() / "demo/lanjaron.toml"); }

TEST(PlanTest, DemoBuildsRangeAndVisualWithGeoid) {
  const Plan plan = make_plan(demo_scene());
  for (const char* name : {"geo.scene-frame", "terrain.dem", "terrain.geoid",
                           "render.reference-mesh", "gl.headless-egl", "pass.range",
                           "pass.visual", "output.exr", "output.png", "output.sidecar"}) {
    EXPECT_TRUE(plan.has_subsystem(name)) << name;
  }
  ASSERT_EQ(plan.sensors.size(), 2u);
  EXPECT_EQ(plan.sensors[0].name, "oblique");
  EXPECT_THAT(plan.sensors[1].files,
              ElementsAre("nadir_000000.exr", "nadir_000000_range.png",
                          "nadir_000000_visual.png", "nadir_000000.json"));
  ASSERT_EQ(plan.data.size(), 2u);
  EXPECT_EQ(plan.data[0].path, demo_scene().terrain.dem);
}

TEST(PlanTest, RangeOnlySceneBuildsNoVisualPass) {
  Scene scene = demo_scene();
  scene.output.images = {ImageKind::kRange};
  scene.terrain.vertical_datum = VerticalDatum::kEllipsoid;
  scene.output.sidecar = false;
  const Plan plan = make_plan(scene);
  EXPECT_FALSE(plan.has_subsystem("pass.visual"));
  EXPECT_FALSE(plan.has_subsystem("terrain.geoid"));
  EXPECT_FALSE(plan.has_subsystem("output.sidecar"));
  EXPECT_TRUE(plan.has_subsystem("pass.range"));
  EXPECT_EQ(plan.data.size(), 1u);
  EXPECT_THAT(plan.sensors[0].files, ElementsAre("oblique_000000.exr", "oblique_000000_range.png"));
}

TEST(PlanTest, FrameFileNames) {
  EXPECT_EQ(frame_file_name("nadir", 0, kExrSuffix), "nadir_000000.exr");
  EXPECT_EQ(frame_file_name("a-b_c", 123456, kRangePngSuffix), "a-b_c_123456_range.png");
}

}  // namespace
}  // namespace littoral
