#pragma once
// A sensor frame's range image as a GIS raster (docs/outputs.md, "GeoTIFF"): every pixel's
// surface point (the range along the pixel's central ray) binned into a north-up grid in the
// UTM zone of the scene's anchor, each cell the mean height above the WGS 84 ellipsoid and the
// mean range of the points in it (NaN where none fell). The cell is the median pixel footprint
// (range / focal length in pixels), on multiples of itself; an oblique view, whose points spread
// towards the horizon, gets coarser cells so that the grid has at most four cells a pixel. Meant
// for views near nadir: off nadir the grid has holes behind relief and its resolution falls with
// distance. Written as a Cloud Optimized GeoTIFF through GDAL. Plain C++.

#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace littoral::points {

struct HeightRaster {
  int width = 0, height = 0;
  double west_m = 0.0, north_m = 0.0;  // the top-left corner, UTM metres
  double cell_m = 0.0;
  int epsg = 0;                        // 326zz / 327zz (UPS: 32661 / 32761)
  std::vector<float> height_m;         // rows from the north; NaN: no point
  std::vector<float> range_m;
  std::size_t points = 0;              // pixels binned
};

// Degrees between the sensor's optical axis and the local downward vertical.
double off_nadir_deg(const geo::SceneFrame& frame, const geo::SensorPose& pose);

// Empty (width 0) when no pixel sees a surface.
HeightRaster height_raster(std::span<const float> range_m, const geo::PinholeIntrinsics& intrinsics,
                           const geo::SensorPose& pose, const geo::SceneFrame& frame);

// A two-band float32 COG (band 1 height, band 2 range; nodata NaN) with `description` in its
// metadata; throws RuntimeFailure naming the file when GDAL cannot write it.
void write_height_geotiff(const std::filesystem::path& path, const HeightRaster& raster,
                          const std::string& description);

}  // namespace littoral::points
