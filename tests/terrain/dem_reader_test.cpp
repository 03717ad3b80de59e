// DEM reading into the scene frame, on the bundled real rasters and on small synthetic ones.

#include "core/error.hpp"
#include "support/test_paths.hpp"
#include "terrain/dem_reader.hpp"
#include "terrain/geoid.hpp"
#include "terrain/raster_fixtures.hpp"

#include <GeographicLib/TransverseMercatorExact.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace littoral::terrain {
namespace {

using ::testing::HasSubstr;

std::string lanjaron() { return (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string(); }
std::string kilauea() { return (test::data_dir() / "kilauea/kilauea_utm_30m.nc").string(); }

DemSource config(const std::string& dem) {
  DemSource terrain;
  terrain.dem = dem;
  return terrain;
}

struct ReprojectionCase {
  const char* name;
  std::string (*dem)();
  GeodeticPosition anchor;
  double resolution_m;  // finer than the source, so GDAL's bilinear kernel is plain bilinear
  LocalWindow window;
};

class ReprojectionTest : public ::testing::TestWithParam<ReprojectionCase> {};

// The check: a node's height after reprojection equals GDAL's own answer at that point
// (GDAL's coordinate transformation into the source CRS, then bilinear on its pixels).
TEST_P(ReprojectionTest, NodeHeightsMatchGdalAtThatPoint) {
  const ReprojectionCase& c = GetParam();
  const geo::SceneFrame frame(c.anchor);
  DemSource terrain = config(c.dem());
  terrain.resolution_m = c.resolution_m;
  terrain.window = c.window;
  const DemGrid grid = read_dem(terrain, frame);
  const test::SourceSampler sampler(c.dem());
  int compared = 0;
  for (int row = 3; row < grid.height; row += 29) {
    for (int column = 5; column < grid.width; column += 31) {
      const GeodeticPosition point = frame.to_geodetic(grid.node(column, row));
      const double expected = sampler.bilinear(point.lat_deg, point.lon_deg);
      if (std::isnan(expected)) {
        EXPECT_FALSE(grid.has_data(column, row));
        continue;
      }
      EXPECT_NEAR(grid.at(column, row), expected, 1e-3) << "node " << column << ", " << row;
      ++compared;
    }
  }
  EXPECT_GT(compared, 30);
}

const ReprojectionCase kReprojectionCases[] = {
    {"lanjaron_utm_north_east_axes", lanjaron, {36.958, -3.459, 0.0}, 20.0,
     {-3000.0, -2500.0, 3000.0, 2500.0}},
    {"kilauea_netcdf_unnamed_utm", kilauea, {19.356, -155.216, 0.0}, 25.0,
     {-6000.0, -9000.0, 6000.0, 4000.0}},
};

INSTANTIATE_TEST_SUITE_P(RealData, ReprojectionTest, ::testing::ValuesIn(kReprojectionCases),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

// 25 m UTM pixels are 25 / k_UTM metres on the ground (k_UTM from GeographicLib's UTM).
TEST(DemReaderTest, NativeResolutionIsTheSourcePixelOnTheGround) {
  const GeodeticPosition anchor{36.958, -3.459, 0.0};
  const DemInfo info = probe_dem(config(lanjaron()), geo::SceneFrame(anchor));
  double x = 0.0, y = 0.0, gamma = 0.0, k = 0.0;
  GeographicLib::TransverseMercatorExact::UTM().Forward(-3.0, anchor.lat_deg, anchor.lon_deg, x,
                                                        y, gamma, k);
  EXPECT_NEAR(info.native_resolution_m, 25.0 / k, 2e-3);
  EXPECT_EQ(info.width_px, 474);
  EXPECT_EQ(info.height_px, 745);
  EXPECT_EQ(info.crs_name, "ETRS89 / UTM zone 30N (N-E)");
}

TEST(DemReaderTest, GridStartsAtTheWindowCorner) {
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  DemSource terrain = config(lanjaron());
  terrain.resolution_m = 30.0;
  terrain.window = LocalWindow{-1000.0, -400.0, 1000.0, 600.0};
  const DemGrid grid = read_dem(terrain, frame);
  EXPECT_EQ(grid.width, 67);  // ceil(2000 / 30)
  EXPECT_EQ(grid.height, 34);
  EXPECT_DOUBLE_EQ(grid.x_min_m, -1000.0);
  EXPECT_DOUBLE_EQ(grid.y_max_m, 600.0);
  EXPECT_EQ(grid.count_with_data(), grid.heights_m.size());
}

TEST(DemReaderTest, NodataStaysNaN) {
  const geo::SceneFrame frame({19.356, -155.216, 0.0});
  DemSource terrain = config(kilauea());
  terrain.resolution_m = 60.0;
  const DemGrid grid = read_dem(terrain, frame);
  EXPECT_LT(grid.count_with_data(), grid.heights_m.size());
  EXPECT_GT(grid.count_with_data(), grid.heights_m.size() / 2);
}

TEST(DemReaderTest, Egm96DatumAddsTheUndulation) {
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  DemSource terrain = config(lanjaron());
  terrain.resolution_m = 100.0;
  terrain.window = LocalWindow{-500.0, -500.0, 500.0, 500.0};
  const DemGrid ellipsoidal = read_dem(terrain, frame);
  terrain.vertical_datum = VerticalDatum::kEgm96;
  terrain.height_offset_m = 0.25;
  const DemGrid orthometric = read_dem(terrain, frame);
  const Egm96Geoid geoid = Egm96Geoid::load();
  for (int row = 0; row < ellipsoidal.height; ++row) {
    for (int column = 0; column < ellipsoidal.width; ++column) {
      const GeodeticPosition point = frame.to_geodetic(ellipsoidal.node(column, row));
      const double undulation = geoid.undulation_m(point.lat_deg, point.lon_deg);
      EXPECT_GT(undulation, 40.0);  // the geoid is about 50 m above WGS84 in southern Spain
      EXPECT_LT(undulation, 60.0);
      EXPECT_NEAR(orthometric.at(column, row) - ellipsoidal.at(column, row), undulation + 0.25, 1e-3);
    }
  }
}

TEST(DemReaderTest, ScaleOffsetAndUnitsBecomeMetres) {
  const std::filesystem::path dir = test::fresh_output_dir("dem_reader_units");
  test::RasterSpec spec{4, 4, {500000.0, 100.0, 0.0, 4100000.0, 0.0, -100.0}, "EPSG:32630",
                        GDT_Int16, -32768.0, 0.001, 0.5, "km"};
  std::vector<double> raw(16, 1200.0);  // (1200 * 0.001 + 0.5) km = 1700 m
  raw[5] = -32768.0;
  write_geotiff(dir / "km.tif", spec, raw);
  const geo::SceneFrame frame({37.03, -3.0, 0.0});
  DemSource terrain = config((dir / "km.tif").string());
  terrain.resampling = Resampling::kNearest;
  const DemInfo info = probe_dem(terrain, frame);
  EXPECT_DOUBLE_EQ(info.metres_per_unit, 1000.0);
  const DemGrid grid = read_dem(terrain, frame);
  EXPECT_LT(grid.count_with_data(), grid.heights_m.size());
  for (const float height : grid.heights_m) {
    if (!std::isnan(height)) {
      EXPECT_FLOAT_EQ(height, 1700.0f);
    }
  }
  spec.unit = "furlong";
  write_geotiff(dir / "furlong.tif", spec, raw);
  try {
    probe_dem(config((dir / "furlong.tif").string()), frame);
    FAIL();
  } catch (const DataError& error) {
    EXPECT_THAT(error.what(), HasSubstr("furlong.tif"));
    EXPECT_THAT(error.what(), HasSubstr("unit 'furlong'"));
  }
}

TEST(DemReaderTest, MissingCrsAsksForSrcSrs) {
  const std::filesystem::path dir = test::fresh_output_dir("dem_reader_no_crs");
  const test::RasterSpec spec{8, 8, {-3.5, 0.01, 0.0, 37.0, 0.0, -0.01}, "", GDT_Float32, {},
                              1.0, 0.0, ""};
  write_geotiff(dir / "no_crs.tif", spec, std::vector<double>(64, 800.0));
  const geo::SceneFrame frame({36.96, -3.46, 0.0});
  DemSource terrain = config((dir / "no_crs.tif").string());
  try {
    probe_dem(terrain, frame);
    FAIL();
  } catch (const DataError& error) {
    EXPECT_THAT(error.what(), HasSubstr("no_crs.tif"));
    EXPECT_THAT(error.what(), HasSubstr("terrain.src_srs"));
  }
  terrain.src_srs = "EPSG:4326";
  const DemGrid grid = read_dem(terrain, frame);
  EXPECT_GT(grid.count_with_data(), 0u);
  EXPECT_FLOAT_EQ(grid.heights_m[grid.index(grid.width / 2, grid.height / 2)], 800.0f);
}

// The ETOPO5 grid carries no CRS but CF longitude and latitude axes in degrees: it is read as
// WGS 84, node for node what src_srs = "EPSG:4326" gives.
TEST(DemReaderTest, CfLongitudeLatitudeGridIsReadAsWgs84) {
  const geo::SceneFrame frame({19.30, -155.20, 0.0});
  DemSource inferred = config((test::data_dir() / "hawaii/etopo5_npacific_hawaii_0to360.nc").string());
  inferred.window = LocalWindow{-50000.0, -50000.0, 50000.0, 50000.0};
  DemSource given = inferred;
  given.src_srs = "EPSG:4326";
  const DemGrid a = read_dem(inferred, frame), b = read_dem(given, frame);
  ASSERT_EQ(a.heights_m.size(), b.heights_m.size());
  EXPECT_GT(a.count_with_data(), a.heights_m.size() / 2);
  for (std::size_t i = 0; i < a.heights_m.size(); ++i) {
    ASSERT_TRUE(a.heights_m[i] == b.heights_m[i] || (std::isnan(a.heights_m[i]) && std::isnan(b.heights_m[i]))) << i;
  }
}

TEST(DemReaderTest, BrokenAndTruncatedRastersNameTheFile) {
  const std::filesystem::path dir = test::fresh_output_dir("dem_reader_broken");
  std::ofstream(dir / "not_a_raster.tif") << "this is not a GeoTIFF\n";
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  try {
    read_dem(config((dir / "not_a_raster.tif").string()), frame);
    FAIL();
  } catch (const DataError& error) {
    EXPECT_THAT(error.what(), HasSubstr("not_a_raster.tif"));
    EXPECT_THAT(error.what(), HasSubstr("cannot be read as a raster"));
  }
  // The real DTM cut to its first 20 kB: the header survives, the pixels do not.
  {
    std::ifstream source(lanjaron(), std::ios::binary);
    std::vector<char> head(20000);
    source.read(head.data(), static_cast<std::streamsize>(head.size()));
    std::ofstream(dir / "truncated.tif", std::ios::binary).write(head.data(), source.gcount());
  }
  DemSource truncated = config((dir / "truncated.tif").string());
  truncated.resolution_m = 100.0;
  EXPECT_THROW(
      {
        try {
          read_dem(truncated, frame);
        } catch (const DataError& error) {
          EXPECT_THAT(error.what(), HasSubstr("truncated.tif"));
          throw;
        }
      },
      DataError);
}

TEST(DemReaderTest, MissingBandAndOversizedGridAreRefused) {
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  DemSource terrain = config(lanjaron());
  terrain.band = 2;
  EXPECT_THROW(probe_dem(terrain, frame), DataError);
  terrain.band = 1;
  terrain.resolution_m = 0.5;
  try {
    probe_dem(terrain, frame);
    FAIL();
  } catch (const DataError& error) {
    EXPECT_THAT(error.what(), HasSubstr("raise terrain.resolution_m"));
  }
}

}  // namespace
}  // namespace littoral::terrain
