#pragma once
// The range error a sensor sees through the clipmap's land levels, predicted from each level's
// height error against the package's full-resolution surface (recorded by prep:
// data-prep/height_error.hpp), and the range-error budget that chooses the finest level drawn
// (docs/design.md, "Terrain"). A pixel whose ray meets the surface at grazing angle g, on a
// point drawn by level l, is off by about e_l / sin g of range (e_l: the level's p95 height
// error). Level l draws a point at Chebyshev
// distance d from the levels' centre when d is within its square, (n - 1) / 2 - 1 of its cells,
// and no finer drawn level's square holds it. The prediction is the p95 over the sensor's
// sight lines on the package's data (level_focus.hpp: rays through a 9 x 9 grid of its image,
// met with the plane through the axis's hit for levels on the viewer, marched to the level
// set's surface for levels on the footprint: each placement the one that agreed better with
// the measured errors, docs/bench/README.md, "The range-error budget"); the budget's decision
// takes each level's largest height error instead of its p95. Where prep recorded the largest
// per tile of the package (data-prep/height_error.hpp), the budget takes, for each sight line,
// the largest of the tile it meets and the eight around it (so that a cliff between two sight
// lines is not missed): a plain beside a mountain is judged as a plain. The p95 prediction
// keeps the level's own p95: a tile's p95 at the sight lines' points agreed worse with the
// measured range errors than the whole level's.
// Rays mostly meet slopes that face them: the land's median slope s (recorded by prep) is added
// to each one's angle below the horizontal, g = min(90, elevation + s). The budget drops
// finer levels while the prediction stays within it: fewer vertices, the ranges as good as the
// budget asks. Plain C++.

#include <glm/vec2.hpp>

#include <span>
#include <vector>

namespace littoral::clipmap {

// A sight line's point on the surface, map frame, and the sine of its grazing angle.
struct SightPoint {
  glm::dvec2 map_m{0.0};
  double sin_grazing = 1.0;
};

struct LandErrorModel {
  int n = 255;                             // vertices a side of a level
  double cell_m = 0.0;                     // level 0's cells
  std::vector<double> height_error_m;      // p95 per land level (a level beyond the list: the last)
  std::vector<double> height_error_max_m;  // the largest per land level (the budget's)
  double slope_rad = 0.0;  // the land's median slope, added to each ray's grazing angle
  // The land's data, map frame: sight lines beyond it meet none.
  glm::dvec2 data_min{-1e300}, data_max{1e300};
  // Per land level, its largest height error per tile of a columns x rows grid over the data,
  // row-major from the north-west (NaN: no sample; the level's own then); empty: none recorded.
  int tile_columns = 0, tile_rows = 0;
  std::vector<std::vector<double>> tile_error_max_m;
  bool known() const { return !height_error_m.empty(); }
  double error_m(int level, bool largest = false) const;
  // At map point p: the largest, of its tile and those around it where recorded; the p95, the
  // level's.
  double error_m(int level, bool largest, const glm::dvec2& p) const;
  bool on_data(const glm::dvec2& p) const {
    return p.x >= data_min.x && p.x <= data_max.x && p.y >= data_min.y && p.y <= data_max.y;
  }
};

// The land level that draws map point p, for levels centred at c from `first` to `last`.
int drawing_level(const glm::dvec2& p, const glm::dvec2& c, int first, int last,
                  const LandErrorModel& model);

// The p95 over the sight lines on the land's data of the predicted range error, in metres;
// NaN when none is. `largest`: with each level's largest height error instead of its p95.
double predicted_range_error_m(std::span<const SightPoint> sight, const glm::dvec2& c, int first,
                               int last, const LandErrorModel& model, bool largest = false);

// The coarsest finest-level in [first, last] whose prediction with the levels' largest height
// errors is within `budget_m` (`first` when none is: the finest the other rules allow). The
// largest, not the p95: a drop must lose no feature of the package (a cliff, a dike) that a
// p95 over all its land would not see.
int coarsest_first_within(double budget_m, std::span<const SightPoint> sight, const glm::dvec2& c,
                          int first, int last, const LandErrorModel& model);

}  // namespace littoral::clipmap
