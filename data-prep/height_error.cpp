#include "data-prep/height_error.hpp"

#include "core/check.hpp"
#include "core/order_statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace littoral::prep {
namespace {

// `Count` consecutive rows first .. first + Count - 1 of a raster of `rows` rows (those inside
// it), each filled by `fill(row, out)` once while the window passes over it: move_to() keeps the
// rows it already holds and fills the others, and the references row() hands out stay valid
// until the next move_to().
template <int Count>
class RowWindow {
 public:
  explicit RowWindow(int rows) : rows_(rows) { held_.fill(kNone); }

  template <typename Fill>
  void move_to(int first, const Fill& fill) {
    std::array<bool, Count> kept{};
    for (int k = 0; k < Count; ++k)
      kept[static_cast<std::size_t>(k)] = wanted(held_[static_cast<std::size_t>(k)], first);
    for (int r = first; r < first + Count; ++r) {
      if (r < 0 || r >= rows_ || slot_of(r) >= 0) continue;
      const auto free =
          static_cast<std::size_t>(std::find(kept.begin(), kept.end(), false) - kept.begin());
      fill(r, slots_[free]);
      held_[free] = r;
      kept[free] = true;
    }
  }
  const std::vector<float>& row(int r) const {
    const int slot = slot_of(r);
    LITTORAL_CHECK(slot >= 0, "a row inside the window");
    return slots_[static_cast<std::size_t>(slot)];
  }

 private:
  static constexpr int kNone = -1;
  static bool wanted(int r, int first) { return r != kNone && r >= first && r < first + Count; }
  int slot_of(int r) const {
    for (int k = 0; k < Count; ++k) {
      if (held_[static_cast<std::size_t>(k)] == r) return k;
    }
    return -1;
  }

  int rows_;
  std::array<std::vector<float>, Count> slots_;
  std::array<int, Count> held_;
};

// The fill of a pyramid level's rows.
auto level_rows(const PyramidRows& pyramid, int level) {
  const int width = pyramid.sizes[static_cast<std::size_t>(level)].first;
  return [&pyramid, level, width](int r, std::vector<float>& out) {
    out.resize(static_cast<std::size_t>(width));
    pyramid.elevation(level, r, out);
  };
}

// The clipmap's vertices of one level, rows m and m + 1 at a time: vertex (k, m) at level-0
// cell (k step, m step), its value the bilinear of source level `source` there (edges clamped).
class VertexRows {
 public:
  VertexRows(const PyramidRows& pyramid, int level, int source)
      : step_(1 << level),
        scale_(1 << source),
        width_(pyramid.sizes[static_cast<std::size_t>(source)].first),
        height_(pyramid.sizes[static_cast<std::size_t>(source)].second),
        columns_((pyramid.sizes[0].first - 1) / step_ + 2),
        source_rows_(level_rows(pyramid, source)),
        source_(height_),
        vertices_(std::numeric_limits<int>::max()) {}

  int step() const { return step_; }

  // Vertex rows m and m + 1, valid until the next call.
  std::pair<const std::vector<float>&, const std::vector<float>&> rows(int m) {
    vertices_.move_to(m, [this](int row, std::vector<float>& out) { fill(row, out); });
    return {vertices_.row(m), vertices_.row(m + 1)};
  }

 private:
  struct Span {
    int lo, hi;
    double f;
  };
  // Vertex index v (level-0 cell v step) in the source level's cells (centres at integers).
  Span source_span(int v, int size) const {
    const double u =
        std::clamp((static_cast<double>(v) * step_ + 0.5) / scale_ - 0.5, 0.0, size - 1.0);
    const int lo = std::min(static_cast<int>(u), size - 1);
    const int hi = std::min(lo + 1, size - 1);
    return {lo, hi, u - lo};
  }

  void fill(int m, std::vector<float>& out) {
    out.resize(static_cast<std::size_t>(columns_));
    const auto [r0, r1, fv] = source_span(m, height_);
    source_.move_to(r0, source_rows_);
    const std::vector<float>& a = source_.row(r0);
    const std::vector<float>& b = source_.row(r1);
    for (int k = 0; k < columns_; ++k) {
      const auto [lo, hi, fu] = source_span(k, width_);
      const auto c0 = static_cast<std::size_t>(lo), c1 = static_cast<std::size_t>(hi);
      // No-data cells left out of the weights, as the level store does.
      double sum = 0.0, weights = 0.0;
      const auto add = [&](float h, double w) {
        if (std::isnan(h) || w == 0.0) return;
        sum += w * h;
        weights += w;
      };
      add(a[c0], (1.0 - fu) * (1.0 - fv));
      add(a[c1], fu * (1.0 - fv));
      add(b[c0], (1.0 - fu) * fv);
      add(b[c1], fu * fv);
      out[static_cast<std::size_t>(k)] =
          weights > 0.0 ? static_cast<float>(sum / weights) : std::nanf("");
    }
  }

