#pragma once
// Helpers for the prep tests: run prep into a fresh directory, read a package layer, run the
// gdalwarp command line for comparison.

#include "data-prep/prep.hpp"
#include "support/test_paths.hpp"
#include "terrain/detail/gdal_support.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace littoral::prep::test {

inline std::string data(const std::string& relative) {
  return (littoral::test::data_dir() / relative).string();
}
inline std::string lanjaron_dem() { return data("lanjaron/cnig_mdt_lanjaron_25m.tif"); }
inline std::string lanjaron_clc() { return data("lanjaron/clc2018_lanjaron_25m.tif"); }
inline GeodeticPosition lanjaron_anchor() { return {36.958, -3.459, 0.0}; }

// Options writing into a fresh directory named after the test.
PrepOptions options_for(const std::string& test_name, std::vector<std::string> dems,
                        GeodeticPosition anchor);

PrepReport run_quietly(const PrepOptions& options);

// The Lanjaron DTM with its CORINE land cover, prepared into a fresh package for `test_name`;
// returns the package directory.
std::string prepare_lanjaron_with_land_cover(const std::string& test_name);

// Kilauea's 30 m DEM with the ETOPO5 topography-bathymetry under it (the coastal demo's terrain,
// anchored at kilauea_anchor()), prepared into a fresh package for `test_name`; returns it.
inline GeodeticPosition kilauea_anchor() { return {19.30, -155.20, 0.0}; }
std::string prepare_kilauea_coast(const std::string& test_name);

template <class T>
struct Raster {
  int width = 0;
  int height = 0;
  std::vector<T> values;
  const T& at(int column, int row) const {
    return values[static_cast<std::size_t>(row) * width + column];
  }
};

Raster<float> read_float(const std::string& path, int overview = -1);
Raster<double> read_double(const std::string& path);

// Runs the gdalwarp command line with the package's grid; returns the output path.
std::string gdalwarp_like_package(const PrepReport& report, const std::string& source,
                                  const std::string& resampling, const std::string& type,
                                  const std::filesystem::path& out);

}  // namespace littoral::prep::test
