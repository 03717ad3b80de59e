#pragma once
// A raster band as a source for the scene frame: its CRS (or the one the user gives), its
// geotransform, value scaling and units, and where it lies in the map frame (outline, bounding
// box, native resolution near the anchor). Shared by the DEM reader and terrain preparation.

#include "terrain/dem_source.hpp"
#include "geo/scene_frame.hpp"
#include "terrain/detail/gdal_support.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace littoral::terrain::detail {

using MapPoint = std::array<double, 2>;

struct RasterSource {
  std::string path;
  DatasetPtr dataset;
  int band = 1;
  int width_px = 0;
  int height_px = 0;
  int band_count = 0;
  std::string crs_name;
  std::string crs_definition;   // WKT of the CRS used (the file's, src_srs, or inferred)
  // The file has no CRS but CF longitude and latitude axes in degrees: read as WGS 84 (the
  // warps then assign crs_definition, as they do src_srs).
  bool crs_inferred = false;
  std::string data_type;
  std::optional<double> nodata;
  double scale = 1.0;           // raw value * scale + offset = value in `unit`
  double offset = 0.0;
  std::string unit;             // as the file says; empty when it says nothing
  double metres_per_unit = 1.0;
  std::array<double, 6> geotransform{};
  double native_resolution_m = 0.0;  // pixel size in the map frame near the anchor
  LocalWindow footprint;             // bounding box in the map frame
  std::vector<MapPoint> outline;     // the raster's edge in the map frame, counter-clockwise or not
};

enum class ValueKind { kHeight, kClass };

// Opens `path` and works out everything above. Heights must carry a length unit (m, km, ft);
// class rasters are taken as they are. Throws DataError naming the file.
RasterSource open_raster_source(const std::string& path, int band,
                                const std::optional<std::string>& src_srs,
                                const geo::SceneFrame& frame, ValueKind kind);

// Metres per unit of a vertical unit name as GDAL drivers spell it; nullopt when unknown.
std::optional<double> metres_per_unit(std::string unit);

// Whether a map-frame point lies inside the outline (even-odd rule).
bool outline_contains(const std::vector<MapPoint>& outline, double x, double y);

// GDAL command-line style argument vector; the strings must outlive the result.
std::vector<char*> to_argv(std::vector<std::string>& args);

}  // namespace littoral::terrain::detail
