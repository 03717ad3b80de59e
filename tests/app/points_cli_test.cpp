// Point clouds from a render over the real Lanjaron DTM: the LAS points in ECEF are the EXR's
// ladar ranges along each pixel's ray through the sidecar's OpenCV camera (K and its ECEF
// extrinsics, GeographicLib's geocentric conversion), to a millimetre; the PLY holds the same
// points; a bad CRS is refused before anything is written; `littoral points` refuses frames it
// cannot use (no sidecar, not a ladar, another version, an unknown CRS) and writes nothing.

#include "app/cli_support.hpp"
#include "points/las_test_reader.hpp"

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace littoral::app {
namespace {

using ::testing::HasSubstr;

std::filesystem::path nadir_scene(const std::string& directory, const std::string& output) {
  return small_scene(directory, "orientation = { pitch_deg = -90.0 }\n",
                     "orientation = { heading_deg = 20.0, pitch_deg = -70.0 }\n"
                     "[sensor.ladar]\n[output]\n" + output);
}

std::vector<float> exr_channel(const std::filesystem::path& path, const std::string& name, int& width) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << path;
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  const int channel = spec.channelindex(name);
  EXPECT_GE(channel, 0) << name;
  std::vector<float> values(static_cast<std::size_t>(spec.width) * spec.height);
  in->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::FLOAT, values.data());
  return values;
}

TEST(PointsCliTest, LasPointsInEcefAreTheExrRangesThroughTheSidecarsCamera) {
  use_fresh_cache("points_cli_cache");
  const auto scene = nadir_scene("points_cli", "points = [\"las\", \"ply\"]\npoints_crs = \"ecef\"\n");
  const auto out = test::fresh_output_dir("points_cli_out");
  const Result r = run_cli({"-q", "render", scene.string(), "--out", out.string()});
  ASSERT_EQ(r.code, kExitSuccess) << r.err;
  int width = 0;
  const std::vector<float> range = exr_channel(out / "nadir_000000.exr", "ladar.range", width);
  const nlohmann::json camera = read_json(out / "nadir_000000.json")["sensor"]["camera"];
  const auto K = camera["K"].get<std::vector<double>>();
  const auto rows = camera["extrinsics"]["ecef"]["matrix"].get<std::vector<std::vector<double>>>();
  const points::test::LasFile las = points::test::parse_las(points::test::file_bytes(out / "nadir_000000_points.las"));
  std::size_t k = 0, detected = 0;
  double worst_m = 0.0;
  for (std::size_t pixel = 0; pixel < range.size(); ++pixel) {
    if (std::isnan(range[pixel])) continue;
    ++detected;
    const double u = static_cast<double>(pixel % width), v = static_cast<double>(pixel / width);
    double ray[3] = {(u - K[2]) / K[0], (v - K[5]) / K[4], 1.0};
    const double norm = std::sqrt(ray[0] * ray[0] + ray[1] * ray[1] + 1.0);
    double expected[3];
    for (int i = 0; i < 3; ++i) {
      const auto& row = rows[static_cast<std::size_t>(i)];
      expected[i] = row[3];
      for (int j = 0; j < 3; ++j) expected[i] += row[static_cast<std::size_t>(j)] * range[pixel] * ray[j] / norm;
    }
    ASSERT_LT(k, las.points.size());
    const points::test::LasPoint& p = las.points[k++];
    const double d = std::hypot(p.x - expected[0], p.y - expected[1], p.z - expected[2]);
    worst_m = std::max(worst_m, d);
    EXPECT_EQ(p.return_number, 1);
    EXPECT_EQ(p.classification, 1);  // the DTM has no land cover: unclassified
  }
  EXPECT_GT(detected, range.size() / 2);
  EXPECT_EQ(k, las.points.size());
  EXPECT_LT(worst_m, 1e-3);
  const std::string ply = [&] {
    const auto bytes = points::test::file_bytes(out / "nadir_000000_points.ply");
    return std::string(bytes.begin(), bytes.end());
  }();
  EXPECT_THAT(ply, HasSubstr("element vertex " + std::to_string(las.points.size()) + "\n"));
  EXPECT_THAT(ply, HasSubstr("comment crs EPSG:4978\n"));
}

TEST(PointsCliTest, AnUnknownCrsIsRefusedBeforeAnythingIsWritten) {
  use_fresh_cache("points_bad_cache");
  const auto scene = nadir_scene("points_bad", "points = [\"las\"]\npoints_crs = \"EPSG:999999\"\n");
  const auto out = test::fresh_output_dir("points_bad_out") / "never";
  const Result r = run_cli({"-q", "render", scene.string(), "--out", out.string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("points_crs"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(PointsCliTest, ConvertingRefusesFramesItCannotUseAndWritesNothing) {
  use_fresh_cache("points_convert_cache");
  const auto scene = nadir_scene("points_convert", "points = [\"las\"]\n");
  const auto rendered = test::fresh_output_dir("points_convert_render");
  ASSERT_EQ(run_cli({"-q", "render", scene.string(), "--out", rendered.string()}).code, kExitSuccess);
  // A passive sensor's frame beside it.
  const auto passive_scene = small_scene("points_passive");
  const auto passive = test::fresh_output_dir("points_passive_render");
  ASSERT_EQ(run_cli({"-q", "render", passive_scene.string(), "--out", passive.string()}).code, kExitSuccess);
  // A sidecar from another version.
  const auto old_dir = test::fresh_output_dir("points_old");
  std::filesystem::copy_file(rendered / "nadir_000000.exr", old_dir / "nadir_000000.exr");
  nlohmann::json old = read_json(rendered / "nadir_000000.json");
  old["software"]["version"] = "0.0.1";
  std::ofstream(old_dir / "nadir_000000.json") << old.dump();
  const std::filesystem::path good = rendered / "nadir_000000.exr";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{good.string(), (rendered / "missing_000000.exr").string()}, "no sidecar"},
      {{good.string(), (passive / "nadir_000000.exr").string()}, "not a ladar frame"},
      {{(old_dir / "nadir_000000.exr").string()}, "written by littoral \"0.0.1\""},
      {{good.string(), "--crs", "EPSG:999999"}, "--crs EPSG:999999"},
  };
  for (const auto& [frames, message] : cases) {
    const auto out = test::fresh_output_dir("points_convert_out") / "never";
    std::vector<std::string> args{"-q", "points", "--out", out.string()};
    args.insert(args.end(), frames.begin(), frames.end());
    const Result r = run_cli(args);
    EXPECT_EQ(r.code, kExitBadInput) << message;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_FALSE(std::filesystem::exists(out)) << message;
  }
  // Another CRS than the render's: UTM coordinates, the same points.
  const auto utm = test::fresh_output_dir("points_convert_utm");
  ASSERT_EQ(run_cli({"-q", "points", good.string(), "--out", utm.string(), "--crs", "EPSG:25830"}).code, kExitSuccess);
  const auto a = points::test::parse_las(points::test::file_bytes(rendered / "nadir_000000_points.las"));
  const auto b = points::test::parse_las(points::test::file_bytes(utm / "nadir_000000_points.las"));
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    EXPECT_LT(std::hypot(a.points[k].x - b.points[k].x, a.points[k].y - b.points[k].y), 0.01);  // WGS 84 vs ETRS89
  }
}

}  // namespace
}  // namespace littoral::app
