// A sensor with lens distortion over the real Lanjaron DTM (reference renderer): each pixel's
// range is the pinhole sensor's at the pixel where the same ray lands (within the terrain's
// change across a pixel), the image differs from the pinhole's where the lens bends the rays,
// and the sidecar's CameraInfo carries the coefficients.

#include "app/cli_support.hpp"
#include "geo/sensor_pose.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace littoral::app {
namespace {

constexpr const char* kLens = "distortion = { k1 = -0.25, k2 = 0.05, p1 = 0.002, p2 = -0.001 }\n";

TEST(LensGLTest, DistortedRangesAreThePinholesAlongTheSameRays) {
  use_fresh_cache("lens_cache");
  const auto write = [](const std::string& dir, const std::string& lens) {
    const auto scene = small_scene(dir, "orientation = { pitch_deg = -90.0 }\n",
                                   "orientation = { heading_deg = 10.0, pitch_deg = -50.0 }\n" + lens);
    std::string text;
    {
      std::ifstream in(scene);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    text.replace(text.find("resolution_m = 100.0"), 20, "resolution_m = 25.0\n[render]\nterrain = \"reference\"");
    std::ofstream(scene) << text;
    return scene;
  };
  const auto pinhole_out = test::fresh_output_dir("lens_pinhole_out");
  const auto lens_out = test::fresh_output_dir("lens_out");
  ASSERT_EQ(run_cli({"-q", "render", write("lens_pinhole", "").string(), "--out", pinhole_out.string()}).code, kExitSuccess);
  const Result r = run_cli({"-q", "render", write("lens", kLens).string(), "--out", lens_out.string()});
  ASSERT_EQ(r.code, kExitSuccess) << r.err;
  int width = 0;
  const std::vector<float> pinhole = exr_channel(pinhole_out / "nadir_000000.exr", "range", width);
  const std::vector<float> lens = exr_channel(lens_out / "nadir_000000.exr", "range", width);
  const nlohmann::json camera = read_json(lens_out / "nadir_000000.json")["sensor"]["camera"];
  const auto D = camera["D"].get<geo::DistortionCoefficients>();
  EXPECT_EQ(D, (geo::DistortionCoefficients{-0.25, 0.05, 0.002, -0.001, 0.0}));
  const geo::PinholeIntrinsics lens_camera{32, 24, 40.0, D};
  const geo::PinholeIntrinsics pinhole_camera{32, 24, 40.0};
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  const geo::SensorPose pose = geo::make_sensor_pose(frame, {36.958, -3.459, 4500.0}, {10.0, -50.0, 0.0});
  std::vector<double> errors;
  std::size_t moved = 0;
  for (int v = 0; v < 24; ++v) {
    for (int u = 0; u < 32; ++u) {
      const float range = lens[static_cast<std::size_t>(v) * 32 + u];
      const glm::dvec2 at = geo::project_direction(pinhole_camera, pose, geo::pixel_ray(lens_camera, pose, {u + 0.5, v + 0.5}));
      const int pu = static_cast<int>(std::floor(at.x)), pv = static_cast<int>(std::floor(at.y));
      if (pu != u || pv != v) ++moved;
      if (pu < 0 || pv < 0 || pu >= 32 || pv >= 24 || std::isnan(range)) continue;
      const float expected = pinhole[static_cast<std::size_t>(pv) * 32 + pu];
      if (!std::isnan(expected)) errors.push_back(std::abs(range - expected) / expected);
    }
  }
  ASSERT_GT(errors.size(), 300u);
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.005);  // half a pixel of terrain, relatively
  EXPECT_GT(moved, 60u);  // the outer pixels move by about a pixel (5 % at the corners)
  EXPECT_NE(lens, pinhole);
}

TEST(LensGLTest, ALensTooStrongIsRefusedNamingTheKey) {
  const auto scene = small_scene("lens_bad", "orientation = { pitch_deg = -90.0 }\n",
                                 "orientation = { pitch_deg = -90.0 }\ndistortion = { k1 = -3.0 }\n");
  const Result r = run_cli({"plan", scene.string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_THAT(r.err, ::testing::HasSubstr("distortion"));
}

}  // namespace
}  // namespace littoral::app