  int step_, scale_, width_, height_, columns_;
  decltype(level_rows(std::declval<const PyramidRows&>(), 0)) source_rows_;
  RowWindow<2> source_;    // the source level's rows r0 and r0 + 1
  RowWindow<2> vertices_;  // vertex rows m and m + 1
};

// A level's errors at its samples, each with the tile it lies in.
struct LevelSamples {
  std::vector<float> errors;
  std::vector<std::uint16_t> tiles;
  void add(float error, std::uint16_t tile) {
    errors.push_back(error);
    tiles.push_back(tile);
  }
};

// Level 0's cells cut into columns x rows tiles as evenly as they go: cell (a, b) is in tile
// (floor((a + 1/2) columns / width), floor((b + 1/2) rows / height)), as a map point's fraction of
// the grid's extent puts it (clipmap/range_error.hpp).
struct TileGrid {
  int columns, rows, width, height;
  std::uint16_t of(int a, int b) const {
    const auto part = [](int cell, int count, int size) {
      return static_cast<int>((2 * static_cast<std::int64_t>(cell) + 1) * count /
                              (2 * static_cast<std::int64_t>(size)));
    };
    return static_cast<std::uint16_t>(part(b, rows, height) * columns + part(a, columns, width));
  }
  std::size_t count() const {
    return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  }
};

package::LevelHeightError summarise(LevelSamples& samples, double cell_m, const TileGrid& grid) {
  std::vector<float>& errors = samples.errors;
  package::LevelHeightError e;
  e.cell_m = cell_m;
  e.samples = static_cast<std::int64_t>(errors.size());
  if (errors.empty()) return e;
  double sum = 0.0;
  for (const float d : errors) {
    sum += static_cast<double>(d) * d;
    e.max_m = std::max(e.max_m, static_cast<double>(d));
  }
  e.rms_m = std::sqrt(sum / static_cast<double>(errors.size()));
  // The errors grouped by tile (a counting sort), each group's p95 and largest.
  std::vector<std::size_t> start(grid.count() + 1, 0);
  for (const std::uint16_t t : samples.tiles) ++start[t + 1u];
  for (std::size_t t = 0; t < grid.count(); ++t) start[t + 1] += start[t];
  std::vector<float> grouped(errors.size());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < errors.size(); ++i) grouped[next[samples.tiles[i]]++] = errors[i];
  const double none = std::numeric_limits<double>::quiet_NaN();
  e.tile_p95_m.assign(grid.count(), none);
  e.tile_max_m.assign(grid.count(), none);
  for (std::size_t t = 0; t < grid.count(); ++t) {
    const std::span tile(grouped.data() + start[t], start[t + 1] - start[t]);
    if (tile.empty()) continue;
    e.tile_max_m[t] = *std::max_element(tile.begin(), tile.end());
    e.tile_p95_m[t] = nearest_rank(tile, 0.95);
  }
  e.p95_m = nearest_rank(std::span(errors), 0.95);
  return e;
}

// The slopes (central differences, degrees) at the land samples of a row away from its ends.
template <typename Land>
void add_slopes(const std::vector<float>& row, const std::vector<float>& north,
                const std::vector<float>& south, double cell_m, int stride, const Land& land,
                std::vector<float>& slopes) {
  const int width = static_cast<int>(row.size());
  for (int a = std::max(1, stride / 2); a + 1 < width; a += stride) {
    if (!land(row, a)) continue;
    const auto at = [](const std::vector<float>& r, int column) {
      return r[static_cast<std::size_t>(column)];
    };
    const double dx = (at(row, a + 1) - at(row, a - 1)) / (2.0 * cell_m);
    const double dy = (at(south, a) - at(north, a)) / (2.0 * cell_m);
    if (std::isnan(dx) || std::isnan(dy)) continue;
    slopes.push_back(static_cast<float>(std::atan(std::hypot(dx, dy)) * 180.0 / std::numbers::pi));
  }
}

