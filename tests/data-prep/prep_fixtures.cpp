#include "data-prep/prep_fixtures.hpp"

#include "core/error.hpp"

#include <cstdio>
#include <cstdlib>

namespace littoral::prep::test {

PrepOptions options_for(const std::string& test_name, std::vector<std::string> dems,
                        GeodeticPosition anchor) {
  PrepOptions options;
  options.dems = std::move(dems);
  options.anchor = anchor;
  options.out = littoral::test::fresh_output_dir("prep/" + test_name) / "package";
  return options;
}

PrepReport run_quietly(const PrepOptions& options) {
  Progress progress(false);
  return run_prep(options, progress);
}

std::string prepare_lanjaron_with_land_cover(const std::string& test_name) {
  PrepOptions options = options_for(test_name, {lanjaron_dem()}, lanjaron_anchor());
  options.lcc = lanjaron_clc();
  options.legend = "corine";
  run_quietly(options);
  return options.out.string();
}

std::string prepare_kilauea_coast(const std::string& test_name) {
  PrepOptions options = options_for(test_name, {data("kilauea/kilauea_utm_30m.nc")}, kilauea_anchor());
  options.bathymetry = data("hawaii/etopo5_npacific_hawaii_0to360.nc");
  options.src_srs = "EPSG:4326";  // for the ETOPO grid, which has no CRS of its own
  run_quietly(options);
  return options.out.string();
}

template <class T>
Raster<T> read_raster(const std::string& path, GDALDataType type, int overview) {
  auto dataset = terrain::detail::open_raster(path);
  GDALRasterBand* band = dataset->GetRasterBand(1);
  if (overview >= 0) band = band->GetOverview(overview);
  if (!band) throw DataError(path, "lacks the overview");
  Raster<T> raster;
  raster.width = band->GetXSize();
  raster.height = band->GetYSize();
  raster.values.resize(static_cast<std::size_t>(raster.width) * raster.height);
  if (band->RasterIO(GF_Read, 0, 0, raster.width, raster.height, raster.values.data(),
                     raster.width, raster.height, type, 0, 0) != CE_None) {
    throw DataError(path, "cannot be read");
  }
  return raster;
}

Raster<float> read_float(const std::string& path, int overview) {
  return read_raster<float>(path, GDT_Float32, overview);
}

Raster<double> read_double(const std::string& path) {
  return read_raster<double>(path, GDT_Float64, -1);
}

std::string gdalwarp_like_package(const PrepReport& report, const std::string& source,
                                  const std::string& resampling, const std::string& type,
                                  const std::filesystem::path& out) {
  const auto& extent = report.manifest.at("grid").at("extent_local_m");
  char command[2048];
  std::snprintf(command, sizeof command,
                "gdalwarp -q -overwrite -t_srs '%s' -te %.17g %.17g %.17g %.17g -ts %d %d -r %s "
                "-et 0 -ot %s %s '%s' '%s'",
                report.manifest.at("crs").at("proj").get<std::string>().c_str(),
                extent.at("x_min").get<double>(), extent.at("y_min").get<double>(),
                extent.at("x_max").get<double>(), extent.at("y_max").get<double>(),
                report.width_px, report.height_px, resampling.c_str(), type.c_str(),
                type == "Float32" ? "-dstnodata nan" : "", source.c_str(), out.c_str());
  if (std::system(command) != 0) throw RuntimeFailure(std::string("failed: ") + command);
  return out.string();
}

}  // namespace littoral::prep::test
