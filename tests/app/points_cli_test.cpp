// Point clouds from a render over the real Lanjaron DTM: the LAS points in ECEF are the EXR's
// ladar ranges along each pixel's ray through the sidecar's OpenCV camera (K and its ECEF
// extrinsics, GeographicLib's geocentric conversion), to a millimetre; the PLY holds the same
// points; a bad CRS is refused before anything is written; `littoral points` refuses frames it
// cannot use (no sidecar, not a ladar, another version, an unknown CRS) and writes nothing; a
// nadir frame's points lie on the DTM as GDAL samples it, and its height raster is georeferenced.

#include "app/cli_support.hpp"
#include "points/las_test_reader.hpp"

#include <gdal_priv.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

namespace littoral::app {
namespace {

using ::testing::HasSubstr;

std::filesystem::path nadir_scene(const std::string& directory, const std::string& output) {
  return small_scene(directory, "orientation = { pitch_deg = -90.0 }\n",
                     "orientation = { heading_deg = 20.0, pitch_deg = -70.0 }\n"
                     "[sensor.ladar]\n[output]\n" + output);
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

// The DTM's height at a map position (bilinear, GDAL's own sampling: the 25 m grid's cells).
double dtm_height(GDALDataset& dtm, double x, double y) {
  double gt[6];
  dtm.GetGeoTransform(gt);
  const double u = (x - gt[0]) / gt[1] - 0.5, v = (y - gt[3]) / gt[5] - 0.5;
  const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
  float z[4];
  if (dtm.GetRasterBand(1)->RasterIO(GF_Read, i, j, 2, 2, z, 2, 2, GDT_Float32, 0, 0) != CE_None) return NAN;
  const double a = u - i, b = v - j;
  return (1 - b) * ((1 - a) * z[0] + a * z[1]) + b * ((1 - a) * z[2] + a * z[3]);
}

TEST(PointsCliTest, NadirPointsLieOnTheDtmAndTheHeightRasterIsGeoreferenced) {
  use_fresh_cache("points_dtm_cache");
  // The reference renderer draws the DTM's own 25 m triangles; noise-free ranges.
  const auto scene = small_scene("points_dtm", "resolution_m = 100.0\n",
                                 "resolution_m = 25.0\n[render]\nterrain = \"reference\"\n");
  std::string text;
  {
    std::ifstream in(scene);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text += "[sensor.ladar]\nrange_sigma_m = 0.0\n[output]\npoints = [\"las\"]\ngeotiff = true\n";
  std::ofstream(scene) << text;
  const auto out = test::fresh_output_dir("points_dtm_out");
  const Result r = run_cli({"-q", "render", scene.string(), "--out", out.string()});
  ASSERT_EQ(r.code, kExitSuccess) << r.err;
  // The height raster is among the files the sidecar lists: --resume finds the frame complete.
  EXPECT_EQ(run_cli({"-q", "render", scene.string(), "--out", out.string(), "--resume"}).out, "");
  GDALAllRegister();
  const std::unique_ptr<GDALDataset> dtm(
      GDALDataset::Open((test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  ASSERT_TRUE(dtm);
  // EPSG:32630 (WGS 84) to the DTM's EPSG:25830 (ETRS89): PROJ's null transformation.
  const auto las = points::test::parse_las(points::test::file_bytes(out / "nadir_000000_points.las"));
  ASSERT_GT(las.points.size(), 500u);
  std::vector<double> errors;
  for (const points::test::LasPoint& p : las.points) errors.push_back(std::abs(p.z - dtm_height(*dtm, p.x, p.y)));
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
  RecordProperty("dtm_median_m", std::to_string(median));
  RecordProperty("dtm_p95_m", std::to_string(p95));
  EXPECT_LT(median, 0.5);  // the mesh's triangles against bilinear interpolation, plus the warp
  EXPECT_LT(p95, 2.0);
  // The height raster: a COG in the anchor's UTM zone, two bands, NaN where no point fell.
  const std::unique_ptr<GDALDataset> tif(
      GDALDataset::Open((out / "nadir_000000_height.tif").c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  ASSERT_TRUE(tif);
  EXPECT_EQ(tif->GetRasterCount(), 2);
  EXPECT_STREQ(tif->GetSpatialRef()->GetAuthorityCode(nullptr), "32630");
  double gt[6];
  tif->GetGeoTransform(gt);
  // The median footprint: ranges near 2.9 km (4.5 km over a valley floor near 1.6 km) over a
  // focal length of 16 / tan 20 deg = 44 px, about 66 m.
  EXPECT_GT(gt[1], 50.0);
  EXPECT_LT(gt[1], 80.0);
  const int w = tif->GetRasterXSize(), h = tif->GetRasterYSize();
  std::vector<float> heights(static_cast<std::size_t>(w) * h);
  ASSERT_EQ(tif->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, heights.data(), w, h, GDT_Float32, 0, 0), CE_None);
  std::size_t filled = 0;
  double worst = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float value = heights[static_cast<std::size_t>(y) * w + x];
      if (std::isnan(value)) continue;
      ++filled;
      // A cell's mean lies within the relief of the cell: the DTM at its centre, give or take
      // the slope across half a cell.
      const double centre = dtm_height(*dtm, gt[0] + (x + 0.5) * gt[1], gt[3] + (y + 0.5) * gt[5]);
      worst = std::max(worst, std::abs(value - centre));
    }
  }
  EXPECT_GT(filled, static_cast<std::size_t>(w * h) / 2);
  EXPECT_LT(worst, 0.75 * gt[1]);  // slopes under 37 deg a half cell either way
}

}  // namespace
}  // namespace littoral::app