// Level `level`'s surface against level 0's row `b` at its land samples.
template <typename Land>
void add_level_errors(VertexRows& level, const std::vector<float>& fine, int b, int stride,
                      const Land& land, const TileGrid& grid, LevelSamples& out) {
  const int step = level.step(), m = b / step;
  const double fv = static_cast<double>(b - m * step) / step;
  const auto [top, bottom] = level.rows(m);
  const int width = static_cast<int>(fine.size());
  for (int a = stride / 2; a < width; a += stride) {
    if (!land(fine, a)) continue;
    const int k = a / step;
    const double fu = static_cast<double>(a - k * step) / step;
    const auto at = [&](const std::vector<float>& row) {
      return row[static_cast<std::size_t>(k)] +
             fu * (row[static_cast<std::size_t>(k) + 1] - row[static_cast<std::size_t>(k)]);
    };
    const double drawn = at(top) + fv * (at(bottom) - at(top));
    if (!std::isnan(drawn))
      out.add(static_cast<float>(std::abs(drawn - fine[static_cast<std::size_t>(a)])),
              grid.of(a, b));
  }
}

}  // namespace

int sample_stride(int width, int height, std::int64_t max_samples) {
  LITTORAL_CHECK(width > 0 && height > 0 && max_samples > 0, "a level 0 and a sample count");
  int stride = 1;
  while ((static_cast<std::int64_t>((width + stride - 1) / stride) *
          ((height + stride - 1) / stride)) > max_samples) {
    ++stride;
  }
  return stride;
}

int height_error_levels(int width, int height) {
  int levels = 1;
  while ((1 << (levels - 1)) < std::max(width, height) && levels < 30) ++levels;
  return levels;
}

HeightErrorSurvey survey_height_errors(const PyramidRows& pyramid, double cell_m, int levels,
                                       int stride, int tiles) {
  LITTORAL_CHECK(!pyramid.sizes.empty() && cell_m > 0.0 && levels >= 1 && stride >= 1,
                 "a pyramid, its cells, levels and a stride");
  LITTORAL_CHECK(tiles >= 1 && tiles <= package::kMaxHeightErrorTiles, "1 to 64 tiles a side");
  const int coarsest = static_cast<int>(pyramid.sizes.size()) - 1;
  const auto [width, height] = pyramid.sizes[0];
  const TileGrid grid{std::min(tiles, width), std::min(tiles, height), width, height};
  std::vector<VertexRows> vertices;
  for (int l = 1; l < levels; ++l) vertices.emplace_back(pyramid, l, std::min(l, coarsest));
  std::vector<LevelSamples> errors(static_cast<std::size_t>(levels));
  std::vector<float> slopes;
  RowWindow<3> level0(height);  // rows b - 1, b, b + 1
  const auto level0_rows = level_rows(pyramid, 0);
  std::vector<std::uint8_t> water(static_cast<std::size_t>(width), package::kWaterLand);
  const auto land = [&](const std::vector<float>& row, int a) {
    return !std::isnan(row[static_cast<std::size_t>(a)]) &&
           water[static_cast<std::size_t>(a)] == package::kWaterLand;
  };
  for (int b = stride / 2; b < height; b += stride) {
    level0.move_to(b - 1, level0_rows);
    const std::vector<float>& fine = level0.row(b);
    if (pyramid.water) pyramid.water(b, water);
    if (b > 0 && b + 1 < height)
      add_slopes(fine, level0.row(b - 1), level0.row(b + 1), cell_m, stride, land, slopes);
    for (int a = stride / 2; a < width; a += stride) {
      if (land(fine, a)) errors[0].add(0.0f, grid.of(a, b));
    }
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      add_level_errors(vertices[i], fine, b, stride, land, grid, errors[i + 1]);
    }
  }
  // Levels whose surface meets no data at every sample (vertices beyond the grid, where the
  // clipmap draws no triangle) end the list.
  HeightErrorSurvey survey;
  survey.tile_columns = grid.columns;
  survey.tile_rows = grid.rows;
  for (int l = 0; l < levels && !errors[static_cast<std::size_t>(l)].errors.empty(); ++l) {
    survey.levels.push_back(
        summarise(errors[static_cast<std::size_t>(l)], std::ldexp(cell_m, l), grid));
    errors[static_cast<std::size_t>(l)] = {};  // one level's grouped copy at a time
  }
  survey.median_slope_deg = slopes.empty() ? 0.0 : upper_median(std::span(slopes));
  return survey;
}

}  // namespace littoral::prep
