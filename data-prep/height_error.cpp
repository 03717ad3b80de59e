#include "data-prep/height_error.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace littoral::prep {
namespace {

// Rows of one pyramid level, read on demand; the few last ones kept (the samples go down the
// rows in order, so each row is read once).
class RowCache {
 public:
  RowCache(const PyramidRows& pyramid, int level) : pyramid_(&pyramid), level_(level) {}
  const std::vector<float>& row(int r) {
    auto it = rows_.find(r);
    if (it != rows_.end()) return it->second;
    if (rows_.size() >= 4) rows_.erase(rows_.begin());
    std::vector<float>& out = rows_[r];
    out.resize(static_cast<std::size_t>(pyramid_->sizes[static_cast<std::size_t>(level_)].first));
    pyramid_->elevation(level_, r, out);
    return out;
  }

 private:
  const PyramidRows* pyramid_;
  int level_;
  std::map<int, std::vector<float>> rows_;
};

// The clipmap's vertices of one level, a row at a time: vertex (k, m) at level-0 cell
// (k step, m step), its value the bilinear of source level `source` there (edges clamped).
class VertexRows {
 public:
  VertexRows(const PyramidRows& pyramid, int level, int source)
      : source_rows_(pyramid, source),
        step_(1 << level),
        scale_(1 << source),
        width_(pyramid.sizes[static_cast<std::size_t>(source)].first),
        height_(pyramid.sizes[static_cast<std::size_t>(source)].second),
        columns_((pyramid.sizes[0].first - 1) / step_ + 2) {}

  int step() const { return step_; }

  const std::vector<float>& row(int m) {
    auto it = rows_.find(m);
    if (it != rows_.end()) return it->second;
    if (rows_.size() >= 2) rows_.erase(rows_.begin());
    std::vector<float>& out = rows_[m];
    out.resize(static_cast<std::size_t>(columns_));
    const auto [r0, r1, fv] = source_span(m, height_);
    const std::vector<float>& a = source_rows_.row(r0);
    const std::vector<float>& b = source_rows_.row(r1);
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
    return out;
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

  RowCache source_rows_;
  int step_, scale_, width_, height_, columns_;
  std::map<int, std::vector<float>> rows_;
};

package::LevelHeightError summarise(std::vector<float>& errors, double cell_m) {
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
  const auto k =
      static_cast<std::ptrdiff_t>(std::ceil(0.95 * static_cast<double>(errors.size()))) - 1;
  std::nth_element(errors.begin(), errors.begin() + k, errors.end());
  e.p95_m = errors[static_cast<std::size_t>(k)];
  return e;
}

}  // namespace

double median_slope_deg(const PyramidRows& pyramid, double cell_m, int stride) {
  LITTORAL_CHECK(!pyramid.sizes.empty() && cell_m > 0.0 && stride >= 1,
                 "a pyramid, its cells and a stride");
  const auto [width, height] = pyramid.sizes[0];
  RowCache rows(pyramid, 0);
  std::vector<std::uint8_t> water(static_cast<std::size_t>(width), package::kWaterLand);
  std::vector<float> slopes;
  for (int b = std::max(1, stride / 2); b + 1 < height; b += stride) {
    const std::vector<float> north = rows.row(b - 1), row = rows.row(b), south = rows.row(b + 1);
    if (pyramid.water) pyramid.water(b, water);
    for (int a = std::max(1, stride / 2); a + 1 < width; a += stride) {
      const auto at = [](const std::vector<float>& r, int column) {
        return r[static_cast<std::size_t>(column)];
      };
      if (water[static_cast<std::size_t>(a)] != package::kWaterLand) continue;
      const double dx = (at(row, a + 1) - at(row, a - 1)) / (2.0 * cell_m);
      const double dy = (at(south, a) - at(north, a)) / (2.0 * cell_m);
      if (std::isnan(dx) || std::isnan(dy)) continue;
      slopes.push_back(
          static_cast<float>(std::atan(std::hypot(dx, dy)) * 180.0 / std::numbers::pi));
    }
  }
  if (slopes.empty()) return 0.0;
  const auto mid = slopes.begin() + static_cast<std::ptrdiff_t>(slopes.size() / 2);
  std::nth_element(slopes.begin(), mid, slopes.end());
  return *mid;
}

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

std::vector<package::LevelHeightError> level_height_errors(const PyramidRows& pyramid,
                                                           double cell_m, int levels, int stride) {
  LITTORAL_CHECK(!pyramid.sizes.empty() && levels >= 1 && stride >= 1,
                 "a pyramid, levels and a stride");
  const int coarsest = static_cast<int>(pyramid.sizes.size()) - 1;
  const auto [width, height] = pyramid.sizes[0];
  std::vector<VertexRows> vertices;
  for (int l = 1; l < levels; ++l) vertices.emplace_back(pyramid, l, std::min(l, coarsest));
  std::vector<std::vector<float>> errors(static_cast<std::size_t>(levels));
  std::vector<float> fine(static_cast<std::size_t>(width));
  std::vector<std::uint8_t> water(static_cast<std::size_t>(width), package::kWaterLand);
  for (int b = stride / 2; b < height; b += stride) {
    pyramid.elevation(0, b, fine);
    if (pyramid.water) pyramid.water(b, water);
    for (int a = stride / 2; a < width; a += stride) {
      const float h = fine[static_cast<std::size_t>(a)];
      if (std::isnan(h) || water[static_cast<std::size_t>(a)] != package::kWaterLand) continue;
      errors[0].push_back(0.0f);
    }
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      VertexRows& level = vertices[i];
      const int step = level.step(), m = b / step;
      const double fv = static_cast<double>(b - m * step) / step;
      const std::vector<float>& top = level.row(m);
      const std::vector<float>& bottom = level.row(m + 1);
      std::vector<float>& out = errors[i + 1];
      for (int a = stride / 2; a < width; a += stride) {
        const float h = fine[static_cast<std::size_t>(a)];
        if (std::isnan(h) || water[static_cast<std::size_t>(a)] != package::kWaterLand) continue;
        const int k = a / step;
        const double fu = static_cast<double>(a - k * step) / step;
        const auto at = [&](const std::vector<float>& row) {
          return row[static_cast<std::size_t>(k)] +
                 fu * (row[static_cast<std::size_t>(k) + 1] - row[static_cast<std::size_t>(k)]);
        };
        const double drawn = at(top) + fv * (at(bottom) - at(top));
        if (!std::isnan(drawn)) out.push_back(static_cast<float>(std::abs(drawn - h)));
      }
    }
  }
  // Levels whose surface meets no data at every sample (vertices beyond the grid, where the
  // clipmap draws no triangle) end the list.
  std::vector<package::LevelHeightError> result;
  for (int l = 0; l < levels && !errors[static_cast<std::size_t>(l)].empty(); ++l) {
    result.push_back(summarise(errors[static_cast<std::size_t>(l)], std::ldexp(cell_m, l)));
  }
  return result;
}

}  // namespace littoral::prep
