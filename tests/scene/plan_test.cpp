// The plan holds what a scene needs and nothing more.

#include "core/error.hpp"
#include "scene/plan.hpp"
#include "scene/scene_reader.hpp"
#include "scene/terrain_cache.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace littoral {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

Scene demo_scene() { return read_scene(test::data_dir() / "demo/lanjaron.toml"); }

TEST(PlanTest, DemoBuildsRangeAndVisualWithGeoidThroughTheClipmap) {
  const Plan plan = make_plan(demo_scene());
  for (const char* name : {"geo.scene-frame", "terrain.dem", "terrain.geoid",
                           "terrain.package-cache", "render.clipmap", "gl.headless-egl",
                           "pass.range", "pass.visual", "output.exr", "output.png",
                           "output.sidecar"}) {
    EXPECT_TRUE(plan.has_subsystem(name)) << name;
  }
  EXPECT_FALSE(plan.has_subsystem("render.reference-mesh"));
  EXPECT_EQ(plan.subsystem("output.exr"), "float32 channels per image, zip compression");
  EXPECT_EQ(plan.subsystem("output.png"), "previews at zlib level 1");
  ASSERT_EQ(plan.sensors.size(), 3u);
  EXPECT_EQ(plan.sensors[0].name, "oblique");
  EXPECT_FALSE(plan.sensors[0].ladar);
  EXPECT_TRUE(plan.sensors[2].ladar);
  EXPECT_TRUE(plan.has_subsystem("pass.ladar"));
  EXPECT_THAT(plan.sensors[2].files,
              ElementsAre("ladar_000000.exr", "ladar_000000_range.png", "ladar_000000_visual.png",
                          "ladar_000000_ladar_range.png", "ladar_000000_ladar_intensity.png",
                          "ladar_000000.json"));
  EXPECT_THAT(plan.sensors[1].files,
              ElementsAre("nadir_000000.exr", "nadir_000000_range.png",
                          "nadir_000000_visual.png", "nadir_000000.json"));
  ASSERT_EQ(plan.terrain.data.size(), 4u);  // DEM, geoid, land cover, the package prepared from them
  EXPECT_EQ(plan.terrain.data[0].path, demo_scene().terrain.dem);
  EXPECT_EQ(plan.terrain.data[2].path, *demo_scene().terrain.lcc);
  EXPECT_EQ(plan.terrain.data[3].path, prepared_package_dir(demo_scene()).string());
  EXPECT_TRUE(plan.has_subsystem("lcc.classes"));
  EXPECT_THAT(plan.subsystem("lcc.regions"), HasSubstr("visual albedo and variation"));
  Scene hard = demo_scene();
  hard.land_cover.splat = false;
  EXPECT_FALSE(make_plan(hard).has_subsystem("lcc.regions"));
}

// No [ocean] table, no ocean; with one, the FFT ocean and the water pass (whether the package
// holds sea is decided when it is opened: PlanTest.SeaComesFromThePackage, and the water GL test)
// on the level set's water layer whatever draws the land: the reference mesh draws the sea too,
// and prepares the package that holds it.
TEST(PlanTest, OnlyAnOceanTableBuildsTheOcean) {
  Scene scene = demo_scene();
  EXPECT_FALSE(make_plan(scene).has_subsystem("ocean.fft"));
  EXPECT_FALSE(make_plan(scene).has_subsystem("pass.water"));
  scene.ocean = OceanSceneConfig{};
  scene.terrain.bathymetry = "/data/gebco.nc";
  const Plan plan = make_plan(scene);
  EXPECT_TRUE(plan.has_subsystem("ocean.fft"));
  EXPECT_TRUE(plan.has_subsystem("pass.water"));
  EXPECT_TRUE(std::any_of(plan.terrain.data.begin(), plan.terrain.data.end(),
                          [](const PlannedData& d) { return d.path == "/data/gebco.nc"; }));
  scene.render.terrain = TerrainRenderer::kReference;
  const Plan reference = make_plan(scene);
  EXPECT_TRUE(reference.has_subsystem("ocean.fft"));
  EXPECT_TRUE(reference.has_subsystem("pass.water"));
  EXPECT_TRUE(reference.has_subsystem("render.reference-mesh"));
  EXPECT_TRUE(reference.has_subsystem("terrain.package-cache"));
  EXPECT_TRUE(reference.has_subsystem("render.levels"));  // the sea's levels alone
}

// No [[boat]] tables, no dynamics; the coastal demo's two boats get both.
TEST(PlanTest, OnlyBoatsBuildTheDynamics) {
  EXPECT_FALSE(make_plan(demo_scene()).has_subsystem("vessel.dynamics"));
  EXPECT_FALSE(make_plan(demo_scene()).has_subsystem("pass.boats"));
  const Plan coast = make_plan(read_scene(test::data_dir() / "demo/kilauea_coast.toml"));
  EXPECT_TRUE(coast.has_subsystem("vessel.dynamics"));
  EXPECT_TRUE(coast.has_subsystem("pass.boats"));
  EXPECT_TRUE(coast.has_subsystem("pass.water"));
}

