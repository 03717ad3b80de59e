#pragma once
// The scene: what a scene file says once it has been read and validated (scene_reader.hpp).
// Every key, its unit and valid range is documented in docs/scene-file.md.

#include "core/positions.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace littoral {

enum class VerticalDatum { kEllipsoid, kEgm96 };
enum class Resampling { kNearest, kBilinear, kCubic };
enum class ImageKind { kRange, kVisual };

// A rectangle in the scene frame (metres, x east, y north).
struct LocalWindow {
  double x_min_m = 0.0;
  double y_min_m = 0.0;
  double x_max_m = 0.0;
  double y_max_m = 0.0;
};

struct TerrainConfig {
  // Exactly one of dem and package. A DEM is read through GDAL; a package is what `littoral
  // prep` wrote (package/manifest.hpp), whose grid, datum and anchor are fixed.
  std::string dem;                      // absolute path, or a GDAL virtual path (/vsi...)
  std::optional<std::string> package;   // directory, http(s) URL or GDAL virtual path
  int band = 1;                         // 1-based raster band holding elevation
  std::optional<std::string> src_srs;   // CRS of the DEM when the file has none or a wrong one
  VerticalDatum vertical_datum = VerticalDatum::kEllipsoid;
  double height_offset_m = 0.0;         // added to every height after the datum conversion
  std::optional<double> resolution_m;   // grid spacing in the scene frame; default: native
  Resampling resampling = Resampling::kBilinear;
  std::optional<LocalWindow> window;    // default: the DEM's whole footprint
  // Land cover for the clipmap's prepared package (with a DEM): a class raster and the legend
  // (built-in name or CSV path) mapping its codes onto material classes.
  std::optional<std::string> lcc;
  std::optional<std::string> legend;
};

enum class TerrainRenderer { kClipmap, kReference };
// Which finer clipmap levels a high viewer skips (render/clipmap_renderer.hpp).
enum class LevelDrop { kNone, kPixel, kExtent };

struct RenderConfig {
  TerrainRenderer terrain = TerrainRenderer::kClipmap;
  int clipmap_n = 255;                  // samples a level side, 2^k - 1 in [63, 1023]
  std::optional<int> clipmap_levels;    // default: enough to cover the terrain from each sensor
  LevelDrop clipmap_level_drop = LevelDrop::kPixel;
};

struct SunConfig {
  double azimuth_deg = 135.0;   // clockwise from true north
  double elevation_deg = 45.0;  // above the horizon
};

struct SensorConfig {
  std::string name;  // unique; used in output file names
  int width_px = 640;
  int height_px = 480;
  double fov_x_deg = 60.0;  // full horizontal field of view of the pinhole camera
  double near_m = 1.0;      // nothing nearer than this is seen
  double max_range_m = 100000.0;  // nothing farther than this is seen
  std::variant<GeodeticPosition, LocalPosition> position;
  Attitude attitude;
};

struct OutputConfig {
  std::vector<ImageKind> images{ImageKind::kRange, ImageKind::kVisual};
  bool exr = true;
  bool png = true;
  bool sidecar = true;
  std::optional<double> range_png_min_m;  // colour scale of the range preview; default: data
  std::optional<double> range_png_max_m;

  bool wants(ImageKind kind) const {
    for (const ImageKind image : images) {
      if (image == kind) return true;
    }
    return false;
  }
};

struct Scene {
  std::filesystem::path source_file;  // absolute path of the scene file
  std::string name;
  std::uint64_t seed = 0;
  double time_s = 0.0;
  GeodeticPosition anchor;  // origin of the scene frame
  TerrainConfig terrain;
  RenderConfig render;
  SunConfig sun;
  std::vector<SensorConfig> sensors;
  OutputConfig output;
};

}  // namespace littoral
