// Bad input to prep: one clear message naming the file or option, and nothing written.

#include "core/error.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "terrain/raster_fixtures.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace littoral::prep::test {
namespace {

using ::testing::HasSubstr;

// Runs prep expecting an InputError; returns its message after checking nothing was written.
std::string refusal(const PrepOptions& options) {
  std::string message = "no error";
  try {
    run_quietly(options);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(options.out)) << message;
  for (const auto& entry : std::filesystem::directory_iterator(options.out.parent_path())) {
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr("partial")));
  }
  return message;
}

TEST(PrepInputTest, MissingFileIsNamed) {
  const auto options = options_for("missing", {data("lanjaron/nope.tif")}, lanjaron_anchor());
  EXPECT_THAT(refusal(options), HasSubstr("nope.tif: cannot be read as a raster"));
}

TEST(PrepInputTest, TruncatedFileIsRefused) {
  const auto dir = littoral::test::fresh_output_dir("prep/truncated_input");
  const auto truncated = dir / "truncated.tif";
  {
    std::ifstream in(lanjaron_dem(), std::ios::binary);
    std::vector<char> head(200000);
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    std::ofstream out(truncated, std::ios::binary);
    out.write(head.data(), in.gcount());
  }
  const auto options = options_for("truncated", {truncated.string()}, lanjaron_anchor());
  EXPECT_THAT(refusal(options), HasSubstr("truncated.tif"));
}

TEST(PrepInputTest, CorruptFileIsRefused) {
  const auto path = littoral::test::write_text_file("prep/corrupt_input", "corrupt.tif",
                                                    "II*\0 this is not a TIFF");
  const auto options = options_for("corrupt", {path.string()}, lanjaron_anchor());
  EXPECT_THAT(refusal(options), HasSubstr("corrupt.tif: cannot be read as a raster"));
}

// A projected grid with no CRS (a GeoTIFF in metres, nothing saying what they are) is refused.
TEST(PrepInputTest, NoCrsAsksForSrcSrs) {
  const std::filesystem::path dir = littoral::test::fresh_output_dir("prep/no_crs_input");
  const littoral::test::RasterSpec spec{8, 8, {450000.0, 30.0, 0.0, 4090000.0, 0.0, -30.0}, "",
                                        GDT_Float32, {}, 1.0, 0.0, ""};
  littoral::test::write_geotiff(dir / "no_crs.tif", spec, std::vector<double>(64, 800.0));
  const auto options = options_for("no_crs", {(dir / "no_crs.tif").string()}, lanjaron_anchor());
  const std::string message = refusal(options);
  EXPECT_THAT(message, HasSubstr("no_crs.tif: has no coordinate reference system"));
  EXPECT_THAT(message, HasSubstr("--src-srs"));
}

// A netCDF grid without a CRS whose axes are CF/COARDS longitude and latitude in degrees (GMT's
// grids, ETOPO, GEBCO) is read as geographic WGS 84, as it would be with --src-srs EPSG:4326:
// the same package, and the manifest says where its CRS came from.
TEST(PrepInputTest, CfLongitudeLatitudeGridWithoutCrsIsWgs84) {
  auto inferred = options_for("cf_inferred", {data("gulf_of_guinea/srtm15_20m_holes.grd")}, {5.0, 5.0, 0.0});
  auto given = options_for("cf_given", {data("gulf_of_guinea/srtm15_20m_holes.grd")}, {5.0, 5.0, 0.0});
  given.src_srs = "EPSG:4326";
  const PrepReport a = run_quietly(inferred), b = run_quietly(given);
  EXPECT_EQ(a.width_px, b.width_px);
  EXPECT_EQ(a.height_px, b.height_px);
  const Raster<float> ea = read_float((inferred.out / "elevation.tif").string());
  const Raster<float> eb = read_float((given.out / "elevation.tif").string());
  ASSERT_EQ(ea.values.size(), eb.values.size());
  for (std::size_t i = 0; i < ea.values.size(); ++i) {
    ASSERT_TRUE(ea.values[i] == eb.values[i] || (std::isnan(ea.values[i]) && std::isnan(eb.values[i]))) << i;
  }
  EXPECT_TRUE(a.manifest["sources"][0]["crs_from_cf_axes"].get<bool>());
  EXPECT_FALSE(b.manifest["sources"][0]["crs_from_cf_axes"].get<bool>());
  EXPECT_TRUE(b.manifest["sources"][0]["crs_from_src_srs"].get<bool>());
}

TEST(PrepInputTest, LandCoverThatDoesNotOverlapTheDemIsRefused) {
  auto options = options_for("no_overlap", {lanjaron_dem()}, lanjaron_anchor());
  options.lcc = data("madagascar/mad_globcover2009.tif");
  options.legend = "globcover2009";
  EXPECT_THAT(refusal(options), HasSubstr("mad_globcover2009.tif: does not overlap the DEM"));
}

TEST(PrepInputTest, OversizedPackageIsRefused) {
  auto options = options_for("too_big", {lanjaron_dem()}, lanjaron_anchor());
  options.resolution_m = 0.5;
  const std::string message = refusal(options);
  EXPECT_THAT(message, HasSubstr("over the limit of 400000000 cells"));
  EXPECT_THAT(message, HasSubstr("--max-cells"));
}

TEST(PrepInputTest, LegendMissingCodesListsThemWithPixelCounts) {
  auto options = options_for("legend_gap", {lanjaron_dem()}, lanjaron_anchor());
  options.lcc = lanjaron_clc();
  options.legend = littoral::test::write_text_file(
                       "prep/legend_gap_csv", "partial.csv",
                       "code,name,material\n323,Sclerophyllous vegetation,shrubland\n")
                       .string();
  const std::string message = refusal(options);
  EXPECT_THAT(message, HasSubstr("clc2018_lanjaron_25m.tif: has codes that legend"));
  EXPECT_THAT(message, HasSubstr("512 ("));
  EXPECT_THAT(message, HasSubstr(" px)"));
}

TEST(PrepInputTest, ExistingOutputIsNotOverwritten) {
  auto options = options_for("exists", {lanjaron_dem()}, lanjaron_anchor());
  std::filesystem::create_directories(options.out);
  try {
    run_quietly(options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("already exists; prep does not overwrite"));
  }
}

TEST(PrepInputTest, OptionsOutOfRangeAreNamed) {
  auto options = options_for("bad_options", {lanjaron_dem()}, {95.0, 0.0, 0.0});
  EXPECT_THAT(refusal(options), HasSubstr("latitude in [-90, 90]"));
  options.anchor = lanjaron_anchor();
  options.lcc = lanjaron_clc();
  EXPECT_THAT(refusal(options), HasSubstr("--lcc needs --legend"));
  options.lcc.reset();
  options.vertical_datum = "navd88";
  EXPECT_THAT(refusal(options), HasSubstr("--vertical-datum 'navd88'"));
}

}  // namespace
}  // namespace littoral::prep::test
