#pragma once
// Reads a DEM that GDAL can open (any format and CRS) into the scene's map frame: the chosen
// band is warped (GDAL's warper, exact per-pixel transforms) onto a regular grid of the
// transverse Mercator at the anchor, its scale/offset and units applied, then converted to
// heights above the ellipsoid (EGM96 geoid added where the scene says so) plus the scene's
// offset. Every failure is a DataError naming the file.

#include "terrain/dem_source.hpp"
#include "geo/scene_frame.hpp"
#include "terrain/dem_grid.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace littoral::terrain {

// The largest grid the reference renderer meshes (nodes); larger requests are refused.
inline constexpr std::size_t kMaxGridNodes = std::size_t{4096} * 4096;

struct DemInfo {
  std::string path;
  int width_px = 0;
  int height_px = 0;
  int band_count = 0;
  std::string crs_name;
  std::string data_type;
  std::optional<double> nodata;
  double scale = 1.0;           // raw value * scale + offset = value in `unit`
  double offset = 0.0;
  std::string unit;             // as the file says; empty when it says nothing
  double metres_per_unit = 1.0;
  double native_resolution_m = 0.0;  // source pixel size in the map frame near the anchor
  LocalWindow footprint;             // bounding box of the raster in the map frame
  // The grid that read_dem() produces for the scene:
  LocalWindow window;
  double spacing_m = 0.0;
  int grid_width = 0;
  int grid_height = 0;
};

// Opens the DEM and works out everything read_dem() will do, without reading pixels.
DemInfo probe_dem(const DemSource& terrain, const geo::SceneFrame& frame);

// The CRS littoral prep gives the raster at `path`: `src_srs` only where the file has none of
// its own (a file's own CRS wins there, unlike in probe_dem and read_dem, where src_srs
// overrides it). Throws DataError when the file cannot be opened.
std::optional<std::string> prep_src_srs(const std::string& path, const std::optional<std::string>& src_srs);

DemGrid read_dem(const DemSource& terrain, const geo::SceneFrame& frame);

}  // namespace littoral::terrain
