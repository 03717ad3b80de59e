#pragma once
// The terrain package: what `littoral prep` writes and the clipmap streams. A directory (or URL
// prefix) with three Cloud Optimized GeoTIFFs on one grid of the scene frame, each with internal
// overviews that halve the resolution level by level down to a single tile, and manifest.json.
// Layers:
//   elevation.tif  Float32 metres, NaN = no data (vertical datum recorded in the manifest)
//   classes.tif    UInt8 material class (lcc/material_class.hpp), 255 = no class
//   water.tif      UInt8 water mask: 0 land, 1 water, 255 no data
// The manifest also records provenance, the nodata policy and how the water mask was decided;
// the reader needs only the part parsed into PackageManifest, and each layer file's size and
// SHA-256 against which the package is checked when opened (file_check.hpp).

#include "core/positions.hpp"
#include "package/file_check.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace littoral::package {

inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kFormatName = "littoral-terrain-package";
inline constexpr int kFormatVersion = 1;
inline constexpr int kMaxHeightErrorTiles = 64;  // a side of the height errors' tile grid

enum class Layer { kElevation, kClasses, kWater };
inline constexpr std::array kLayers = {Layer::kElevation, Layer::kClasses, Layer::kWater};
const char* layer_name(Layer layer);   // "elevation", "classes", "water"
const char* layer_file(Layer layer);   // "elevation.tif", ...

inline constexpr std::uint8_t kWaterLand = 0;
inline constexpr std::uint8_t kWaterWater = 1;
inline constexpr std::uint8_t kWaterNoData = 255;

struct LevelSize {
  int width_px = 0;
  int height_px = 0;
  double resolution_m = 0.0;
};

// How far clipmap level l's surface (cells cell_m = level 0's times 2^l) stands from the
// package's full-resolution one over its land cells (data-prep/height_error.hpp).
struct LevelHeightError {
  double cell_m = 0.0;
  double p95_m = 0.0;
  double rms_m = 0.0;
  double max_m = 0.0;
  std::int64_t samples = 0;
  // The same per tile of the manifest's tile grid (row-major from the north-west; NaN where a
  // tile holds no sample of this level); empty in packages prepared before the manifest had
  // them.
  std::vector<double> tile_p95_m, tile_max_m;
};

struct PackageManifest {
  GeodeticPosition anchor;
  std::string vertical_datum;                // "egm96" or "ellipsoid": what elevation is above
  std::array<double, 6> geotransform{};      // level 0, in the scene frame (x east, y north)
  std::vector<LevelSize> levels;             // level 0 = full resolution
  bool has_classes = false;
  std::string legend;                        // legend name; empty without classes
  // Each layer file's size and SHA-256 (layers.<name>.bytes, .sha256); empty in packages
  // prepared before the manifest carried them.
  std::array<std::optional<FileRecord>, 3> files{};
  // Clipmap levels 0, 1, ... (height_error.levels); empty in packages prepared before the
  // manifest carried them.
  std::vector<LevelHeightError> height_errors;
  int height_error_stride_px = 0;            // the samples' stride in level-0 cells
  double height_error_slope_deg = 0.0;       // the samples' median slope (height_error.slope_p50_deg)
  // The tiles of the levels' tile errors: level 0's cells cut into columns x rows as evenly as
  // they go (height_error.tiles); 0 x 0 without them.
  int height_error_tile_columns = 0, height_error_tile_rows = 0;
  nlohmann::json document;                   // the whole manifest as written
};

nlohmann::json to_json(const PackageManifest& manifest);
// Throws DataError naming `source` when the document is not a package manifest this reader knows.
PackageManifest manifest_from_json(const nlohmann::json& document, const std::string& source);

}  // namespace littoral::package
