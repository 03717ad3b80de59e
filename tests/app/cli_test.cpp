// The command line end to end, in process: exit codes, messages, files written (or not).

#include "app/cli.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace littoral::app {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Result {
  int code;
  std::string out;
  std::string err;
};

Result run_cli(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"littoral"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  std::ostringstream out, err;
  const int code = run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

// A small version of the demo: same DEM, coarse mesh, small images.
std::filesystem::path small_scene(const std::string& directory, const std::string& edit_from = "",
                                  const std::string& edit_to = "") {
  std::string text =
      "[scene]\nname = \"small\"\nanchor = { lat_deg = 36.958, lon_deg = -3.459, height_m = 0.0 }\n"
      "[terrain]\ndem = \"" +
      (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string() +
      "\"\nresolution_m = 100.0\n"
      "[[sensor]]\nname = \"nadir\"\nwidth_px = 32\nheight_px = 24\nfov_x_deg = 40.0\n"
      "position = { lat_deg = 36.958, lon_deg = -3.459, height_m = 4500.0 }\n"
      "orientation = { pitch_deg = -90.0 }\n";
  if (!edit_from.empty()) text.replace(text.find(edit_from), edit_from.size(), edit_to);
  return test::write_text_file(directory, "scene.toml", text);
}

TEST(CliTest, HelpListsOnlyWorkingCommands) {
  const Result result = run_cli({"--help"});
  EXPECT_EQ(result.code, kExitSuccess);
  for (const char* command : {"info", "plan", "render", "prep"}) EXPECT_THAT(result.out, HasSubstr(command));
  for (const char* later : {"fly", "bench", "not implemented"}) {
    EXPECT_THAT(result.out, Not(HasSubstr(later)));
  }
}

TEST(CliTest, UnknownCommandIsBadInput) {
  EXPECT_EQ(run_cli({"frobnicate"}).code, kExitBadInput);
  EXPECT_EQ(run_cli({}).code, kExitBadInput);
}

TEST(CliTest, PlanOfTheDemo) {
  const Result result = run_cli({"plan", (test::data_dir() / "demo/lanjaron.toml").string()});
  EXPECT_EQ(result.code, kExitSuccess) << result.err;
  for (const char* part : {"pass.range", "pass.visual", "terrain.geoid", "ETRS89 / UTM zone 30N",
                           "nadir_000000_range.png", "oblique_000000.exr"}) {
    EXPECT_THAT(result.out, HasSubstr(part));
  }
}

TEST(CliTest, InfoPrintsRendererAndLimits) {
  const Result result = run_cli({"info"});
  EXPECT_EQ(result.code, kExitSuccess) << result.err;
  EXPECT_THAT(result.out, HasSubstr("GL renderer:"));
  EXPECT_THAT(result.out, HasSubstr("max texture size"));
}

TEST(CliTest, RenderWritesExrPngAndSidecar) {
  const std::filesystem::path scene = small_scene("cli_render");
  const std::filesystem::path out = test::fresh_output_dir("cli_render_out") / "frames";
  const Result result = run_cli({"-q", "render", scene.string(), "--out", out.string()});
  ASSERT_EQ(result.code, kExitSuccess) << result.err;
  for (const char* file : {"nadir_000000.exr", "nadir_000000_range.png", "nadir_000000_visual.png",
                           "nadir_000000.json"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;
  }
  std::ifstream json_file(out / "nadir_000000.json");
  const nlohmann::json sidecar = nlohmann::json::parse(json_file);
  EXPECT_EQ(sidecar["sensor"]["name"], "nadir");
  EXPECT_DOUBLE_EQ(sidecar["sensor"]["pose"]["geodetic"]["height_m"].get<double>(), 4500.0);
  EXPECT_EQ(sidecar["seed"], 0);
  EXPECT_FALSE(sidecar["software"]["version"].get<std::string>().empty());
  EXPECT_GT(sidecar["range_statistics"]["valid_pixels"].get<int>(), 700);
  EXPECT_GT(sidecar["render"]["triangles"].get<int>(), 10000);
}

TEST(CliTest, MisspelledKeyExitsTwoNamingKeyAndLineAndWritesNothing) {
  const std::filesystem::path scene = small_scene("cli_misspelled", "fov_x_deg", "fov_x_dge");
  const std::filesystem::path out = test::fresh_output_dir("cli_misspelled_out") / "frames";
  const Result result = run_cli({"render", scene.string(), "--out", out.string()});
  EXPECT_EQ(result.code, kExitBadInput);
  EXPECT_THAT(result.err, HasSubstr(scene.string() + ":11:"));
  EXPECT_THAT(result.err, HasSubstr("unknown key 'sensor[0].fov_x_dge'"));
  EXPECT_THAT(result.err, HasSubstr("did you mean 'sensor[0].fov_x_deg'?"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliTest, BrokenDemIsBadInputAndWritesNothing) {
  const std::filesystem::path broken =
      test::write_text_file("cli_broken_dem", "broken.tif", "not a raster");
  const std::filesystem::path scene = small_scene(
      "cli_broken_scene", (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string(),
      broken.string());
  const std::filesystem::path out = test::fresh_output_dir("cli_broken_out") / "frames";
  const Result render = run_cli({"render", scene.string(), "--out", out.string()});
  EXPECT_EQ(render.code, kExitBadInput);
  EXPECT_THAT(render.err, HasSubstr("broken.tif"));
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(run_cli({"plan", scene.string()}).code, kExitBadInput);
}

TEST(CliTest, BadLogLevelIsBadInput) {
  const Result result = run_cli({"--log-level", "loud", "info"});
  EXPECT_EQ(result.code, kExitBadInput);
  EXPECT_THAT(result.err, HasSubstr("loud"));
}

}  // namespace
}  // namespace littoral::app
