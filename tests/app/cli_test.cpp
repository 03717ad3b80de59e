// The command line end to end, in process: exit codes, messages, files written (or not).

#include "app/cli.hpp"
#include "app/cli_support.hpp"
#include "data-prep/prep.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <sstream>

namespace littoral::app {
namespace {

// The first data row of a CSV file, by column name (NaN, and a failure, for a missing column).
class CsvRow {
 public:
  explicit CsvRow(const std::filesystem::path& file) {
    std::ifstream csv(file);
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    names_ = split(header);
    values_ = split(row);
    EXPECT_EQ(names_.size(), values_.size()) << file;
  }
  const std::string& text(std::size_t column) const { return values_.at(column); }
  double operator[](const std::string& name) const {
    const auto found = std::find(names_.begin(), names_.end(), name);
    EXPECT_NE(found, names_.end()) << name;
    const auto column = static_cast<std::size_t>(found - names_.begin());
    return column < values_.size() ? std::stod(values_[column]) : std::nan("");
  }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    return cells;
  }
  std::vector<std::string> names_, values_;
};

using ::testing::HasSubstr;
using ::testing::Not;

TEST(CliTest, HelpListsOnlyWorkingCommands) {
  const Result result = run_cli({"--help"});
  EXPECT_EQ(result.code, kExitSuccess);
  for (const char* command : {"info", "plan", "render", "points", "polar", "fly", "prep", "bench"}) {
    EXPECT_THAT(result.out, HasSubstr(command));
  }
  EXPECT_THAT(result.out, Not(HasSubstr("not implemented")));
}

TEST(CliTest, UnknownCommandIsBadInput) {
  EXPECT_EQ(run_cli({"frobnicate"}).code, kExitBadInput);
  EXPECT_EQ(run_cli({}).code, kExitBadInput);
}

TEST(CliTest, ThreadsFromTheEnvironmentAreCheckedAndNamed) {
  const std::string plan = (test::data_dir() / "demo/lanjaron.toml").string();
  ::setenv("LITTORAL_THREADS", "0", 1);
  const Result from_environment = run_cli({"plan", plan});
  const Result from_argument = run_cli({"--threads", "0", "plan", plan});
  ::setenv("LITTORAL_THREADS", "2", 1);
  const Result good = run_cli({"plan", plan});
  ::unsetenv("LITTORAL_THREADS");
  EXPECT_EQ(from_environment.code, kExitBadInput);
  EXPECT_THAT(from_environment.err, HasSubstr("LITTORAL_THREADS=0 is not a thread count from 1 to 256"));
  EXPECT_EQ(from_argument.code, kExitBadInput);
  EXPECT_THAT(from_argument.err, HasSubstr("--threads: Value 0 not in range 1 to 256"));
  EXPECT_EQ(good.code, kExitSuccess) << good.err;
}

TEST(CliTest, ResumeNeedsAnOutputDirectory) {
  const Result r = run_cli({"render", (test::data_dir() / "demo/lanjaron.toml").string(), "--no-write", "--resume"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--resume needs --out DIR"));
}

TEST(CliTest, PlanOfTheDemo) {
  const Result result = run_cli({"plan", (test::data_dir() / "demo/lanjaron.toml").string()});
  EXPECT_EQ(result.code, kExitSuccess) << result.err;
  for (const char* part : {"pass.range", "pass.visual", "terrain.geoid", "ETRS89 / UTM zone 30N",
                           "nadir_000000_range.png", "oblique_000000.exr"}) {
    EXPECT_THAT(result.out, HasSubstr(part));
  }
}

// The coastal demo: its src_srs stands in for the ETOPO grid's missing CRS only (prep's rule);
// the Kilauea DEM keeps its own UTM CRS, so the plan's probe of it succeeds.
TEST(CliTest, PlanOfTheCoastalDemo) {
  const Result result = run_cli({"plan", (test::data_dir() / "demo/kilauea_coast.toml").string()});
  EXPECT_EQ(result.code, kExitSuccess) << result.err;
  for (const char* part : {"vessel.dynamics", "the FFT ocean at the depth under each boat",
                           "1 hot spot(s)", "waves_000000_lwir.png"}) {
    EXPECT_THAT(result.out, HasSubstr(part));
  }
}

TEST(CliTest, InfoPrintsRendererAndLimits) {
  const Result result = run_cli({"info"});
  EXPECT_EQ(result.code, kExitSuccess) << result.err;
  EXPECT_THAT(result.out, HasSubstr("GL renderer:"));
  EXPECT_THAT(result.out, HasSubstr("max texture size"));
  // 255^2 vertices a level, 32 bytes each (an RGBA32F texel, four RG16_SNORM normal texels):
  // 1.98 MiB; its streaming cache (255 + 32)^2 vertices: 2.51 MiB.
  EXPECT_THAT(result.out, HasSubstr("n =  255: GPU 1.98 MiB, streaming CPU cache 2.51 MiB"));
}

// The clipmap benchmark's smoke run on the real DTM: its three tables, with a reference row
// whose surface lies on the DEM, a finer n that sees the DEM more closely, and flights in each
// mode; a missing DTM is bad input and writes nothing.
TEST(CliTest, BenchClipmapQuickWritesItsTables) {
  const std::filesystem::path out = test::fresh_output_dir("cli_bench_clipmap") / "bench";
  const std::string dem = (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string();
  const Result result = run_cli({"-q", "bench", "clipmap", "--quick", "--frames", "6", "--out",
                                 out.string(), "--dem", dem});
  ASSERT_EQ(result.code, kExitSuccess) << result.err;
  const auto rows = [&](const char* name) {
    std::ifstream file(out / name);
    std::vector<std::vector<std::string>> table;
    for (std::string line; std::getline(file, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> cells;
      std::stringstream cells_of(line);
      for (std::string cell; std::getline(cells_of, cell, ',');) cells.push_back(cell);
      table.push_back(cells);
    }
    return table;
  };
  const auto error = rows("clipmap_error.csv");
  // Header, reference, and for n 63 and 127 two level counts and the budgeted levels.
  ASSERT_EQ(error.size(), 8u);
  EXPECT_EQ(error[1][2], "reference");
  EXPECT_LT(std::stod(error[1][13]), 1.0);   // the reference's surface: the DEM's own triangles
  const double coarse = std::stod(error[2][13]), fine = std::stod(error[5][13]);
  EXPECT_EQ(error[2][3], "63");
  EXPECT_EQ(error[5][3], "127");
  // The budgeted rows (columns 26, 27: the p95 against the reference, the prediction) draw no
  // finer a level and no more triangles than the same levels without a budget.
  for (const std::size_t row : {4u, 7u}) {
    ASSERT_EQ(error[row].size(), 28u);
    EXPECT_EQ(error[row][2], "clipmap_budget");
    EXPECT_GE(std::stoi(error[row][5]), std::stoi(error[row - 1][5]));
    EXPECT_LE(std::stoul(error[row][6]), std::stoul(error[row - 1][6]));
    EXPECT_GE(std::stod(error[row][26]), 0.0);
    EXPECT_GE(std::stod(error[row][27]), std::stod(error[row - 1][27]));
  }
  EXPECT_LT(fine, coarse);
  EXPECT_GT(std::stod(error[2][9]), 0.0);
  // The footprint reference (columns 16-23: mean p50, p95, p99, > 1 m; nearest the same): the
  // point-sampled full-resolution mesh is nearer each footprint's mean than the coarse clipmap.
  EXPECT_GT(std::stod(error[1][24]), 0.0);  // the footprint reference was timed
  EXPECT_LT(std::stod(error[1][16]), std::stod(error[2][16]));
  for (std::size_t row = 1; row < error.size(); ++row) {
    for (const std::size_t first : {16u, 20u}) {
      EXPECT_LE(std::stod(error[row][first]), std::stod(error[row][first + 1]));
      EXPECT_LE(std::stod(error[row][first + 1]), std::stod(error[row][first + 2]));
    }
  }
  const auto statics = rows("clipmap_static.csv");
  ASSERT_EQ(statics.size(), 3u);
  EXPECT_GT(std::stod(statics[1][8]), 0.0);   // a bare draw was timed
  const auto flights = rows("clipmap_flight.csv");
  ASSERT_EQ(flights.size(), 7u);   // 2 n x toroidal, full, streaming
  EXPECT_EQ(flights[3][5], "streaming");
  EXPECT_EQ(flights[3][17], "1");   // the first frame's blocking fill of the coarsest level

  const std::filesystem::path none = test::fresh_output_dir("cli_bench_missing") / "bench";
  const Result missing = run_cli({"-q", "bench", "clipmap", "--quick", "--out", none.string(),
                                  "--dem", (none.parent_path() / "absent.tif").string()});
  EXPECT_EQ(missing.code, kExitBadInput);
  EXPECT_THAT(missing.err, HasSubstr("absent.tif"));
  EXPECT_FALSE(std::filesystem::exists(none));
}

// The water bench on a small coastal flight (the Kilauea coast, 48 x 27, three frames): its row
// says what was measured, the floor drew about the frame's own triangles, and the first frame
// read every level; a scene without sea is bad input and writes nothing.
TEST(CliTest, BenchWaterComparesTheCoastalFrameWithItsFloor) {
  const std::string data = test::data_dir().string();
  const std::string scene_text =
      "[scene]\nname = \"coast\"\nanchor = { lat_deg = 19.30, lon_deg = -155.20, height_m = 0.0 }\n"
      "[terrain]\ndem = \"" + data + "/kilauea/kilauea_utm_30m.nc\"\nbathymetry = \"" + data +
      "/hawaii/etopo5_npacific_hawaii_0to360.nc\"\nsrc_srs = \"EPSG:4326\"\nvertical_datum = \"egm96\"\n"
      "[ocean]\nwind_speed_mps = 9.0\n"
      "[frames]\nrate_hz = 10.0\nduration_s = 0.3\n"
      "[[sensor]]\nname = \"coast\"\nwidth_px = 48\nheight_px = 27\nfov_x_deg = 60.0\n"
      "position = { x_m = 9000.0, y_m = -1500.0, z_m = 300.0 }\n"
      "orientation = { heading_deg = 200.0, pitch_deg = -6.0 }\n";
  const std::filesystem::path scene = test::write_text_file("cli_bench_water", "scene.toml", scene_text);
  const std::filesystem::path out = test::fresh_output_dir("cli_bench_water_out") / "bench";
  const Result result = run_cli({"-q", "bench", "water", scene.string(), "--repeats", "2", "--out", out.string()});
  ASSERT_EQ(result.code, kExitSuccess) << result.err;
  const CsvRow value(out / "water_floor.csv");
  EXPECT_EQ(value.text(0), "coast");
  EXPECT_EQ(value["frames"], 3.0);
  EXPECT_GT(value["first_level_data_ms"], 0.0);
  EXPECT_GT(value["water_triangles"], 0.0);
  // The floor is the frame's own land and sea triangles, less the levels' degenerate rims.
  EXPECT_GT(value["floor_triangles"], 0.9 * value["triangles"]);
  EXPECT_LE(value["floor_triangles"], value["triangles"]);
  EXPECT_GT(value["unculled_floor_triangles"], value["floor_triangles"]);
  EXPECT_GT(value["static_over_floor_visual"], 0.0);

  const std::filesystem::path none = test::fresh_output_dir("cli_bench_water_none") / "bench";
  const Result dry = run_cli({"-q", "bench", "water", small_scene("cli_bench_water_dry").string(), "--out", none.string()});
  EXPECT_EQ(dry.code, kExitBadInput);
  EXPECT_THAT(dry.err, HasSubstr("draws no sea"));
  EXPECT_FALSE(std::filesystem::exists(none));
}

TEST(CliTest, RenderWritesExrPngAndSidecar) {
  use_fresh_cache("cli_render_cache");
  const std::filesystem::path scene = small_scene("cli_render");
  const std::filesystem::path out = test::fresh_output_dir("cli_render_out") / "frames";
  const Result result = run_cli({"-q", "render", scene.string(), "--out", out.string()});
  ASSERT_EQ(result.code, kExitSuccess) << result.err;
  for (const char* file : {"nadir_000000.exr", "nadir_000000_range.png", "nadir_000000_visual.png",
                           "nadir_000000.json"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(out / "nadir_000001.exr"));  // no [frames]: one frame
  std::ifstream json_file(out / "nadir_000000.json");
  const nlohmann::json sidecar = nlohmann::json::parse(json_file);
  EXPECT_EQ(sidecar["sensor"]["name"], "nadir");
  EXPECT_DOUBLE_EQ(sidecar["sensor"]["pose"]["geodetic"]["height_m"].get<double>(), 4500.0);
  EXPECT_EQ(sidecar["seed"], 0);
  EXPECT_FALSE(sidecar["software"]["version"].get<std::string>().empty());
  EXPECT_GT(sidecar["range_statistics"]["valid_pixels"].get<int>(), 700);
  // Deterministic: no timings, no history-dependent counts (those go to --timings).
  EXPECT_FALSE(sidecar["render"].contains("render_time_ms"));
  EXPECT_FALSE(sidecar["render"].contains("triangles"));
  EXPECT_DOUBLE_EQ(sidecar["time_s"].get<double>(), 0.0);
  // The camera as OpenCV / ROS CameraInfo have it (geo/camera_model.hpp holds the closed forms).
  const nlohmann::json& camera = sidecar["sensor"]["camera"];
  EXPECT_EQ(camera["distortion_model"], "plumb_bob");
  EXPECT_DOUBLE_EQ(camera["K"][2].get<double>(), 15.5);  // 32 px wide: (32 - 1) / 2
  EXPECT_EQ(camera["extrinsics"]["utm"]["epsg"], 32630);  // Lanjaron: UTM zone 30 north
  EXPECT_EQ(camera["extrinsics"]["ecef"]["matrix"].size(), 4u);
}

TEST(CliTest, ClipmapRenderPreparesThePackageOnceAndReusesIt) {
  const std::filesystem::path cache = use_fresh_cache("cli_cache");
  const std::filesystem::path scene = small_scene("cli_cache_scene");
  const std::filesystem::path out = test::fresh_output_dir("cli_cache_out");
  const auto timings = out / "timings.csv";
  const Result first =
      run_cli({"-q", "render", scene.string(), "--out", (out / "a").string(), "--timings", timings.string()});
  ASSERT_EQ(first.code, kExitSuccess) << first.err;
  const Result plan = run_cli({"plan", scene.string()});
  ASSERT_EQ(plan.code, kExitSuccess) << plan.err;
  // The plan names the cached package, and it is there with its stamp.
  const std::string marker = "terrain package (cache): ";
  const auto at = plan.out.find(marker);
  ASSERT_NE(at, std::string::npos) << plan.out;
  const std::filesystem::path package =
      plan.out.substr(at + marker.size(), plan.out.find('\n', at) - at - marker.size());
  EXPECT_EQ(package.parent_path().parent_path(), cache);
  ASSERT_TRUE(std::filesystem::is_regular_file(package / "manifest.json"));
  EXPECT_EQ(read_json(package / "littoral-cache.json")["dem"],
            (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string());
  const auto prepared_at = std::filesystem::last_write_time(package / "manifest.json");
  const Result second = run_cli({"-q", "render", scene.string(), "--out", (out / "b").string()});
  ASSERT_EQ(second.code, kExitSuccess) << second.err;
  EXPECT_EQ(std::filesystem::last_write_time(package / "manifest.json"), prepared_at) << "reused";
  EXPECT_EQ(read_json(package / "littoral-cache.json")["prep_revision"], prep::kPrepRevision);
  {
    // A package from an older prep (its stamp's revision lower) is prepared again.
    nlohmann::json older = read_json(package / "littoral-cache.json");
    older["prep_revision"] = prep::kPrepRevision - 1;
    std::ofstream(package / "littoral-cache.json") << older.dump();
    const Result again = run_cli({"-q", "render", scene.string(), "--out", (out / "c").string()});
    ASSERT_EQ(again.code, kExitSuccess) << again.err;
    EXPECT_EQ(read_json(package / "littoral-cache.json")["prep_revision"], prep::kPrepRevision);
    EXPECT_NE(std::filesystem::last_write_time(package / "manifest.json"), prepared_at) << "prepared again";
  }
  const nlohmann::json sidecar = read_json(out / "a/nadir_000000.json");
  EXPECT_THAT(sidecar["render"]["renderer"].get<std::string>(), HasSubstr("clipmap n=255"));
  EXPECT_FALSE(sidecar["render"].contains("gpu_bytes")) << "a figure of the run: in --timings";
  // The land's levels for the frame, with the range-error budget's prediction from the
  // package's recorded height errors (one entry a clipmap level, level 0's zero).
  const nlohmann::json manifest = read_json(package / "manifest.json");
  const nlohmann::json& errors = manifest["height_error"]["levels"];
  ASSERT_GE(errors.size(), 4u);  // the 100 m grid's levels until one lacks data all round
  EXPECT_EQ(errors[0]["p95_m"].get<double>(), 0.0);
  EXPECT_GT(errors[3]["p95_m"].get<double>(), errors[1]["p95_m"].get<double>());
  const nlohmann::json& levels = sidecar["render"]["land_levels"];
  EXPECT_EQ(levels["range_error_budget_m"].get<double>(), 0.5);
  EXPECT_EQ(levels["centre"], "viewer");
  EXPECT_GT(levels["finest_cell_m"].get<double>(), 0.0);
  const CsvRow value(timings);
  // The prediction, a diagnostic of the run (--timings): the nadir view's p95 on its levels.
  EXPECT_GE(value["predicted_range_error_m"], 0.0);
  if (levels["dropped_by_budget"].get<int>() > 0) {
    EXPECT_LE(value["predicted_range_error_m"], 0.5);
  }
  EXPECT_GT(value["gpu_bytes"], 255.0 * 255.0 * 16.0);
  EXPECT_GT(value["level_data_ms"], 0.0) << "the first frame reads every level";
  EXPECT_EQ(read_json(out / "b/nadir_000000.json")["range_statistics"], sidecar["range_statistics"]);

  // The same package named by a scene directly; and refused under another anchor.
  const std::filesystem::path package_scene = small_scene(
      "cli_cache_package_scene",
      "dem = \"" + (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string() +
          "\"\nresolution_m = 100.0",
      "package = \"" + package.string() + "\"");
  const Result direct = run_cli({"-q", "render", package_scene.string(), "--out", (out / "c").string()});
  ASSERT_EQ(direct.code, kExitSuccess) << direct.err;
  EXPECT_EQ(read_json(out / "c/nadir_000000.json")["range_statistics"], sidecar["range_statistics"]);
  EXPECT_EQ(read_json(out / "c/nadir_000000.json")["terrain"]["package"], package.string());
  std::string moved = "lat_deg = 36.968, lon_deg = -3.459, height_m = 0.0 }";
  std::stringstream contents;
  contents << std::ifstream(package_scene).rdbuf();
  std::string text = contents.str();
  text.replace(text.find("lat_deg = 36.958, lon_deg = -3.459, height_m = 0.0 }"), moved.size(), moved);
  const std::filesystem::path other_anchor = test::write_text_file("cli_cache_other", "scene.toml", text);
  const Result refused = run_cli({"render", other_anchor.string(), "--out", (out / "d").string()});
  EXPECT_EQ(refused.code, kExitBadInput);
  EXPECT_THAT(refused.err, HasSubstr("prepared for the anchor"));
  EXPECT_FALSE(std::filesystem::exists(out / "d"));
}

// One package, drawn by both renderers: the reference meshes the package's elevation layer on
// the very grid the clipmap streams, so at nadir the two agree to millimetres.
TEST(CliTest, ReferenceRendererAgreesWithTheClipmapOnOnePackage) {
  const std::filesystem::path out = test::fresh_output_dir("cli_reference_out");
  const std::filesystem::path package = out / "package";
  const Result prep = run_cli({"-q", "prep", "--dem",
                               (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string(),
                               "--anchor", "36.958,-3.459", "--resolution", "100",
                               "--out", package.string()});
  ASSERT_EQ(prep.code, kExitSuccess) << prep.err;
  const std::string dem_lines = "dem = \"" +
                                (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string() +
                                "\"\nresolution_m = 100.0";
  const std::string package_line = "package = \"" + package.string() + "\"";
  const std::filesystem::path clipmap = small_scene("cli_reference_clipmap", dem_lines, package_line);
  const std::filesystem::path reference = small_scene(
      "cli_reference", dem_lines, package_line + "\n[render]\nterrain = \"reference\"");
  ASSERT_EQ(run_cli({"-q", "render", clipmap.string(), "--out", (out / "clipmap").string()}).code, 0);
  const Result ref = run_cli({"-q", "render", reference.string(), "--out", (out / "reference").string()});
  ASSERT_EQ(ref.code, 0) << ref.err;
  const nlohmann::json a = read_json(out / "clipmap/nadir_000000.json");
  const nlohmann::json b = read_json(out / "reference/nadir_000000.json");
  EXPECT_EQ(b["render"]["renderer"], "reference mesh");
  EXPECT_EQ(a["range_statistics"]["valid_pixels"], b["range_statistics"]["valid_pixels"]);
  for (const char* key : {"min_m", "max_m", "mean_m"}) {
    EXPECT_NEAR(a["range_statistics"][key].get<double>(), b["range_statistics"][key].get<double>(), 0.01)
        << key;
  }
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

TEST(CliTest, PolarOfAnUnknownBoatOrBandIsBadInputAndWritesNothing) {
  const std::string scene = (test::data_dir() / "demo/kilauea_coast.toml").string();
  const std::filesystem::path out = test::fresh_output_dir("cli_polar_out") / "polar";
  const Result boat = run_cli({"polar", scene, "--boat", "ghost", "--out", out.string()});
  EXPECT_EQ(boat.code, kExitBadInput);
  EXPECT_THAT(boat.err, HasSubstr("--boat ghost"));
  EXPECT_THAT(boat.err, HasSubstr("its boats: patrol, barge"));
  const Result band = run_cli({"polar", scene, "--boat", "patrol", "--band", "uv", "--out", out.string()});
  EXPECT_EQ(band.code, kExitBadInput);
  EXPECT_THAT(band.err, HasSubstr("--band uv: lwir, mwir or visual"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliTest, BadLogLevelIsBadInput) {
  const Result result = run_cli({"--log-level", "loud", "info"});
  EXPECT_EQ(result.code, kExitBadInput);
  EXPECT_THAT(result.err, HasSubstr("loud"));
}

}  // namespace
}  // namespace littoral::app
