#pragma once
// How far each clipmap level's surface stands from the package's full-resolution one, recorded
// in the manifest for the range-error budget (docs/design.md, "Terrain"; clipmap/range_error.hpp).
// The clipmap draws level l through vertices every 2^l cells of level 0, each taking the
// bilinear value of the package's level l (its 2^l-averaged overview), or of its coarsest level
// beyond the pyramid (clipmap/level_store.hpp); between vertices the surface is their bilinear
// blend. The error of level l at a level-0 cell is that surface there minus the cell's own
// height; its p95 and RMS are taken over the land cells of every `stride`-th row and column
// (water, no data, and cells where a vertex around them has no data left out; a vertex takes
// the bilinear weights of its valid cells only, as the level store's do). Level 0's is zero by
// construction. Plain C++ over rows that the caller reads (prep reads them from the COGs).

#include "package/manifest.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace littoral::prep {

// The elevation pyramid as rows: level 0 first, each level half the one before (exactly).
struct PyramidRows {
  std::vector<std::pair<int, int>> sizes;  // width, height per level
  // Row `row` of level `level` into `out` (its width); NaN = no data.
  std::function<void(int level, int row, std::span<float> out)> elevation;
  // Row `row` of level 0's water mask (package::kWater*); empty: every cell is land.
  std::function<void(int row, std::span<std::uint8_t> out)> water;
};

// The errors of clipmap levels 0 .. levels - 1 (cells of cell_m 2^l) over the samples every
// `stride` cells of level 0 (level 0's cells are cell_m); the list ends before the first level
// with no sample (every one of its vertices around them without data: no triangle drawn). With
// them, in the same pass over level 0, the median over the same land samples (those off the
// grid's edges) of level 0's slope by central differences, degrees: the slope a sensor's rays
// mostly meet (range_error.hpp adds it to their grazing angle).
// Each level's p95 and largest error are also taken per tile of a grid of `tiles` x `tiles`
// (fewer where level 0 has fewer cells a side) cut from level 0 as evenly as its cells go, so
// that the range-error budget sees where the relief is (a plain next to a cliff).
struct HeightErrorSurvey {
  std::vector<package::LevelHeightError> levels;
  double median_slope_deg = 0.0;
  int tile_columns = 0, tile_rows = 0;
};
inline constexpr int kHeightErrorTiles = 8;
HeightErrorSurvey survey_height_errors(const PyramidRows& pyramid, double cell_m, int levels,
                                       int stride, int tiles = kHeightErrorTiles);

// The stride that keeps a width x height level 0's samples at or under `max_samples`.
int sample_stride(int width, int height, std::int64_t max_samples);

// Clipmap levels until one level's vertex spacing spans the whole level 0.
int height_error_levels(int width, int height);

}  // namespace littoral::prep
