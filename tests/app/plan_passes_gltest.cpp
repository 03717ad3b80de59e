// The plan the user reads and what runs stay in step: for every bundled scene (the demos, the
// benchmarks' scenes) and every test scene that can be rendered, each sensor's passes in
// `littoral plan`'s output are the passes its frame drew, and the passes built are those the
// plan's entries say are in. Sensors are shrunk to a few pixels; the terrain packages are
// prepared into a cache of the test's own. every_key.toml sets every key (a Hawaiian bathymetry
// under the Lanjaron DTM, which prep refuses): its printed passes are held against the plan
// itself. (package_terrain.toml names a package whose manifest holds only what the reader's
// tests need, which neither `littoral plan` nor a render can open: PlanTest holds its plan.)

#include "app/cli_support.hpp"
#include "app/session.hpp"
#include "gl/context.hpp"
#include "render/water_pass.hpp"
#include "scene/plan.hpp"
#include "scene/scene_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace littoral::app {
namespace {

// Each sensor's passes as `littoral plan` prints them ("  NAME: W x H px, passes: a b; ...").
std::map<std::string, std::vector<std::string>> printed_passes(const std::filesystem::path& scene) {
  const Result result = run_cli({"plan", scene.string()});
  EXPECT_EQ(result.code, kExitSuccess) << result.err;
  std::map<std::string, std::vector<std::string>> passes;
  std::istringstream lines(result.out);
  for (std::string text; std::getline(lines, text);) {
    // "  NAME: ..." with NAME a sensor's name; the passes run from "passes:" to the next ';'.
    if (text.rfind("  ", 0) != 0 || text.size() < 3 || text[2] == ' ') continue;
    const std::size_t colon = text.find(": ");
    const std::size_t start = text.find(" px, passes:");
    if (colon == std::string::npos || start == std::string::npos || start < colon) continue;
    const std::size_t first = start + std::string(" px, passes:").size();
    const std::size_t end = text.find(';', first);
    if (end == std::string::npos) continue;
    const std::string name = text.substr(2, colon - 2);
    std::istringstream words(text.substr(first, end - first));
    for (std::string word; words >> word;) passes[name].push_back(word);
  }
  return passes;
}

class PlanPassesGLTest : public ::testing::TestWithParam<const char*> {};

TEST_P(PlanPassesGLTest, PrintedPassesAreTheDrawnPasses) {
  // A cache of each scene's own: CTest runs the scenes side by side, and a fresh cache is emptied.
  const std::filesystem::path file = test::source_dir() / GetParam();
  use_fresh_cache("plan_passes_cache_" + file.stem().string());
  const auto printed = printed_passes(file);
  Scene scene = read_scene(file);
  for (SensorConfig& sensor : scene.sensors) {
    sensor.width_px = 24;
    sensor.height_px = 16;
  }
  scene.frames.count = 1;
  const auto context = gl::create_headless_context();
  Session session(std::move(scene), Session::ContextFactory{}, true);
  const Plan& plan = session.plan();
  render::FrameRenderer& renderer = session.renderer();
  ASSERT_EQ(printed.size(), session.scene().sensors.size());
  for (const SensorConfig& sensor : session.scene().sensors) {
    const render::SensorFrame frame = renderer.render(sensor, 0);
    std::vector<std::string> drawn;
    for (const PassKind pass : frame.passes) drawn.emplace_back(to_string(pass));
    EXPECT_EQ(drawn, printed.at(sensor.name)) << sensor.name;
    EXPECT_EQ(frame.passes, plan.sensor(sensor.name).passes) << sensor.name;
    EXPECT_EQ(frame.ladar.has_value(), plan.sensor(sensor.name).ladar) << sensor.name;
  }
  // What was built is what the entries say.
  EXPECT_EQ(renderer.water() != nullptr, plan.has_subsystem("pass.water"));
  EXPECT_EQ(renderer.levels() != nullptr, plan.has_subsystem("render.levels"));
  EXPECT_EQ(renderer.clipmap_land() != nullptr, plan.has_subsystem("render.clipmap"));
  EXPECT_EQ(session.world().reference_mesh() != nullptr, plan.has_subsystem("render.reference-mesh"));
  EXPECT_EQ(session.world().ocean() != nullptr, plan.has_subsystem("ocean.fft"));
  EXPECT_EQ(session.world().fleet() != nullptr, plan.has_subsystem("vessel.dynamics"));
  EXPECT_EQ(renderer.clipmap_land() && renderer.clipmap_land()->splatting(), plan.has_subsystem("lcc.regions"));
}

class PlanPassesTest : public ::testing::TestWithParam<const char*> {};

TEST_P(PlanPassesTest, PrintedPassesAreThePlansPasses) {
  use_fresh_cache("plan_passes_only_cache");
  const std::filesystem::path file = test::source_dir() / GetParam();
  const auto printed = printed_passes(file);
  const Plan plan = plan_of(read_scene(file));
  ASSERT_EQ(printed.size(), plan.sensors.size());
  for (const SensorPlan& sensor : plan.sensors) {
    std::vector<std::string> planned;
    for (const PassKind pass : sensor.passes) planned.emplace_back(to_string(pass));
    EXPECT_EQ(printed.at(sensor.name), planned) << sensor.name;
  }
}

INSTANTIATE_TEST_SUITE_P(UnrenderableScenes, PlanPassesTest,
                         ::testing::Values("tests/scene/scenes/every_key.toml"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           return std::filesystem::path(param_info.param).stem().string();
                         });

INSTANTIATE_TEST_SUITE_P(EveryScene, PlanPassesGLTest,
                         ::testing::Values("data/demo/lanjaron.toml", "data/demo/lanjaron_flight.toml",
                                           "data/demo/kilauea_coast.toml", "data/demo/kilauea_wake.toml",
                                           "data/demo/sao_tome_coast.toml", "bench/scenes/coast_flight.toml",
                                           "bench/scenes/orchard_flight.toml", "bench/scenes/sea_nadir_3km.toml",
                                           "tests/scene/scenes/minimal.toml"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           std::string name = std::filesystem::path(param_info.param).stem().string();
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace littoral::app
