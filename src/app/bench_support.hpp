#pragma once
// What `littoral bench clipmap` measures besides time: the range error of a clipmap image
// against the reference renderer's, the height of the surface each pixel sees above the
// full-resolution DEM, the clipmap's own triangles as a static mesh (the bare-draw floor: the
// same triangles rasterised from a vertex buffer by the reference renderer), order statistics.

#include "clipmap/layout.hpp"
#include "clipmap/level_store.hpp"
#include "output/frame_images.hpp"
#include "render/view.hpp"
#include "terrain/dem_grid.hpp"
#include "terrain/terrain_mesh.hpp"

#include <vector>

namespace littoral::app {

double median(std::vector<double> values);
double percentile(std::vector<double> values, double p);  // p in [0, 1], nearest rank below

struct RangeError {
  double rms_m = 0.0, max_m = 0.0, over_1m_share = 0.0;
  std::size_t holes = 0;  // pixels with a reference range and none in the test image
};
RangeError range_error(const output::FrameImages& reference, const output::FrameImages& test);

// What each pixel of a sensor sees over its whole footprint, from a reference image rendered k
// times finer each way (k x k rays spread evenly across each pixel): the mean range of the rays
// that hit (NaN unless all do: a range sensor's pixel on a silhouette has no one mean) and the
// nearest (a first return; NaN where none hits).
struct FootprintRanges {
  std::vector<float> mean_m, nearest_m;
};
FootprintRanges footprint_ranges(const output::FrameImages& supersampled, int k);

// |test - reference| over the pixels where both have a range: p50, p95, p99 and the share over
// 1 m (pixels: how many).
struct ErrorPercentiles {
  double p50_m = 0.0, p95_m = 0.0, p99_m = 0.0, over_1m_share = 0.0;
  std::size_t pixels = 0;
};
ErrorPercentiles error_percentiles(const std::vector<float>& reference, const std::vector<float>& test);

// RMS over the pixels with a range of (height of the seen point - the DEM's bilinear height at
// its map position), metres; pixels outside the grid or over its no-data are left out.
double height_rms_m(const output::FrameImages& images, const render::SensorView& view,
                    const geo::SceneFrame& frame, const terrain::DemGrid& dem);

// The triangles of `levels` (all their regions; ENU from the store's texels) as a mesh the
// reference renderer draws: the clipmap's own triangles, less the degenerate ring ones; those
// with a no-data vertex are degenerate here, as in the clipmap.
terrain::TerrainMesh clipmap_mesh(const std::vector<clipmap::LevelLayout>& levels, int n,
                                  clipmap::LevelStore& store);

}  // namespace littoral::app