TEST(PlanTest, PassiveSensorsBuildNoLadarPass) {
  Scene scene = demo_scene();
  for (SensorConfig& sensor : scene.sensors) sensor.ladar.reset();
  const Plan plan = make_plan(scene);
  EXPECT_FALSE(plan.has_subsystem("pass.ladar"));
  for (const SensorPlan& sensor : plan.sensors) {
    EXPECT_FALSE(sensor.ladar);
    for (const std::string& file : sensor.files) EXPECT_EQ(file.find("ladar_range"), std::string::npos);
  }
}

TEST(PlanTest, LadarOnlySceneBuildsNoVisualOrInfraredPass) {
  Scene scene = demo_scene();
  scene.output.images = {ImageKind::kRange};
  scene.sensors = {scene.sensors.back()};  // the ladar
  const Plan plan = make_plan(scene);
  EXPECT_TRUE(plan.has_subsystem("pass.ladar"));
  for (const char* name : {"pass.visual", "pass.mwir", "pass.lwir"}) EXPECT_FALSE(plan.has_subsystem(name)) << name;
  // The land cover's regions hold the variation the ladar needs, no visual attribute set.
  EXPECT_THAT(plan.subsystem("lcc.regions"), HasSubstr("variation only (no visual set)"));
  scene.output.images = {ImageKind::kRange, ImageKind::kLwir};
  const Plan ir = make_plan(scene);
  EXPECT_TRUE(ir.has_subsystem("pass.lwir"));
  EXPECT_FALSE(ir.has_subsystem("pass.mwir"));
  EXPECT_NE(std::find(ir.sensors[0].files.begin(), ir.sensors[0].files.end(), "ladar_000000_lwir.png"),
            ir.sensors[0].files.end());
}

TEST(PlanTest, ReferenceRendererMeshesAndPreparesNoPackage) {
  Scene scene = demo_scene();
  scene.render.terrain = TerrainRenderer::kReference;
  const Plan plan = make_plan(scene);
  EXPECT_TRUE(plan.has_subsystem("render.reference-mesh"));
  EXPECT_FALSE(plan.has_subsystem("render.clipmap"));
  EXPECT_FALSE(plan.has_subsystem("terrain.package-cache"));
  EXPECT_FALSE(plan.has_subsystem("lcc.classes"));  // the reference mesh has no class layer
  EXPECT_EQ(plan.terrain.data.size(), 2u);
}

TEST(PlanTest, PackageSceneReadsOnlyThePackage) {
  const Scene scene = read_scene(test::source_dir() / "tests/scene/scenes/package_terrain.toml");
  const Plan plan = make_plan(scene);
  EXPECT_TRUE(plan.has_subsystem("terrain.package"));
  EXPECT_TRUE(plan.has_subsystem("render.clipmap"));
  EXPECT_FALSE(plan.has_subsystem("terrain.dem"));
  EXPECT_FALSE(plan.has_subsystem("terrain.geoid"));
  ASSERT_EQ(plan.terrain.data.size(), 1u);
  EXPECT_EQ(plan.terrain.data[0].path, *scene.terrain.package);
}

TEST(PlanTest, CacheKeyFollowsThePrepOptions) {
  Scene a = demo_scene(), b = demo_scene();
  EXPECT_EQ(prepared_package_key(a), prepared_package_key(b));
  b.terrain.resolution_m = 50.0;
  EXPECT_NE(prepared_package_key(a), prepared_package_key(b));
  b = demo_scene();
  b.anchor.lat_deg += 1e-6;
  EXPECT_NE(prepared_package_key(a), prepared_package_key(b));
  b = demo_scene();
  b.terrain.lcc.reset();
  EXPECT_NE(prepared_package_key(a), prepared_package_key(b));
  b = demo_scene();
  b.sun.azimuth_deg = 10.0;  // not a prep option
  EXPECT_EQ(prepared_package_key(a), prepared_package_key(b));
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
  EXPECT_EQ(plan.terrain.data.size(), 3u);  // the DEM, its land cover and the cached package
  EXPECT_THAT(plan.sensors[0].files, ElementsAre("oblique_000000.exr", "oblique_000000_range.png"));
}

