// prep's handling of where values sit and where they come from: gridline- and pixel-registered
// GMT/netCDF grids, several DEMs mosaicked, and a user-given water mask.

#include "data-prep/prep_fixtures.hpp"
#include "package/manifest.hpp"
#include "lcc/material_class.hpp"
#include "geo/scene_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace littoral::prep::test {
namespace {

std::string layer(const PrepOptions& options, package::Layer which) {
  return (options.out / package::layer_file(which)).string();
}

// Anchors a package on the centre of source pixel (column, row) of a lon/lat grid and checks the
// four package cells around the anchor against bilinear interpolation of the source at their
// centres, computed here from the source pixels with the pixel centre where the file's
// registration puts it. A half-cell registration error would be off by half the step to the
// neighbours, far beyond the tolerance.
void expect_registered(const std::string& name, const std::string& path, int column, int row) {
  auto source = terrain::detail::open_raster(path);
  double gt[6];
  ASSERT_EQ(source->GetGeoTransform(gt), CE_None);
  float block[9];
  ASSERT_EQ(source->GetRasterBand(1)->RasterIO(GF_Read, column - 1, row - 1, 3, 3, block, 3, 3,
                                               GDT_Float32, 0, 0), CE_None);
  const double lon = gt[0] + (column + 0.5) * gt[1], lat = gt[3] + (row + 0.5) * gt[5];
  PrepOptions options = options_for(name, {path}, {lat, lon, 0.0});
  options.src_srs = "EPSG:4326";
  options.resolution_m = 1000.0;
  const PrepReport report = run_quietly(options);
  const auto elevation = read_float(layer(options, package::Layer::kElevation));
  const auto& pgt = report.manifest.at("geotransform");
  const int c0 = static_cast<int>(std::lround(-pgt[0].get<double>() / report.resolution_m));
  const int r0 = static_cast<int>(std::lround(pgt[3].get<double>() / report.resolution_m));
  const geo::SceneFrame frame(options.anchor);
  for (int dr = -1; dr <= 0; ++dr) {
    for (int dc = -1; dc <= 0; ++dc) {
      const double half = report.resolution_m / 2;
      const auto p = frame.to_geodetic({(2 * dc + 1) * half, -(2 * dr + 1) * half, 0.0});
      // Position in the 3 x 3 block, in pixels from its first pixel centre.
      const double x = 1.0 + (p.lon_deg - lon) / gt[1], y = 1.0 + (p.lat_deg - lat) / gt[5];
      const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
      const double fx = x - i, fy = y - j;
      auto at = [&](int a, int b) { return double{block[b * 3 + a]}; };
      const double expected = (1 - fy) * ((1 - fx) * at(i, j) + fx * at(i + 1, j)) +
                              fy * ((1 - fx) * at(i, j + 1) + fx * at(i + 1, j + 1));
      EXPECT_NEAR(elevation.at(c0 + dc, r0 + dr), expected, 0.05)
          << name << ": cell " << dc << "," << dr << " near pixel " << column << "," << row;
    }
  }
}

TEST(PrepSourcesTest, GridlineRegisteredGridKeepsItsNodes) {
  // node_offset = 0: values sit on the nodes 0, 1/3, ... 10 degrees; GDAL moves the box out.
  expect_registered("gridline", data("gulf_of_guinea/srtm15_20m_holes.grd"), 3, 3);
}

TEST(PrepSourcesTest, PixelRegisteredGridKeepsItsCellCentres) {
  // node_offset = 1: values are cell centres of the -6..20 E, 35..52 N box.
  expect_registered("pixel", data("france_italy/etopo2_france_italy.nc"), 300, 200);
}

TEST(PrepSourcesTest, TwoHalvesMosaicIntoTheWhole) {
  const auto dir = littoral::test::fresh_output_dir("prep/mosaic_halves");
  const std::string west = (dir / "west.tif").string(), east = (dir / "east.tif").string();
  const std::string dem = lanjaron_dem();
  ASSERT_EQ(std::system(("gdal_translate -q -srcwin 0 0 247 745 '" + dem + "' '" + west + "'").c_str()), 0);
  ASSERT_EQ(std::system(("gdal_translate -q -srcwin 237 0 237 745 '" + dem + "' '" + east + "'").c_str()), 0);
  PrepOptions whole = options_for("mosaic_whole", {dem}, lanjaron_anchor());
  PrepOptions halves = options_for("mosaic_halves_package", {west, east}, lanjaron_anchor());
  const PrepReport a = run_quietly(whole);
  const PrepReport b = run_quietly(halves);
  ASSERT_EQ(a.manifest["geotransform"], b.manifest["geotransform"]);
  const auto x = read_float(layer(whole, package::Layer::kElevation));
  const auto y = read_float(layer(halves, package::Layer::kElevation));
  std::size_t differing = 0, with_data = 0;
  for (std::size_t k = 0; k < x.values.size(); ++k) {
    ASSERT_EQ(std::isnan(x.values[k]), std::isnan(y.values[k])) << "pixel " << k;
    if (std::isnan(x.values[k])) continue;
    ++with_data;
    differing += std::abs(x.values[k] - y.values[k]) > 1e-3f;
  }
  // Only the cells whose bilinear kernel straddles the east half's western edge may differ.
  EXPECT_LT(differing, with_data / 200) << differing << " of " << with_data;
  EXPECT_EQ(b.manifest["sources"].size(), 2u);
}

TEST(PrepSourcesTest, UserWaterMaskOverridesEverythingElse) {
  // The mask: GlobCover's water class (210) of the Madagascar raster, as 1, the rest 0.
  const auto dir = littoral::test::fresh_output_dir("prep/user_mask_raster");
  const std::string mask = (dir / "mask.tif").string();
  const std::string cover = data("madagascar/mad_globcover2009.tif");
  ASSERT_EQ(std::system(("gdal_translate -q -a_nodata none '" + cover + "' '" + mask + "'").c_str()), 0);
  {
    auto dataset = terrain::detail::open_raster(cover);
    const int w = dataset->GetRasterXSize(), h = dataset->GetRasterYSize();
    std::vector<std::uint8_t> codes(static_cast<std::size_t>(w) * h);
    ASSERT_EQ(dataset->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, codes.data(), w, h,
                                                  GDT_Byte, 0, 0), CE_None);
    for (auto& code : codes) code = code == 210 ? 1 : 0;
    GDALDataset* out = GDALDataset::Open(mask.c_str(), GDAL_OF_RASTER | GDAL_OF_UPDATE);
    ASSERT_NE(out, nullptr);
    ASSERT_EQ(out->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, codes.data(), w, h, GDT_Byte,
                                              0, 0), CE_None);
    GDALClose(out);
  }
  PrepOptions options = options_for("user_mask", {data("madagascar/mad_elev_laborde.tif")},
                                    {-16.57, 49.72, 0.0});
  options.lcc = cover;
  options.legend = "globcover2009";
  options.water_mask = mask;
  const PrepReport report = run_quietly(options);
  EXPECT_EQ(report.manifest["water_mask"]["from"], "user mask");
  const auto water = read_float(layer(options, package::Layer::kWater));
  const auto classes = read_float(layer(options, package::Layer::kClasses));
  std::size_t water_px = 0;
  for (std::size_t k = 0; k < water.values.size(); ++k) {
    if (classes.values[k] == lcc::kNoMaterial) continue;  // outside the land-cover raster
    const bool sea = classes.values[k] == float(lcc::Material::kSeaWater);
    ASSERT_EQ(water.values[k] == package::kWaterWater, sea) << "pixel " << k;
    water_px += sea;
  }
  EXPECT_GT(water_px, 30000u);
}

}  // namespace
}  // namespace littoral::prep::test
