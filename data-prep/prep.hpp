#pragma once
// `littoral prep`: elevation and land-cover rasters (any format and CRS GDAL reads, one file or
// many) become a terrain package (package/manifest.hpp) on a grid of the scene frame:
//  1. every input is warped (GDAL, exact transforms) onto one grid of the transverse Mercator at
//     the anchor, at the finest DEM's native resolution there unless told otherwise; several DEMs
//     mosaic (later ones win where they overlap); scale/offset and units become metres;
//  2. no-data pixels are labelled into connected components: holes up to fill_max_px pixels are
//     filled (GDAL's fill-nodata), larger interior holes stay no data, and no-data that reaches
//     the edge of the data is taken as open sea;
//  3. the water mask is the user's mask if given, else the land-cover water classes plus the
//     open-sea no-data; elevation <= 0 alone never makes water (polders, dry lake beds);
//  4. bathymetry, where given, fills the water and blends into the land over coast_blend_px;
//  5. land-cover codes are remapped through a legend to material classes; codes the legend lacks
//     are an error that lists them with pixel counts;
//  6. Cloud Optimized GeoTIFFs with overviews down to one tile and manifest.json are written into
//     a staging directory that is renamed to the output only when everything succeeded.

#include "core/scene.hpp"
#include "data-prep/progress.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace littoral::prep {

enum class ClassResampling { kNearest, kMode };

struct PrepOptions {
  std::vector<std::string> dems;               // at least one
  std::optional<std::string> bathymetry;       // a coarse topo-bathy grid under the DEMs
  std::optional<std::string> lcc;              // land-cover classes
  std::optional<std::string> legend;           // required with lcc: built-in name or CSV file
  std::optional<std::string> water_mask;       // user mask: 0 land, 255 not covered, else water
  std::optional<std::string> src_srs;          // CRS for inputs that carry none
  std::string licence;                         // licence note recorded for every source
  GeodeticPosition anchor;
  std::optional<double> resolution_m;          // default: finest DEM's native resolution
  Resampling elevation_resampling = Resampling::kBilinear;
  ClassResampling class_resampling = ClassResampling::kNearest;
  std::string vertical_datum = "egm96";        // what the DEM heights are above
  std::uint64_t max_cells = 400'000'000;       // refuse larger packages
  int fill_max_px = 64;                        // holes up to this area are filled
  int coast_blend_px = 8;                      // bathymetry blend width at the coast
  std::filesystem::path out;
};

// Counts of what prep did; also recorded in the manifest.
struct PrepReport {
  int width_px = 0;
  int height_px = 0;
  double resolution_m = 0.0;
  std::uint64_t holes_filled = 0, hole_px_filled = 0;
  std::uint64_t holes_left = 0, hole_px_left = 0;
  std::uint64_t open_sea_px = 0;               // no data taken as open sea
  std::uint64_t water_px = 0;
  std::uint64_t blended_px = 0;
  nlohmann::json manifest;
};

// Every input and option is checked before anything is written; bad input throws InputError or
// DataError naming the file or option, and leaves nothing behind.
PrepReport run_prep(const PrepOptions& options, Progress& progress);

}  // namespace littoral::prep
