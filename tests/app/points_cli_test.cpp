// Point clouds from a render over the real Lanjaron DTM: the LAS points in ECEF are the EXR's
// ladar ranges along each pixel's ray through the sidecar's OpenCV camera (K and its ECEF
// extrinsics, GeographicLib's geocentric conversion), to a millimetre; the PLY holds the same
// points; a bad CRS is refused before anything is written.

#include "app/cli_support.hpp"
#include "points/las_test_reader.hpp"

#include <OpenImageIO/imageio.h>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace littoral::app