// The package's facts complete the plan: the sea it holds decides the ocean (none: no ocean,
// no water pass for any sensor), its cells the sea's finer levels and the levels in all.
TEST(PlanTest, SeaAndLevelsComeFromThePackage) {
  const Scene coast = read_scene(test::data_dir() / "demo/kilauea_coast.toml");
  PackageFacts facts;
  facts.location = "/packages/kilauea";
  facts.manifest.anchor = coast.anchor;
  facts.manifest.vertical_datum = "egm96";
  facts.manifest.geotransform = {-20000.0, 32.0, 0.0, 20000.0, 0.0, -32.0};
  facts.manifest.levels = {{1250, 1250, 32.0}, {625, 625, 64.0}};
  facts.sea_cells = 0;
  const Plan dry = make_plan(coast, facts);
  EXPECT_FALSE(dry.has_subsystem("ocean.fft"));
  EXPECT_FALSE(dry.has_subsystem("pass.water"));
  EXPECT_EQ(dry.ocean.decision.reason, "the terrain package holds no sea");
  EXPECT_EQ(dry.levels.water_finer, 0);
  EXPECT_EQ(dry.levels.levels, dry.levels.land_levels);
  // The demo's boats under way throw spray: the puffs pass comes last.
  for (const SensorPlan& sensor : dry.sensors) {
    EXPECT_THAT(sensor.passes, ElementsAre(PassKind::kSky, PassKind::kLand, PassKind::kBoats, PassKind::kPuffs));
  }
  facts.sea_cells = 5000;
  const Plan wet = make_plan(coast, facts);
  EXPECT_TRUE(wet.has_subsystem("pass.water"));
  EXPECT_EQ(wet.ocean.sea_cells, 5000u);
  // 32 m cells halved five times to 1 m (the [ocean] table's default finest_cell_m).
  EXPECT_EQ(wet.levels.water_finer, 5);
  ASSERT_TRUE(wet.levels.levels && wet.levels.land_levels);
  EXPECT_GE(*wet.levels.levels, *wet.levels.land_levels + 5);
  for (const SensorPlan& sensor : wet.sensors) {
    EXPECT_THAT(sensor.passes, ElementsAre(PassKind::kSky, PassKind::kLand, PassKind::kWater, PassKind::kBoats,
                                           PassKind::kPuffs));
  }
  // A package of another anchor is refused.
  facts.manifest.anchor.lat_deg += 0.01;
  EXPECT_THROW(make_plan(coast, facts), DataError);
}

// Puffs when a boat has a plume, an emitter stands in the scene or a boat under way throws spray;
// spray follows the wakes' switch and its own.
TEST(PlanTest, ThePuffsPassIsInOnlyWithSomethingToEmit) {
  Scene coast = read_scene(test::data_dir() / "demo/kilauea_coast.toml");
  EXPECT_TRUE(make_plan(coast).puffs.in);
  EXPECT_THAT(make_plan(coast).puffs.reason, HasSubstr("bow spray and rooster tails"));
  coast.wakes.spray.enabled = false;
  const Plan no_spray = make_plan(coast);
  EXPECT_FALSE(no_spray.puffs.in);
  EXPECT_EQ(no_spray.puffs.reason, "no plumes or emitters, and spray is off ([wakes])");
  for (const SensorPlan& sensor : no_spray.sensors) {
    EXPECT_THAT(sensor.passes, Not(Contains(PassKind::kPuffs)));
  }
  coast.boats.front().plumes.push_back({});
  const Plan plume = make_plan(coast);
  EXPECT_TRUE(plume.puffs.in);
  EXPECT_THAT(plume.puffs.reason, HasSubstr("1 boat plume(s)"));
  EXPECT_THAT(plume.sensors.front().passes, Contains(PassKind::kPuffs));
  Scene inland = demo_scene();
  inland.boats.clear();
  EXPECT_EQ(make_plan(inland).puffs.reason, "no boats, plumes or [[emitter]] tables");
  inland.emitters.push_back({LocalPosition{0.0, 0.0, 0.0}, {}});
  EXPECT_THAT(make_plan(inland).puffs.reason, HasSubstr("1 emitter(s)"));
}

// A land-cover region's class is checked when the plan is made (scenes built in code too).
TEST(PlanTest, UnknownRegionClassIsRefusedNamingFileLineAndTheClasses) {
  Scene scene = demo_scene();
  scene.land_cover.regions = {{"shrubs", "/images/shrubs.png", 17}};
  scene.source_file = "/scenes/coast.toml";
  try {
    make_plan(scene);
    ADD_FAILURE() << "an unknown class was accepted";
  } catch (const SceneError& error) {
    EXPECT_THAT(error.what(), HasSubstr("/scenes/coast.toml:17"));
    EXPECT_THAT(error.what(), HasSubstr("'shrubs'"));
    EXPECT_THAT(error.what(), HasSubstr("shrubland"));
  }
}

// littoral plan --json holds the same decisions and each sensor's passes and files.
TEST(PlanTest, JsonHoldsTheDecisionsAndTheSensors) {
  const Plan plan = make_plan(demo_scene());
  const nlohmann::json json = plan_json(plan);
  for (const Plan::Entry& entry : plan.entries()) {
    EXPECT_EQ(json["decisions"][entry.name]["in"], entry.decision.in) << entry.name;
    EXPECT_EQ(json["decisions"][entry.name]["reason"], entry.decision.reason) << entry.name;
  }
  ASSERT_EQ(json["sensors"].size(), plan.sensors.size());
  EXPECT_EQ(json["sensors"][2]["name"], "ladar");
  EXPECT_EQ(json["sensors"][2]["passes"], nlohmann::json({"sky", "land"}));
  EXPECT_EQ(json["sensors"][2]["files"].size(), plan.sensors[2].files.size());
  EXPECT_TRUE(json["levels"]["levels"].is_null());  // the package is not prepared in a test
}

}  // namespace
}  // namespace littoral
