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

#include "data-prep/prep_options.hpp"
#include "data-prep/progress.hpp"

namespace littoral::prep {

// Every input and option is checked before anything is written; bad input throws InputError or
// DataError naming the file or option, and leaves nothing behind.
PrepReport run_prep(const PrepOptions& options, Progress& progress);

// What prep writes, as a number that grows whenever a package gains something (2: the levels'
// height errors; 3: per tile too); a render's cached package from an older prep is prepared again.
inline constexpr int kPrepRevision = 3;

}  // namespace littoral::prep
